// The thrown object (a sphere, or a part of another shape) and the air it flies through.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/enum_names.h"

#include "core/params.h"
#include "core/types.h"

namespace throwcam {

enum class ShapeKind { kCylinder, kBox, kMesh };
template <>
struct EnumNames<ShapeKind> {
  static constexpr std::array<std::pair<ShapeKind, std::string_view>, 3> kNames = {
      {{ShapeKind::kCylinder, "cylinder"}, {ShapeKind::kBox, "box"}, {ShapeKind::kMesh, "mesh"}}};
};

// A part that is not a sphere (the object's `shape`): a solid cylinder (its axis the body's z),
// a box (its edges along the body's x, y, z) or a closed mesh, of uniform density and the
// object's mass. Its faces' colours (a cylinder: side, +z cap, -z cap; a box: +x, -x, +y, -y,
// +z, -z), its attitude at the launch (yaw about Z, pitch about Y, roll about X, degrees: the
// body's axes turned from the world's) and its spin in body axes, each with a uniform jitter.
struct ShapeSpec {
  ShapeKind kind = ShapeKind::kCylinder;
  double radius_m = 0.0;
  double length_m = 0.0;
  Vec3 edges_m = Vec3::Zero();
  std::string file;  // a mesh (OBJ, STL, PLY, glTF), relative to the study
  double scale = 1.0;
  std::vector<std::array<int, 3>> face_colors_rgb;  // empty: the object's colour on every face
  Vec3 attitude_deg = Vec3::Zero();
  Vec3 attitude_jitter_deg = Vec3::Zero();
  Vec3 spin_rad_s = Vec3::Zero();
  Vec3 spin_jitter_rad_s = Vec3::Zero();

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("kind", kind, Spec().Required(), "cylinder, box or mesh");
    a.Field("radius_m", radius_m, Spec().NonNegative().AtMost(1), "a cylinder's radius");
    a.Field("length_m", length_m, Spec().NonNegative().AtMost(2), "a cylinder's length");
    a.Field("edges_m", edges_m, Spec().NonNegative().AtMost(2), "a box's edges along x, y, z");
    a.Field("file", file, Spec(), "a mesh part's file (OBJ, STL, PLY, glTF), relative to the study");
    a.Field("scale", scale, Spec().Positive().AtMost(1e6), "the mesh's units in metres");
    a.Field("face_colors_rgb", face_colors_rgb, Spec().InRange(0, 255),
            "one colour per face (a cylinder: side, +z cap, -z cap; a box: +x, -x, +y, -y, +z, "
            "-z; a mesh: its file's triangles in order, or one for all); empty: the object's "
            "colour");
    a.Field("attitude_deg", attitude_deg, Spec().InRange(-360, 360),
            "yaw, pitch, roll at the launch: the body's axes turned from the world's");
    a.Field("attitude_jitter_deg", attitude_jitter_deg, Spec().InRange(0, 180),
            "uniform jitter of each, +-");
    a.Field("spin_rad_s", spin_rad_s, Spec().InRange(-1000, 1000),
            "angular velocity at the launch, body axes");
    a.Field("spin_jitter_rad_s", spin_jitter_rad_s, Spec().InRange(0, 1000),
            "uniform jitter of each component, +-");
  }
};

struct ObjectProperties {
  double radius_m = 0.0322;  // tennis ball
  double mass_kg = 0.056;
  double drag_coefficient = 0.35;  // the paper's value; free flight gives 0.5-0.55
  double lift_coefficient = 0.0;   // Magnus lift; 0 = spin has no effect
  std::array<int, 3> color_rgb = {206, 222, 60};
  std::optional<ShapeSpec> shape;  // empty: a sphere of radius_m

  double CrossSectionM2() const { return kPi * radius_m * radius_m; }
  // Throws throwcam::Error naming the first invalid field.
  void Validate() const;

  template <class Archive>
  void Serialize(Archive& a) {
    // A part's size is its shape's: a sphere's radius is a field of a sphere only (the shape
    // read first; a part's file that gives one has an unknown key).
    a.Field("shape", shape, Spec(),
            "a part that is not a sphere: cylinder, box or mesh (empty: the sphere)");
    if (!shape) a.Field("radius_m", radius_m, Spec().Required().Positive(), "sphere radius");
    a.Field("mass_kg", mass_kg, Spec().Required().Positive(), "mass");
    a.Field("drag_coefficient", drag_coefficient, Spec().NonNegative(), "C_d of quadratic drag");
    a.Field("lift_coefficient", lift_coefficient, Spec().NonNegative(),
            "C_L of Magnus lift (0: spin has no effect)");
    a.Field("color_rgb", color_rgb, Spec().InRange(0, 255), "colour in 8-bit RGB");
  }
};

struct Environment {
  double gravity_m_s2 = 9.81;  // acts along -Z
  double air_density_kg_m3 = 1.204;

  void Validate() const;

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("gravity_m_s2", gravity_m_s2, Spec().InRange(0, 100), "gravity, acting along -Z");
    a.Field("air_density_kg_m3", air_density_kg_m3, Spec().InRange(0, 100), "air density");
  }
};

}  // namespace throwcam

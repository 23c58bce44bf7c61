// The study's `plant` section: the 3-D world the cameras see and that blocks their view, in
// the world frame (+Z up, metres). Everything may be omitted: an empty plant is a floor and
// far walls of plain grey. Surfaces have a colour, and optionally a texture: a procedural
// pattern (checker, stripes) or an image file, laid on the surface at a scale.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/enum_names.h"
#include "core/params.h"
#include "core/types.h"

namespace throwcam {

enum class TexturePattern { kChecker, kStripes, kImage };
template <>
struct EnumNames<TexturePattern> {
  static constexpr std::array<std::pair<TexturePattern, std::string_view>, 3> kNames = {
      {{TexturePattern::kChecker, "checker"},
       {TexturePattern::kStripes, "stripes"},
       {TexturePattern::kImage, "image"}}};
};

// An image's pixels, RGB 8-bit, row by row from the top (read by the study loader).
struct TextureImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;
};

struct TextureSpec {
  TexturePattern pattern = TexturePattern::kChecker;
  double scale_m = 0.1;  // one square or stripe; an image's width
  std::array<int, 3> color2_rgb = {40, 40, 40};  // the pattern's second colour
  std::string file;                              // the image (pattern: image), from the study
  std::shared_ptr<const TextureImage> image;     // its pixels, filled by the loader (not a field)

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("pattern", pattern, Spec(), "checker, stripes or image");
    a.Field("scale_m", scale_m, Spec().Positive().AtMost(1000), "size of a square or stripe, or of the image");
    a.Field("color2_rgb", color2_rgb, Spec().InRange(0, 255), "the pattern's second colour");
    a.Field("file", file, Spec(), "image file of the texture (pattern: image), relative to the study");
  }
};

struct FloorSpec {
  double z_m = -1.0;
  std::array<int, 3> color_rgb = {120, 120, 125};
  std::optional<TextureSpec> texture;

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("z_m", z_m, Spec().InRange(-100, 100), "height of the floor");
    a.Field("color_rgb", color_rgb, Spec().InRange(0, 255), "its colour");
    a.Field("texture", texture, Spec(), "its texture");
  }
};

// The hall around the cell: four walls and a ceiling at a distance from the launch point.
struct WallsSpec {
  double distance_m = 8.0;  // from the launch point to each wall
  double height_m = 5.0;    // above the floor
  std::array<int, 3> color_rgb = {150, 150, 150};
  std::optional<TextureSpec> texture;

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("distance_m", distance_m, Spec().InRange(1, 1000), "launch point to each wall");
    a.Field("height_m", height_m, Spec().InRange(0.5, 1000), "ceiling above the floor");
    a.Field("color_rgb", color_rgb, Spec().InRange(0, 255), "their colour");
    a.Field("texture", texture, Spec(), "their texture");
  }
};

struct BoxSpec {
  std::string name;
  Vec3 center_m = Vec3::Zero();
  Vec3 size_m = Vec3::Ones();
  double yaw_deg = 0.0;  // about +Z, from +X toward +Y
  std::array<int, 3> color_rgb = {160, 160, 160};
  std::optional<TextureSpec> texture;

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("name", name, Spec(), "what it is (a rack, a crate, a robot's cell)");
    a.Field("center_m", center_m, Spec().Required(), "centre of the box");
    a.Field("size_m", size_m, Spec().Required().Positive().AtMost(1000), "edge lengths (x, y, z before the yaw)");
    a.Field("yaw_deg", yaw_deg, Spec().InRange(-360, 360), "rotation about +Z");
    a.Field("color_rgb", color_rgb, Spec().InRange(0, 255), "its colour");
    a.Field("texture", texture, Spec(), "its texture");
  }
};

struct CylinderSpec {
  std::string name;
  Vec3 base_m = Vec3::Zero();  // centre of the bottom disc
  double radius_m = 0.1;
  double height_m = 1.0;
  std::array<int, 3> color_rgb = {150, 150, 150};
  std::optional<TextureSpec> texture;

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("name", name, Spec(), "what it is (a pillar, a robot's base)");
    a.Field("base_m", base_m, Spec().Required(), "centre of its bottom disc");
    a.Field("radius_m", radius_m, Spec().Required().Positive().AtMost(100), "radius");
    a.Field("height_m", height_m, Spec().Required().Positive().AtMost(1000), "height (along +Z)");
    a.Field("color_rgb", color_rgb, Spec().InRange(0, 255), "its colour");
    a.Field("texture", texture, Spec(), "its texture");
  }
};

struct MeshSpec {
  std::string name;
  std::string file;  // OBJ, STL, PLY, glTF: relative to the study
  Vec3 position_m = Vec3::Zero();
  double yaw_deg = 0.0;
  double scale = 1.0;  // file units to metres
  std::array<int, 3> color_rgb = {90, 90, 95};
  std::optional<TextureSpec> texture;

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("name", name, Spec(), "what it is");
    a.Field("file", file, Spec().Required(), "CAD export (OBJ, STL, PLY, glTF), relative to the study");
    a.Field("position_m", position_m, Spec(), "where its origin goes");
    a.Field("yaw_deg", yaw_deg, Spec().InRange(-360, 360), "rotation about +Z");
    a.Field("scale", scale, Spec().Positive().AtMost(1e6), "file units per metre's inverse: metres = units x scale");
    a.Field("color_rgb", color_rgb, Spec().InRange(0, 255), "its colour");
    a.Field("texture", texture, Spec(), "its texture");
  }
};

// A random but world-fixed plant: racks along the hall's walls and crates on the floor, some
// of them of the ball's own hue (the clutter a detector must not take for the ball).
struct GeneratedPlantSpec {
  std::int64_t seed = 0;
  int racks = 0;
  int crates = 0;
  double keep_clear_m = 0.6;  // nothing generated this close to the nominal flight

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("seed", seed, Spec().InRange(0, 9.0e15), "seed of the layout");
    a.Field("racks", racks, Spec().InRange(0, 1000), "shelving racks");
    a.Field("crates", crates, Spec().InRange(0, 10000), "crates and boxes on the floor");
    a.Field("keep_clear_m", keep_clear_m, Spec().InRange(0, 100),
            "nothing is generated this close to the nominal flight");
  }
};

struct PlantOptions {
  FloorSpec floor;
  WallsSpec walls;
  std::vector<BoxSpec> boxes;
  std::vector<CylinderSpec> cylinders;
  std::vector<MeshSpec> meshes;
  std::optional<GeneratedPlantSpec> generated;

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("floor", floor, Spec(), "the floor");
    a.Field("walls", walls, Spec(), "the hall's walls and ceiling");
    a.Field("boxes", boxes, Spec(), "racking, crates, machines, the robots' cells");
    a.Field("cylinders", cylinders, Spec(), "pillars, robot bases");
    a.Field("meshes", meshes, Spec(), "CAD exports");
    a.Field("generated", generated, Spec(), "a seeded random plant: racks and crates");
  }
};

}  // namespace throwcam

// The thrown sphere and the air it flies through.
#pragma once

#include <array>

#include "core/params.h"
#include "core/types.h"

namespace throwcam {

struct ObjectProperties {
  double radius_m = 0.0322;  // tennis ball
  double mass_kg = 0.056;
  double drag_coefficient = 0.35;  // the paper's value; free flight gives 0.5-0.55
  double lift_coefficient = 0.0;   // Magnus lift; 0 = spin has no effect
  std::array<int, 3> color_rgb = {206, 222, 60};

  double CrossSectionM2() const { return kPi * radius_m * radius_m; }
  // Throws throwcam::Error naming the first invalid field.
  void Validate() const;

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("radius_m", radius_m, Spec().Required().Positive(), "sphere radius");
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

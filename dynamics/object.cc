#include "dynamics/object.h"

#include <cmath>

#include "core/check.h"

namespace throwcam {

void ObjectProperties::Validate() const {
  THROWCAM_CHECK(std::isfinite(radius_m) && radius_m > 0, "radius_m =", radius_m);
  THROWCAM_CHECK(std::isfinite(mass_kg) && mass_kg > 0, "mass_kg =", mass_kg);
  THROWCAM_CHECK(std::isfinite(drag_coefficient) && drag_coefficient >= 0,
                 "drag_coefficient =", drag_coefficient);
  THROWCAM_CHECK(std::isfinite(lift_coefficient) && lift_coefficient >= 0,
                 "lift_coefficient =", lift_coefficient);
}

void Environment::Validate() const {
  THROWCAM_CHECK(std::isfinite(gravity_m_s2) && gravity_m_s2 >= 0, "gravity_m_s2 =", gravity_m_s2);
  THROWCAM_CHECK(std::isfinite(air_density_kg_m3) && air_density_kg_m3 >= 0,
                 "air_density_kg_m3 =", air_density_kg_m3);
}

}  // namespace throwcam

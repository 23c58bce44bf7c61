// The flight ODE of a spinning sphere:
//   p' = v
//   v' = g - k |v| v + k_L |v|^2 (w x v) / |w x v|
// with k = rho C_d A / (2m), k_L = rho C_L A / (2m), A = pi R^2 (docs/architecture.md, physics).
// The lift term vanishes when w = 0 or w is parallel to v.
#pragma once

#include "core/types.h"
#include "dynamics/object.h"

namespace throwcam {

struct FlightModel {
  Vec3 gravity_m_s2 = Vec3(0, 0, -9.81);
  double drag_per_m = 0.0;  // k
  double lift_per_m = 0.0;  // k_L
  Vec3 spin_rad_s = Vec3::Zero();

  static FlightModel Make(const ObjectProperties& object, const Environment& environment,
                          const Vec3& spin_rad_s);

  Vec3 Acceleration(const Vec3& velocity_m_s) const {
    const double speed = velocity_m_s.norm();
    Vec3 a = gravity_m_s2 - drag_per_m * speed * velocity_m_s;
    if (lift_per_m != 0.0) {
      const Vec3 w_cross_v = spin_rad_s.cross(velocity_m_s);
      const double n = w_cross_v.norm();
      if (n > 1e-12 * (spin_rad_s.norm() * speed + 1e-300)) {
        a += lift_per_m * speed * speed * w_cross_v / n;
      }
    }
    return a;
  }
};

}  // namespace throwcam

#include "dynamics/model_error.h"

#include <cmath>

namespace throwcam {

Vec3 FlightModelError::At(const Vec3& p) const {
  if (empty()) return Vec3::Zero();
  // Beyond 4 bandwidths a residual weighs under 4e-4 of one at p: left out.
  const double reach2 = 16.0 * bandwidth_m * bandwidth_m;
  const double scale = -0.5 / (bandwidth_m * bandwidth_m);
  Vec3 sum = Vec3::Zero();
  double weight = prior_weight;
  for (size_t i = 0; i < at_m.size(); ++i) {
    const double d2 = (at_m[i] - p).squaredNorm();
    if (d2 > reach2) continue;
    const double w = std::exp(scale * d2);
    sum += w * residual_m[i];
    weight += w;
  }
  return sum / weight;
}

}  // namespace throwcam

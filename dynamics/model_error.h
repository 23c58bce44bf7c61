// The flight model's error field: where recorded flights went, how far the model's flight was
// from the recorded position there. Learned by `identify` from a launcher's throws (the fits'
// residuals), written as model_error.csv, and taken off by the physics and ekf predictors.
#pragma once

#include <vector>

#include "core/types.h"

namespace throwcam {

// What the drag-and-lift family misses on every throw through a place alike, mostly the
// capture's own distortion (a few tenths of a percent of scale that varies over the volume).
// Its value at p is the kernel-weighted mean of the residuals near p (Gaussian, bandwidth_m),
// with prior_weight of a zero residual, so it fades to none where few flights went.
struct FlightModelError {
  std::vector<Vec3> at_m;        // where each residual was recorded
  std::vector<Vec3> residual_m;  // the model's position minus the recorded one there
  double bandwidth_m = 0.03;
  double prior_weight = 1.0;
  bool empty() const { return at_m.empty(); }
  Vec3 At(const Vec3& p) const;
};

}  // namespace throwcam

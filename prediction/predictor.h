// What every catch-point predictor offers: from the observed frames, the future ones.
#pragma once

#include <string>
#include <vector>

#include "prediction/dataset.h"

namespace throwcam {

class Predictor {
 public:
  virtual ~Predictor() = default;
  virtual std::string name() const = 0;
  // `future_t_s`: the times to predict, on the same clock as observed.t_s. Not thread-safe
  // (predictors keep scratch state): use one per thread.
  virtual PredictedTrack Predict(const ObservedTrack& observed,
                                 const std::vector<double>& future_t_s) const = 0;
};

}  // namespace throwcam

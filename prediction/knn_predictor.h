// Data-driven baselines.
// The k-nearest-neighbour baseline of the literature (the paper's refs. 26, 27): the future of
// a throw is the mean future of the k training throws whose observed frames are nearest
// (Euclidean distance over all observed coordinates).
#pragma once

#include <vector>

#include "prediction/predictor.h"

namespace throwcam {

class KnnPredictor : public Predictor {
 public:
  KnnPredictor(const std::vector<const PredictionSample*>& training, int neighbours);
  std::string name() const override { return "knn"; }
  PredictedTrack Predict(const ObservedTrack& observed,
                         const std::vector<double>& future_t_s) const override;

 private:
  int neighbours_;
  int observed_frames_ = 0;
  int predicted_frames_ = 0;
  std::vector<double> inputs_;   // training throws x observed frames x 3
  std::vector<double> outputs_;  // training throws x predicted frames x 3
};

// The trivial baseline: every throw's future is the mean future of the training throws. Where
// it does well, the throws hardly vary and no predictor is being tested (the paper's regime).
class MeanFuturePredictor : public Predictor {
 public:
  explicit MeanFuturePredictor(const std::vector<const PredictionSample*>& training);
  std::string name() const override { return "mean"; }
  PredictedTrack Predict(const ObservedTrack& observed,
                         const std::vector<double>& future_t_s) const override;

 private:
  std::vector<Vec3> mean_;
};

}  // namespace throwcam

// The prediction dataset (Section 4.2 of the paper): per throw, the first frames as the
// cameras reconstructed them and the last frames as they really were; and the paper's error
// measures of a prediction (Eq. 4.1-4.4).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/types.h"

namespace throwcam {

// The frames a predictor is given: times (s, frame k at k / fps) and reconstructed positions.
struct ObservedTrack {
  std::vector<double> t_s;
  std::vector<Vec3> position_m;
  // Per-axis standard deviation of each position as the analytic model predicts it (m); 0 when
  // unknown. Weighted fits use it; the Bi-LSTM and k-NN do not.
  std::vector<double> sigma_m;
  int frames() const { return static_cast<int>(t_s.size()); }
};

enum class Split { kTrain, kValidation, kTest };
const char* SplitName(Split s);

struct PredictionSample {
  int throw_index = 0;
  Split split = Split::kTrain;
  ObservedTrack observed;
  std::vector<Vec3> observed_truth_m;  // where the ball really was in the observed frames
  std::vector<double> future_t_s;  // the frames to predict
  std::vector<Vec3> future_m;      // and where the ball really was
};

struct PredictionDataset {
  int observed_frames = 12;
  int predicted_frames = 5;
  double fps = 60.0;
  std::vector<PredictionSample> samples;

  std::vector<const PredictionSample*> Select(Split s) const;
  // The first n test throws (test sets are nested).
  std::vector<const PredictionSample*> TestSet(int n) const;
};

// What a predictor returns: the future frames, and where the flight crosses the catch plane
// when the predictor models it (the physics predictor does).
struct PredictedTrack {
  std::vector<Vec3> future_m;
  std::optional<Vec3> catch_m;
};

// One throw's errors, in mm: Eq. 4.1 and 4.2 over the predicted frames' coordinates, Eq. 4.3
// and 4.4 over the final point's.
struct PredictionErrors {
  double rmse_mm = 0.0;
  double mae_mm = 0.0;
  double final_rmse_mm = 0.0;
  double final_mae_mm = 0.0;
};
PredictionErrors ErrorsOf(const std::vector<Vec3>& predicted, const std::vector<Vec3>& actual);

// Over a test set: each measure pooled over all its throws (RMSE: root of the mean square of
// every coordinate error; MAE: mean of every absolute coordinate error), and the throws' 95th
// percentile and worst final-point RMSE.
struct TestSetErrors {
  int throws = 0;
  PredictionErrors pooled;
  double final_rmse_p95_mm = 0.0;
  double final_rmse_max_mm = 0.0;
};
TestSetErrors Aggregate(const std::vector<std::vector<Vec3>>& predicted,
                        const std::vector<std::vector<Vec3>>& actual);

}  // namespace throwcam

// The evaluation workflow: the predictors scored on every nested test set with the paper's
// Eq. 4.1-4.4 (RMSE and MAE over the 5 x 3 predicted coordinates and over the final point),
// pooled over each set's throws, and the latency of one prediction.
#pragma once

#include <optional>
#include <utility>
#include <vector>

#include "prediction/dataset.h"
#include "workflows/predictors.h"

namespace throwcam {

struct ModelEvaluation {
  ModelKind model = ModelKind::kPhysics;
  std::vector<std::pair<int, TestSetErrors>> test_sets;  // (throws, errors), the study's order
  double latency_ms = 0.0;                                // one prediction, as a robot calls it
  std::vector<std::vector<Vec3>> shown;                   // the first test throws' predictions
};

// The final point's error when the robot must decide after fewer frames: the models that take
// any number of frames (physics, ekf) given only the first `frames`, over every test throw;
// for the ekf, the RMSE per coordinate its own covariance predicts, beside the measured one.
struct DecisionFrameErrors {
  ModelKind model = ModelKind::kEkf;
  int frames = 0;
  int throws = 0;
  double final_rmse_mm = 0.0;
  std::optional<double> predicted_final_rmse_mm;
};

struct Evaluation {
  int test_throws = 0;
  std::vector<PredictionSample> shown;  // the first (up to 5) test throws, in full
  std::vector<ModelEvaluation> models;
  std::vector<DecisionFrameErrors> by_decision_frame;
};

// The frames of decision the evaluation scores: 4, 6, 8, 10, ... up to the observed frames.
std::vector<int> DecisionFrames(int observed_frames);

// InputError at the dataset when it has no test throws.
Evaluation EvaluatePredictors(const Study& study, const PredictionDataset& data,
                              const PredictorSet& predictors);

}  // namespace throwcam

#include "workflows/predict.h"

#include <chrono>

namespace throwcam {

FlightPrediction PredictFlight(const Study& study, const ObservedTrackFile& observed,
                               const PredictorSet& predictors, const SourceLocation& where) {
  using Clock = std::chrono::steady_clock;
  const int m = study.prediction.observed_frames, n = study.prediction.predicted_frames;
  for (const auto& [kind, predictor] : predictors.models) {
    if ((kind == ModelKind::kBilstm || kind == ModelKind::kKnn) && !observed.complete) {
      std::string why = std::to_string(observed.rows) + " rows";
      if (observed.lost_frames > 0) why += ", " + std::to_string(observed.lost_frames) + " lost";
      if (!observed.on_clock) why += ", off the frame clock";
      throw InputError(where, "the " + std::string(ToString(kind)) + " model takes exactly " +
                                  std::to_string(m) + " consecutive frames on the study's " +
                                  "clock (prediction.observed_frames at capture.fps), none "
                                  "lost; this input gives " + why +
                                  " (physics, ekf and parabola take any)");
    }
  }
  FlightPrediction out;
  const FramesAfter after = FramesAfterObserved(observed, study, n);
  out.frames = after.frames;
  out.t_s = after.t_s;
  for (const auto& [kind, predictor] : predictors.models) {
    const auto t0 = Clock::now();
    ModelPrediction p;
    p.model = kind;
    p.track = predictor->Predict(observed.track, out.t_s);
    p.latency_ms = 1000.0 * std::chrono::duration<double>(Clock::now() - t0).count();
    out.models.push_back(std::move(p));
  }
  return out;
}

}  // namespace throwcam

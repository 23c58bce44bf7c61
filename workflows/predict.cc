#include "workflows/predict.h"

#include <chrono>

namespace throwcam {

FlightPrediction PredictFlight(const Study& study, const ObservedTrackFile& observed,
                               const PredictorSet& predictors, const SourceLocation& where) {
  using Clock = std::chrono::steady_clock;
  const int m = study.prediction.observed_frames, n = study.prediction.predicted_frames;
  for (const auto& [kind, predictor] : predictors.models) {
    if ((kind == ModelKind::kBilstm || kind == ModelKind::kKnn) && !observed.complete) {
      throw InputError(where, "the " + std::string(ToString(kind)) + " model needs " +
                                  std::to_string(m) +
                                  " consecutive observed frames; this file gives " +
                                  std::to_string(observed.track.frames()) + " (" +
                                  std::to_string(observed.lost_frames) + " lost)");
    }
  }
  FlightPrediction out;
  for (int k = 0; k < n; ++k) {
    out.frames.push_back(observed.first_frame + m + k);
    out.t_s.push_back(static_cast<double>(out.frames.back()) / study.capture.fps);
  }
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

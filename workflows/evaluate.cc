#include "workflows/evaluate.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/check.h"
#include "prediction/catch_filter.h"

namespace throwcam {

std::vector<int> DecisionFrames(int observed_frames) {
  std::vector<int> out;
  for (int k = 4; k < observed_frames; k += 2) out.push_back(k);
  if (observed_frames >= 3) out.push_back(observed_frames);
  return out;
}

namespace {

ObservedTrack FirstFrames(const ObservedTrack& o, int frames) {
  ObservedTrack out;
  const auto n = static_cast<long>(std::min(frames, o.frames()));
  out.t_s.assign(o.t_s.begin(), o.t_s.begin() + n);
  out.position_m.assign(o.position_m.begin(), o.position_m.begin() + n);
  if (static_cast<long>(o.sigma_m.size()) >= n) out.sigma_m.assign(o.sigma_m.begin(), o.sigma_m.begin() + n);
  return out;
}

DecisionFrameErrors ScoreDecision(const Predictor& predictor, ModelKind kind, int frames,
                                  const std::vector<const PredictionSample*>& test) {
  DecisionFrameErrors d;
  d.model = kind;
  d.frames = frames;
  const auto* ekf = dynamic_cast<const EkfPredictor*>(&predictor);
  double sq = 0, predicted_sq = 0;
  for (const PredictionSample* s : test) {
    const ObservedTrack first = FirstFrames(s->observed, frames);
    const double last = s->future_t_s.back();
    Vec3 predicted;
    if (ekf) {
      // One run of the filter gives the point (as Predict does) and its covariance.
      const CatchFilter filter = ekf->Run(first);
      THROWCAM_CHECK(filter.initialised(), "the ekf needs two observed frames, got", frames);
      StateMat phi;
      predicted = filter.Propagate(filter.state(), last - filter.t_s(), &phi).head<3>();
      predicted_sq += (phi * filter.covariance() * phi.transpose()).topLeftCorner<3, 3>().trace();
    } else {
      predicted = predictor.Predict(first, {last}).future_m.front();
    }
    sq += (predicted - s->future_m.back()).squaredNorm();
    ++d.throws;
  }
  // Eq. 4.3: the RMSE over the final point's coordinates.
  d.final_rmse_mm = 1000.0 * std::sqrt(sq / (3.0 * d.throws));
  if (ekf) d.predicted_final_rmse_mm = 1000.0 * std::sqrt(predicted_sq / (3.0 * d.throws));
  return d;
}

}  // namespace

Evaluation EvaluatePredictors(const Study& study, const PredictionDataset& data,
                              const PredictorSet& predictors) {
  using Clock = std::chrono::steady_clock;
  const std::vector<const PredictionSample*> test = data.Select(Split::kTest);
  if (test.empty()) {
    throw InputError(SourceLocation{"dataset", 0, 0}, "the dataset has no test throws");
  }
  Evaluation out;
  out.test_throws = static_cast<int>(test.size());
  for (size_t i = 0; i < std::min<size_t>(5, test.size()); ++i) out.shown.push_back(*test[i]);
  std::vector<int> sets;
  for (int n : study.prediction.test_sets) sets.push_back(std::min(n, out.test_throws));
  for (const auto& [kind, predictor] : predictors.models) {
    ModelEvaluation m;
    m.model = kind;
    // Every test throw (the test sets are nested prefixes of it).
    std::vector<std::vector<Vec3>> predicted;
    if (predictor.get() == predictors.bilstm) {
      std::vector<const ObservedTrack*> observed;
      for (const PredictionSample* s : test) observed.push_back(&s->observed);
      predicted = predictors.bilstm->PredictMany(observed);
    } else {
      for (const PredictionSample* s : test)
        predicted.push_back(predictor->Predict(s->observed, s->future_t_s).future_m);
    }
    const int timed = std::min<int>(200, out.test_throws);
    const auto t0 = Clock::now();
    for (int i = 0; i < timed; ++i) {
      const PredictionSample* s = test[static_cast<size_t>(i)];
      (void)predictor->Predict(s->observed, s->future_t_s);
    }
    m.latency_ms = 1000.0 * std::chrono::duration<double>(Clock::now() - t0).count() / timed;
    for (int n : sets) {
      std::vector<std::vector<Vec3>> p(predicted.begin(), predicted.begin() + n), a;
      for (int i = 0; i < n; ++i) a.push_back(test[static_cast<size_t>(i)]->future_m);
      m.test_sets.emplace_back(n, Aggregate(p, a));
    }
    m.shown.assign(predicted.begin(), predicted.begin() + static_cast<long>(out.shown.size()));
    out.models.push_back(std::move(m));
    if (kind == ModelKind::kEkf || kind == ModelKind::kPhysics) {
      for (int frames : DecisionFrames(study.prediction.observed_frames)) {
        out.by_decision_frame.push_back(ScoreDecision(*predictor, kind, frames, test));
      }
    }
  }
  return out;
}

}  // namespace throwcam

#include "workflows/evaluate.h"

#include <algorithm>
#include <chrono>

namespace throwcam {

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
  }
  return out;
}

}  // namespace throwcam

#include "prediction/dataset.h"

#include <algorithm>
#include <cmath>

#include "core/check.h"

namespace throwcam {

const char* SplitName(Split s) {
  switch (s) {
    case Split::kTrain:
      return "train";
    case Split::kValidation:
      return "validation";
    case Split::kTest:
      return "test";
  }
  return "?";
}

std::vector<const PredictionSample*> PredictionDataset::Select(Split s) const {
  std::vector<const PredictionSample*> out;
  for (const PredictionSample& p : samples)
    if (p.split == s) out.push_back(&p);
  return out;
}

std::vector<const PredictionSample*> PredictionDataset::TestSet(int n) const {
  std::vector<const PredictionSample*> out = Select(Split::kTest);
  if (static_cast<int>(out.size()) > n) out.resize(static_cast<size_t>(n));
  return out;
}

PredictionErrors ErrorsOf(const std::vector<Vec3>& predicted, const std::vector<Vec3>& actual) {
  THROWCAM_CHECK(!actual.empty() && predicted.size() == actual.size(), "predicted",
                 predicted.size(), "actual", actual.size());
  PredictionErrors e;
  double square = 0.0, absolute = 0.0;
  for (size_t i = 0; i < actual.size(); ++i) {
    const Vec3 d = 1000.0 * (predicted[i] - actual[i]);
    square += d.squaredNorm();
    absolute += d.cwiseAbs().sum();
  }
  const double n = 3.0 * static_cast<double>(actual.size());
  e.rmse_mm = std::sqrt(square / n);  // Eq. 4.1
  e.mae_mm = absolute / n;            // Eq. 4.2
  const Vec3 last = 1000.0 * (predicted.back() - actual.back());
  e.final_rmse_mm = std::sqrt(last.squaredNorm() / 3.0);  // Eq. 4.3
  e.final_mae_mm = last.cwiseAbs().sum() / 3.0;           // Eq. 4.4
  return e;
}

TestSetErrors Aggregate(const std::vector<std::vector<Vec3>>& predicted,
                        const std::vector<std::vector<Vec3>>& actual) {
  THROWCAM_CHECK(predicted.size() == actual.size() && !actual.empty(), "predicted",
                 predicted.size(), "actual", actual.size());
  TestSetErrors out;
  out.throws = static_cast<int>(actual.size());
  std::vector<double> finals;
  double square = 0.0, final_square = 0.0;
  for (size_t i = 0; i < actual.size(); ++i) {
    const PredictionErrors e = ErrorsOf(predicted[i], actual[i]);
    square += e.rmse_mm * e.rmse_mm;  // every throw has the same number of coordinates
    final_square += e.final_rmse_mm * e.final_rmse_mm;
    out.pooled.mae_mm += e.mae_mm;
    out.pooled.final_mae_mm += e.final_mae_mm;
    finals.push_back(e.final_rmse_mm);
  }
  const double n = static_cast<double>(actual.size());
  out.pooled.rmse_mm = std::sqrt(square / n);
  out.pooled.final_rmse_mm = std::sqrt(final_square / n);
  out.pooled.mae_mm /= n;
  out.pooled.final_mae_mm /= n;
  std::sort(finals.begin(), finals.end());
  const auto p95 = static_cast<size_t>(std::ceil(0.95 * n)) - 1;
  out.final_rmse_p95_mm = finals[std::min(p95, finals.size() - 1)];
  out.final_rmse_max_mm = finals.back();
  return out;
}

}  // namespace throwcam

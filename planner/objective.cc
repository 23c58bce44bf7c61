#include "planner/objective.h"

#include <algorithm>

#include "core/check.h"
#include "imaging/trajectory_errors.h"

namespace throwcam {

TrajectoryObjective::TrajectoryObjective(std::vector<Trajectory> throws, double radius_m,
                                         NoiseModel noise, double lost_frame_penalty_mm)
    : throws_(std::move(throws)),
      radius_m_(radius_m),
      noise_(std::move(noise)),
      penalty_mm_(lost_frame_penalty_mm) {
  THROWCAM_CHECK(!throws_.empty(), "the objective needs at least one throw");
  for (const Trajectory& t : throws_) frames_ = std::max(frames_, t.frames());
}

ObjectiveValue PenalisedObjective(
    const std::vector<std::vector<std::optional<double>>>& errors_per_throw, double penalty_mm) {
  ObjectiveValue out;
  const double n = static_cast<double>(errors_per_throw.size());
  for (const std::vector<std::optional<double>>& errors : errors_per_throw) {
    TrajectoryErrors e = SumTrajectoryErrors(errors);
    // Penalties for lost frames, in the sub-trajectory each belongs to.
    const int frames = static_cast<int>(errors.size());
    const auto ranges = SubTrajectoryRanges(frames);
    for (int k = 0; k < frames; ++k) {
      if (errors[static_cast<size_t>(k)]) continue;
      e.total_mm += penalty_mm;
      for (size_t s = 0; s < 4; ++s) {
        if (k >= ranges[s].first && k < ranges[s].second) {
          e.sub_mm[s] += penalty_mm;
          out.sub_lost_frames[s] += 1.0 / n;
        }
      }
    }
    out.total_mm += e.total_mm / n;
    for (size_t s = 0; s < 4; ++s) out.sub_mm[s] += e.sub_mm[s] / n;
    out.lost_frames += e.lost_frames / n;
  }
  return out;
}

ObjectiveValue TrajectoryObjective::Evaluate(const std::vector<Camera>& cameras) const {
  std::vector<std::vector<std::optional<double>>> errors(throws_.size());
  for (size_t i = 0; i < throws_.size(); ++i) {
    errors[i].reserve(static_cast<size_t>(throws_[i].frames()));
    for (const Vec3& x : throws_[i].position_m) {
      const auto covariance = PredictCovariance(cameras, x, radius_m_, noise_);
      errors[i].push_back(covariance
                              ? std::optional<double>(1000.0 * ExpectedErrorNorm(*covariance))
                              : std::nullopt);
    }
  }
  return PenalisedObjective(errors, penalty_mm_);
}

}  // namespace throwcam

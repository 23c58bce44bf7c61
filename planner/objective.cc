#include "planner/objective.h"

#include <algorithm>
#include <atomic>

#include "core/check.h"
#include "imaging/trajectory_errors.h"

namespace throwcam {
namespace {

std::atomic<std::uint64_t> next_objective_id{1};

bool SameCamera(const Camera& a, const Camera& b) {
  const Intrinsics& x = a.intrinsics;
  const Intrinsics& y = b.intrinsics;
  return x.width_px == y.width_px && x.height_px == y.height_px && x.fx_px == y.fx_px &&
         x.fy_px == y.fy_px && x.cx_px == y.cx_px && x.cy_px == y.cy_px && x.model == y.model &&
         x.distortion == y.distortion && a.pose.rotation == b.pose.rotation &&
         a.pose.translation == b.pose.translation;
}

// The contributions of the cameras an objective last saw, by their place in its camera list,
// for every frame of its throws in order. One per thread: objectives are evaluated from
// several at once (grid search).
struct KeptContributions {
  std::uint64_t objective = 0;
  std::vector<Camera> cameras;
  std::vector<std::vector<CameraContribution>> frames;
};
thread_local KeptContributions kept;

}  // namespace

TrajectoryObjective::TrajectoryObjective(std::vector<Trajectory> throws, double radius_m,
                                         NoiseModel noise, double lost_frame_penalty_mm,
                                         SceneModel scene)
    : throws_(std::move(throws)),
      radius_m_(radius_m),
      noise_(std::move(noise)),
      scene_(std::move(scene)),
      penalty_mm_(lost_frame_penalty_mm) {
  THROWCAM_CHECK(!throws_.empty(), "the objective needs at least one throw");
  id_ = next_objective_id.fetch_add(1);
  for (const Trajectory& t : throws_) frames_ = std::max(frames_, t.frames());
}

void TrajectoryObjective::SetSpread(std::vector<Trajectory> spread) {
  spread_ = std::move(spread);
  id_ = next_objective_id.fetch_add(1);  // the kept contributions cover other frames now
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

ObjectiveValue ExpectedObjective(const std::vector<std::vector<FrameForecast>>& frames_per_throw,
                                 double penalty_mm) {
  ObjectiveValue out;
  const double n = static_cast<double>(frames_per_throw.size());
  for (const std::vector<FrameForecast>& frames : frames_per_throw) {
    const int count = static_cast<int>(frames.size());
    const auto ranges = SubTrajectoryRanges(count);
    for (int k = 0; k < count; ++k) {
      const FrameForecast& f = frames[static_cast<size_t>(k)];
      const double p = f.error_mm ? f.lost_probability : 1.0;
      const double e = f.error_mm ? (1.0 - p) * *f.error_mm + p * penalty_mm : penalty_mm;
      out.total_mm += e / n;
      out.lost_frames += p / n;
      for (size_t s = 0; s < 4; ++s) {
        if (k < ranges[s].first || k >= ranges[s].second) continue;
        out.sub_mm[s] += e / n;
        out.sub_lost_frames[s] += p / n;
      }
    }
  }
  return out;
}

std::vector<std::vector<FrameForecast>> TrajectoryObjective::Forecast(
    const std::vector<Camera>& cameras) const {
  if (kept.objective != id_) {
    kept.objective = id_;
    kept.cameras.clear();
    kept.frames.clear();
  }
  kept.cameras.resize(cameras.size());
  kept.frames.resize(cameras.size());
  for (size_t c = 0; c < cameras.size(); ++c) {
    std::vector<CameraContribution>& frames = kept.frames[c];
    if (!frames.empty() && SameCamera(kept.cameras[c], cameras[c])) continue;
    kept.cameras[c] = cameras[c];
    frames.clear();
    for (const std::vector<Trajectory>* set : {&throws_, &spread_}) {
      for (const Trajectory& t : *set) {
        for (const Vec3& x : t.position_m) {
          frames.push_back(
              ContributionOf(cameras[c], static_cast<int>(c), x, radius_m_, noise_, scene_));
        }
      }
    }
  }
  // Which frames the spread loses somewhere (after the throws' frames in the kept lists).
  std::vector<char> spread_lost(static_cast<size_t>(frames_), 0);
  size_t frame = 0;
  for (const Trajectory& t : throws_) frame += t.position_m.size();
  for (const Trajectory& t : spread_) {
    for (size_t k = 0; k < t.position_m.size(); ++k, ++frame) {
      FusedInformation fused;
      for (size_t c = 0; c < cameras.size(); ++c) fused.Add(kept.frames[c][frame]);
      double lost = 1.0;
      if (k < spread_lost.size() && (!fused.Result(&lost) || lost >= 0.5)) spread_lost[k] = 1;
    }
  }
  std::vector<std::vector<FrameForecast>> out(throws_.size());
  frame = 0;
  for (size_t i = 0; i < throws_.size(); ++i) {
    out[i].reserve(static_cast<size_t>(throws_[i].frames()));
    for (size_t k = 0; k < throws_[i].position_m.size(); ++k, ++frame) {
      FusedInformation fused;
      for (size_t c = 0; c < cameras.size(); ++c) fused.Add(kept.frames[c][frame]);
      FrameForecast f;
      const std::optional<Mat3> information = fused.Result(&f.lost_probability);
      if (information && !spread_lost[k]) {
        f.error_mm = 1000.0 * ExpectedErrorNorm(information->inverse());
      }
      out[i].push_back(f);
    }
  }
  return out;
}

ObjectiveValue TrajectoryObjective::Evaluate(const std::vector<Camera>& cameras) const {
  return ExpectedObjective(Forecast(cameras), penalty_mm_);
}

}  // namespace throwcam

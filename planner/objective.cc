#include "planner/objective.h"

#include <algorithm>
#include <array>
#include <Eigen/Eigenvalues>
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
  std::vector<std::vector<BudgetedContribution>> budgeted;  // under a real rig's budget
};
// A few objectives' at once: a network's lanes are evaluated in turn on every set, and each
// lane keeps its own (the least recently used goes). Three: a network of three lanes; one of
// more recomputes its fixed cameras on each evaluation (correct, slower).
constexpr size_t kKeptObjectives = 3;
struct KeptSlots {
  std::array<KeptContributions, kKeptObjectives> slots;
  std::array<std::uint64_t, kKeptObjectives> used{};
  std::uint64_t clock = 0;
  // The objective's kept contributions: its slot, or the least recently used one emptied.
  KeptContributions& For(std::uint64_t objective) {
    size_t pick = 0;
    for (size_t i = 0; i < kKeptObjectives; ++i) {
      if (slots[i].objective == objective) {
        used[i] = ++clock;
        return slots[i];
      }
      if (used[i] < used[pick]) pick = i;
    }
    used[pick] = ++clock;
    KeptContributions& k = slots[pick];
    k.objective = objective;
    k.cameras.clear();
    k.frames.clear();
    k.budgeted.clear();
    return k;
  }
};
thread_local KeptSlots kept_slots;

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

void TrajectoryObjective::SetBudget(RigBudget budget) {
  budget_ = std::move(budget);
  real_ = !budget_.IsIdeal();
  id_ = next_objective_id.fetch_add(1);  // the kept contributions are of another kind now
}

void TrajectoryObjective::SetCameraNoise(std::vector<std::pair<std::string, double>> noise_by_name) {
  noise_by_name_ = std::move(noise_by_name);
  id_ = next_objective_id.fetch_add(1);
}

const SceneModel& TrajectoryObjective::SceneOf(const std::vector<Camera>& cameras,
                                               SceneModel& storage) const {
  if (noise_by_name_.empty()) return scene_;
  storage = scene_;
  SceneModel& scene = storage;
  for (size_t c = 0; c < cameras.size(); ++c) {
    for (const auto& [name, noise_dn] : noise_by_name_) {
      if (name != cameras[c].name) continue;
      if (scene.camera_noise_dn.size() <= c) {
        scene.camera_noise_dn.resize(c + 1, scene.noise_sigma_dn);
      }
      scene.camera_noise_dn[c] = noise_dn;
    }
  }
  return scene;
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

std::vector<std::vector<FrameForecast>> TrajectoryObjective::BudgetForecast(
    const std::vector<Camera>& cameras,
    std::vector<std::vector<std::optional<FrameErrorBudget>>>* budgets) const {
  KeptContributions& kept = kept_slots.For(id_);
  kept.cameras.resize(cameras.size());
  kept.budgeted.resize(cameras.size());
  SceneModel named;
  const SceneModel& scene = SceneOf(cameras, named);
  for (size_t c = 0; c < cameras.size(); ++c) {
    std::vector<BudgetedContribution>& frames = kept.budgeted[c];
    if (!frames.empty() && SameCamera(kept.cameras[c], cameras[c]) &&
        kept.cameras[c].name == cameras[c].name) {
      continue;
    }
    kept.cameras[c] = cameras[c];
    frames.clear();
    const CameraTolerance& tolerance = budget_.Named(cameras[c].name);
    const RigVector variances = DeviationVariances(tolerance);
    for (const std::vector<Trajectory>* set : {&throws_, &spread_}) {
      for (const Trajectory& t : *set) {
        for (size_t k = 0; k < t.position_m.size(); ++k) {
          frames.push_back(BudgetedContributionOf(cameras[c], static_cast<int>(c), t.position_m[k],
                                                  t.velocity_m_s[k], radius_m_, noise_, scene,
                                                  tolerance, variances,
                                                  budget_.out_of_roundness_m));
        }
      }
    }
  }
  // Which frames the spread loses somewhere: none of the cameras measures it, or their
  // measurements do not make it observable, or the chance that none does is a half or more.
  std::vector<char> spread_lost(static_cast<size_t>(frames_), 0);
  size_t frame = 0;
  for (const Trajectory& t : throws_) frame += t.position_m.size();
  for (const Trajectory& t : spread_) {
    for (size_t k = 0; k < t.position_m.size(); ++k, ++frame) {
      Mat3 information = Mat3::Zero();
      double lost = 1.0;
      int seeing = 0;
      for (size_t c = 0; c < cameras.size(); ++c) {
        const BudgetedContribution& b = kept.budgeted[c][frame];
        lost *= 1.0 - b.detect_probability;
        if (!b.measured) continue;
        information += b.view.jacobian.leftCols<3>().transpose() * b.view.weight *
                       b.view.jacobian.leftCols<3>();
        ++seeing;
      }
      bool seen = seeing > 0 && lost < 0.5;
      if (seen) {
        Eigen::SelfAdjointEigenSolver<Mat3> eig;
        eig.computeDirect(information, Eigen::EigenvaluesOnly);
        seen = eig.eigenvalues()[0] > 1e-12 * eig.eigenvalues()[2];
      }
      if (k < spread_lost.size() && !seen) spread_lost[k] = 1;
    }
  }
  std::vector<double> clocks;
  for (const Camera& c : cameras) clocks.push_back(budget_.Named(c.name).clock_sigma_s);
  std::vector<std::vector<FrameForecast>> out(throws_.size());
  if (budgets) budgets->assign(throws_.size(), {});
  frame = 0;
  for (size_t i = 0; i < throws_.size(); ++i) {
    const size_t n = throws_[i].position_m.size();
    std::vector<std::vector<const BudgetedContribution*>> views(n);
    for (size_t k = 0; k < n; ++k) {
      for (size_t c = 0; c < cameras.size(); ++c) views[k].push_back(&kept.budgeted[c][frame + k]);
    }
    frame += n;
    const std::vector<FrameBudgetForecast> fused =
        FuseFlightBudget(views, clocks, budget_.radius_sigma_m);
    out[i].reserve(n);
    for (size_t k = 0; k < n; ++k) {
      FrameForecast f;
      f.lost_probability = fused[k].lost_probability;
      if (fused[k].budget && !spread_lost[k]) {
        f.error_mm = 1000.0 * ExpectedErrorNorm(fused[k].budget->total);
        if (budgets) (*budgets)[i].push_back(fused[k].budget);
      } else if (budgets) {
        (*budgets)[i].push_back(std::nullopt);
      }
      out[i].push_back(f);
    }
  }
  return out;
}

ErrorBreakdown TrajectoryObjective::Breakdown(const std::vector<Camera>& cameras) const {
  ErrorBreakdown out;
  std::vector<std::vector<std::optional<FrameErrorBudget>>> budgets;
  if (real_) {
    BudgetForecast(cameras, &budgets);
  } else {
    // Without a budget every frame's error is its pixel noise.
    SceneModel named;
    const SceneModel& scene = SceneOf(cameras, named);
    const std::vector<std::vector<FrameForecast>> f = Forecast(cameras);
    budgets.resize(f.size());
    for (size_t i = 0; i < throws_.size(); ++i) {
      for (size_t k = 0; k < throws_[i].position_m.size(); ++k) {
        std::optional<FrameErrorBudget> b;
        if (f[i][k].error_mm) {
          double lost = 0.0;
          const auto cov = PredictCovariance(cameras, throws_[i].position_m[k], radius_m_, noise_,
                                             scene, &lost);
          if (cov) {
            b = FrameErrorBudget{};
            b->total = *cov;
            b->by_source[static_cast<size_t>(ErrorSource::kPixelNoise)] = *cov;
          }
        }
        budgets[i].push_back(b);
      }
    }
  }
  std::array<double, kErrorSources> variance{};
  const double n = static_cast<double>(throws_.size());
  for (const auto& throw_budgets : budgets) AddToBreakdown(throw_budgets, 1.0 / n, out, variance);
  FinishBreakdown(variance, out);
  return out;
}

std::vector<std::vector<FrameForecast>> TrajectoryObjective::Forecast(
    const std::vector<Camera>& cameras) const {
  if (real_) return BudgetForecast(cameras, nullptr);
  KeptContributions& kept = kept_slots.For(id_);
  kept.cameras.resize(cameras.size());
  kept.frames.resize(cameras.size());
  SceneModel named;
  const SceneModel& scene = SceneOf(cameras, named);
  for (size_t c = 0; c < cameras.size(); ++c) {
    std::vector<CameraContribution>& frames = kept.frames[c];
    if (!frames.empty() && SameCamera(kept.cameras[c], cameras[c]) &&
        kept.cameras[c].name == cameras[c].name) {
      continue;
    }
    kept.cameras[c] = cameras[c];
    frames.clear();
    for (const std::vector<Trajectory>* set : {&throws_, &spread_}) {
      for (const Trajectory& t : *set) {
        for (const Vec3& x : t.position_m) {
          frames.push_back(
              ContributionOf(cameras[c], static_cast<int>(c), x, radius_m_, noise_, scene));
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

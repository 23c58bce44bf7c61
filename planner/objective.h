// The planner's objective: the expected reconstruction error of a camera set along the
// study's throws, from the analytic error model, summed per the paper: over all frames
// (Eq. 3.2) and over the four sub-trajectories (Algorithm 2, Eq. 3.3-3.6), averaged over the
// throws. A frame too few cameras see counts as lost and adds a fixed penalty
// (PlannerOptions::lost_frame_penalty_mm), so that seeing the ball always beats not seeing it.
#pragma once

#include <cstdint>

#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "dynamics/trajectory.h"
#include "imaging/camera.h"
#include "imaging/error_budget.h"
#include "imaging/error_model.h"
#include "imaging/rig.h"

namespace throwcam {

struct ObjectiveValue {
  double total_mm = 0.0;                        // Eq. 3.2 with penalties, mean over throws
  std::array<double, 4> sub_mm = {0, 0, 0, 0};  // Eq. 3.3-3.6 with penalties
  double lost_frames = 0.0;                     // mean over throws
  std::array<double, 4> sub_lost_frames = {0, 0, 0, 0};  // per sub-trajectory, mean over throws
};

// The objective of per-frame errors, one list per throw (empty: frame lost): Eq. 3.2-3.6 with
// each lost frame at `penalty_mm`, averaged over the throws. The analytic objective below and
// the image-pipeline scores of grid, plan and subsets all sum through it.
ObjectiveValue PenalisedObjective(
    const std::vector<std::vector<std::optional<double>>>& errors_per_throw, double penalty_mm);

// A predicted frame: its expected error when reconstructed (empty: it cannot be) and the
// probability that it is lost all the same (every camera's detector refusing it).
struct FrameForecast {
  std::optional<double> error_mm;
  double lost_probability = 0.0;
};
// Eq. 3.2-3.6 of expected errors: a frame counts (1 - p) e + p penalty, lost frames p.
ObjectiveValue ExpectedObjective(const std::vector<std::vector<FrameForecast>>& frames_per_throw,
                                 double penalty_mm);

// What the planner minimises over camera sets: the paper's trajectory error (below) or the
// catch point's (catch_objective.h).
class Objective {
 public:
  virtual ~Objective() = default;
  virtual ObjectiveValue Evaluate(const std::vector<Camera>& cameras) const = 0;
  // The set's error budget under the objective's rig (without one: all pixel noise).
  virtual ErrorBreakdown Breakdown(const std::vector<Camera>& cameras) const = 0;
  // The throws it is evaluated on, and their most frames.
  virtual const std::vector<Trajectory>& throws() const = 0;
  virtual int frames() const = 0;
};

class TrajectoryObjective : public Objective {
 public:
  // In a scene, the model sees what hides the ball and what lies behind it.
  TrajectoryObjective(std::vector<Trajectory> throws, double radius_m, NoiseModel noise,
                      double lost_frame_penalty_mm, SceneModel scene = {});

  ObjectiveValue Evaluate(const std::vector<Camera>& cameras) const override;
  // Every frame of every throw, forecast. Each camera's contributions to every frame are kept
  // (per thread) for the camera last seen in its place in `cameras`: a search that holds some
  // cameras fixed (greedy's earlier ones) pays for the moving ones only. The same answer to
  // the last bit as computing them afresh.
  std::vector<std::vector<FrameForecast>> Forecast(const std::vector<Camera>& cameras) const;
  int frames() const override { return frames_; }
  const std::vector<Trajectory>& throws() const override { return throws_; }

  // Throws at the edges of the launch's spread (LaunchSpreadThrows): frame k of every throw
  // counts as lost unless each of them, where it has a frame k, has it measured (a camera
  // expects to, and the chance that none does is under one half). A plan then sees each
  // frame wherever in the spread the throw goes, not only in the throws it averages over.
  void SetSpread(std::vector<Trajectory> spread);
  const std::vector<Trajectory>& spread() const { return spread_; }

  // A real rig's budget (rig.h, error_budget.h): each camera's tolerance by its name (a camera
  // the budget does not name has its fallback's). The expected error is then the throw's
  // reconstruction under it: random parts frame by frame, systematic ones correlated over the
  // throw's frames, the ball's radius estimated from them. An ideal budget is the objective
  // without one.
  void SetBudget(RigBudget budget);
  const RigBudget& budget() const { return budget_; }
  ErrorBreakdown Breakdown(const std::vector<Camera>& cameras) const override;

  // Sensor noise (8-bit grey levels) by camera name: cameras of different bodies in one set
  // (a network's). A camera whose name is not listed has the scene's noise for its place.
  void SetCameraNoise(std::vector<std::pair<std::string, double>> noise_by_name);

 private:
  // The scene as a set of cameras sees it: each named camera's own sensor noise in its place
  // (built in `storage`); the objective's own scene when no camera has its own noise.
  const SceneModel& SceneOf(const std::vector<Camera>& cameras, SceneModel& storage) const;

  // Forecast under the budget, and each frame's budget (empty where not forecast).
  std::vector<std::vector<FrameForecast>> BudgetForecast(
      const std::vector<Camera>& cameras,
      std::vector<std::vector<std::optional<FrameErrorBudget>>>* budgets) const;

  std::vector<Trajectory> throws_;
  std::vector<Trajectory> spread_;
  RigBudget budget_;
  bool real_ = false;
  double radius_m_;
  NoiseModel noise_;
  SceneModel scene_;
  std::vector<std::pair<std::string, double>> noise_by_name_;
  double penalty_mm_;
  int frames_ = 0;
  std::uint64_t id_ = 0;  // tells this objective's kept contributions from another's
};

}  // namespace throwcam

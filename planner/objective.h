// The planner's objective: the expected reconstruction error of a camera set along the
// study's throws, from the analytic error model, summed per the paper: over all frames
// (Eq. 3.2) and over the four sub-trajectories (Algorithm 2, Eq. 3.3-3.6), averaged over the
// throws. A frame too few cameras see counts as lost and adds a fixed penalty
// (PlannerOptions::lost_frame_penalty_mm), so that seeing the ball always beats not seeing it.
#pragma once

#include <array>
#include <vector>

#include "dynamics/trajectory.h"
#include "imaging/camera.h"
#include "imaging/error_model.h"

namespace throwcam {

struct ObjectiveValue {
  double total_mm = 0.0;                        // Eq. 3.2 with penalties, mean over throws
  std::array<double, 4> sub_mm = {0, 0, 0, 0};  // Eq. 3.3-3.6 with penalties
  double lost_frames = 0.0;                     // mean over throws
};

class TrajectoryObjective {
 public:
  TrajectoryObjective(std::vector<Trajectory> throws, double radius_m, NoiseModel noise,
                      double lost_frame_penalty_mm);

  ObjectiveValue Evaluate(const std::vector<Camera>& cameras) const;
  int frames() const { return frames_; }
  const std::vector<Trajectory>& throws() const { return throws_; }

 private:
  std::vector<Trajectory> throws_;
  double radius_m_;
  NoiseModel noise_;
  double penalty_mm_;
  int frames_ = 0;
};

}  // namespace throwcam

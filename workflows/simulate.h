// Flying a study's throws: each drawn from the study seed with the launch jitter, sampled at
// the frame times until the catch plane. The throws are handed out one at a time (streaming);
// the summary holds where they crossed the plane.
#pragma once

#include <functional>

#include "dynamics/launch.h"
#include "dynamics/trajectory.h"
#include "studies/study.h"
#include "workflows/progress.h"

namespace throwcam {

struct SimulateSummary {
  int throws = 0;
  int min_frames = 0;
  int max_frames = 0;
  int caught = 0;  // throws that reached the catch plane
  Vec3 catch_mean_m = Vec3::Zero();
  Vec3 catch_std_m = Vec3::Zero();
  double catch_t_mean_s = 0.0;
  double catch_t_min_s = 0.0;
  double catch_t_max_s = 0.0;
  double mean_steps_per_throw = 0.0;  // CVODE's internal steps
};

// `on_throw(throw, flight)` in throw order.
SimulateSummary Simulate(const Study& study,
                         const std::function<void(const Throw&, const Trajectory&)>& on_throw,
                         const ProgressFn& progress = {});

}  // namespace throwcam

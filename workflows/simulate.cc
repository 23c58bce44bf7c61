#include "workflows/simulate.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "dynamics/cvode_integrator.h"

namespace throwcam {

SimulateSummary Simulate(const Study& study,
                         const std::function<void(const Throw&, const Trajectory&)>& on_throw,
                         const ProgressFn& progress) {
  const auto seed = static_cast<std::uint64_t>(study.seed);
  CvodeIntegrator integrator;
  ProgressCounter counter(progress, "simulate", study.launch.throws);
  SimulateSummary s;
  s.throws = study.launch.throws;
  s.min_frames = std::numeric_limits<int>::max();
  double steps = 0.0;
  Vec3 catch_sum = Vec3::Zero();
  Vec3 catch_sq = Vec3::Zero();
  double t_sum = 0.0;
  s.catch_t_min_s = std::numeric_limits<double>::infinity();
  s.catch_t_max_s = -s.catch_t_min_s;
  for (int i = 0; i < study.launch.throws; ++i) {
    const Throw t = DrawThrow(study.launch, study.object, seed, i);
    const Trajectory f = integrator.Fly(t, study.environment, study.capture);
    steps += static_cast<double>(integrator.last_summary().steps);
    s.min_frames = std::min(s.min_frames, f.frames());
    s.max_frames = std::max(s.max_frames, f.frames());
    if (f.catch_event) {
      const CatchEvent& c = *f.catch_event;
      ++s.caught;
      catch_sum += c.position_m;
      catch_sq += c.position_m.cwiseProduct(c.position_m);
      t_sum += c.t_s;
      s.catch_t_min_s = std::min(s.catch_t_min_s, c.t_s);
      s.catch_t_max_s = std::max(s.catch_t_max_s, c.t_s);
    }
    if (on_throw) on_throw(t, f);
    counter.Tick();
  }
  if (s.caught > 0) {
    s.catch_mean_m = catch_sum / s.caught;
    s.catch_t_mean_s = t_sum / s.caught;
    const Vec3 var =
        (catch_sq / s.caught - s.catch_mean_m.cwiseProduct(s.catch_mean_m)).cwiseMax(0.0);
    s.catch_std_m = var.cwiseSqrt();
  }
  s.mean_steps_per_throw = steps / static_cast<double>(s.throws);
  return s;
}

}  // namespace throwcam

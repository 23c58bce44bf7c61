// The flight of a launch state as the estimators model it, with its sensitivities, by SUNDIALS
// CVODES (forward sensitivity analysis, the sensitivity equations' right-hand side analytic):
//   p' = v,  v' = g - k |v| v + k_L |v| (s x v),
// k the drag per metre, k_L the lift per metre (the study's C_L) and s the spin state: the
// spin scaled so that |s x v^| = 1 at the start, which makes the lift linear in it (the online
// filter's model, prediction/catch_filter.h). Positions and velocities at the requested times and
// d p(t) / d (v0, k, s): the flight is translation invariant, so d p(t) / d p0 is the
// identity and is not integrated. Not thread-safe: one per thread.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <vector>

#include "core/types.h"
#include "dynamics/cvode_integrator.h"

namespace throwcam {

struct LiftingFlight {
  Vec3 gravity_m_s2 = Vec3(0, 0, -9.81);
  double drag_per_m = 0.0;         // k
  double lift_per_m = 0.0;         // k_L (0: s has no effect)
  Vec3 spin_state = Vec3::Zero();  // s
};

// d p / d (v0 (3), k, s (3)).
using PositionSensitivity = Eigen::Matrix<double, 3, 7>;

struct SensitiveTrajectory {
  std::vector<Vec3> position_m;                 // at each requested time
  std::vector<Vec3> velocity_m_s;               // at each requested time
  std::vector<PositionSensitivity> d_position;  // empty unless asked for
  // Where the flight crosses y = catch_plane_y_m upward, when asked for and reached in time.
  std::optional<CatchEvent> catch_event;
};

class SensitivityIntegrator {
 public:
  explicit SensitivityIntegrator(CvodeOptions options = {});
  ~SensitivityIntegrator();
  SensitivityIntegrator(const SensitivityIntegrator&) = delete;
  SensitivityIntegrator& operator=(const SensitivityIntegrator&) = delete;

  // From (p0, v0) at t = 0 to `times_s` (>= 0, increasing). With `sensitivities`, the
  // d_position of each; with `catch_plane_y_m`, flown on past the last time to the plane.
  // Throws FlightError when CVODES cannot follow the flight.
  SensitiveTrajectory Fly(const LiftingFlight& model, const Vec3& p0, const Vec3& v0,
                          const std::vector<double>& times_s, bool sensitivities,
                          std::optional<double> catch_plane_y_m = std::nullopt);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  CvodeOptions options_;
};

}  // namespace throwcam

// Integrates the flight ODE with SUNDIALS CVODE (Adams-Moulton, fixed-point nonlinear solver:
// the 6-state system is not stiff). One solver is created per integrator and re-initialised
// per throw (CVodeReInit); frames are CVODE's interpolated outputs at t = k / fps, and the
// catch plane is found with CVODE's root finding (CVodeRootInit). Not thread-safe: use one
// integrator per thread.
#pragma once

#include <memory>
#include <string>

#include "core/check.h"
#include "dynamics/flight_model.h"
#include "dynamics/launch.h"
#include "dynamics/trajectory.h"

namespace throwcam {

// CVODE could not follow a flight (values that make it extremely stiff: a feather-light ball
// in thick air). The study's object, environment or launch is at fault, not the program.
class FlightError : public Error {
 public:
  using Error::Error;
};

struct CvodeOptions {
  double relative_tolerance = 1e-9;
  double absolute_tolerance = 1e-9;  // on positions (m) and velocities (m/s)
  int max_order = 12;                // Adams-Moulton order limit (CVODE's maximum is 12)
  long max_steps = 200000;
  double max_flight_s = 20.0;  // give up looking for the catch plane after this
};

struct IntegratorSummary {
  long steps = 0;
  long rhs_evaluations = 0;
  long root_evaluations = 0;
};

class CvodeIntegrator {
 public:
  explicit CvodeIntegrator(CvodeOptions options = {});
  ~CvodeIntegrator();
  CvodeIntegrator(const CvodeIntegrator&) = delete;
  CvodeIntegrator& operator=(const CvodeIntegrator&) = delete;

  // Precondition: the launch is before the catch plane (y0 < catch_plane_y_m).
  // With `follow_to_plane`, a flight whose frames all come before the catch plane is flown on
  // until it crosses it (catch_event); without, it stops at the last frame.
  Trajectory Fly(const FlightModel& model, const Vec3& position_m, const Vec3& velocity_m_s,
                 const CaptureOptions& capture, bool follow_to_plane = true);
  Trajectory Fly(const Throw& t, const Environment& environment, const CaptureOptions& capture);

  // Counters of the last Fly().
  const IntegratorSummary& last_summary() const { return summary_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  CvodeOptions options_;
  IntegratorSummary summary_;
};

}  // namespace throwcam

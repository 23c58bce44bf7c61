// The flight ODE with SUNDIALS ARKODE's explicit Runge-Kutta stepper (ERKStep): an embedded
// pair with adaptive steps, frames from ARKODE's dense output at t = k / fps, the catch plane
// by its root finding. The same contract as CvodeIntegrator (cvode_integrator.h), for the
// measured question of which of SUNDIALS' integrators flies a throw cheapest at a given
// accuracy (bench/dynamics_bench.cc). Not thread-safe: one integrator per thread.
#pragma once

#include <memory>

#include "dynamics/cvode_integrator.h"

namespace throwcam {

enum class ErkMethod { kDormandPrince45, kVerner56, kFehlberg78 };

struct ErkOptions {
  ErkMethod method = ErkMethod::kVerner56;
  double relative_tolerance = 1e-9;
  double absolute_tolerance = 1e-9;
  long max_steps = 200000;
  double max_flight_s = 20.0;
};

class ErkIntegrator {
 public:
  explicit ErkIntegrator(ErkOptions options = {});
  ~ErkIntegrator();
  ErkIntegrator(const ErkIntegrator&) = delete;
  ErkIntegrator& operator=(const ErkIntegrator&) = delete;

  // As CvodeIntegrator::Fly; FlightError when ARKODE cannot follow the flight.
  Trajectory Fly(const FlightModel& model, const Vec3& position_m, const Vec3& velocity_m_s,
                 const CaptureOptions& capture, bool follow_to_plane = true);
  Trajectory Fly(const Throw& t, const Environment& environment, const CaptureOptions& capture);

  const IntegratorSummary& last_summary() const { return summary_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  ErkOptions options_;
  IntegratorSummary summary_;
};

}  // namespace throwcam

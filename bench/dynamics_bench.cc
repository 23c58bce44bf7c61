// Flight integration: one throw of the paper scene (17 frames + catch event), and 1000 throws;
// a tumbling part's (a rigid body, 13 states) over the same frames.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>

#include "dynamics/cvode_integrator.h"
#include "dynamics/erk_integrator.h"
#include "dynamics/rigid_body.h"

namespace throwcam {
namespace {

void BM_OneThrow(benchmark::State& state) {
  CvodeIntegrator integrator;
  Throw t;  // paper defaults: 11 m/s, 8 degrees, tennis ball
  const Environment air;
  const CaptureOptions capture;
  for (auto _ : state) {
    Trajectory flight = integrator.Fly(t, air, capture);
    benchmark::DoNotOptimize(flight);
  }
  state.counters["steps"] = static_cast<double>(integrator.last_summary().steps);
  state.counters["rhs"] = static_cast<double>(integrator.last_summary().rhs_evaluations);
}
BENCHMARK(BM_OneThrow);

// The largest distance (um) of a flight's frames and catch point from a tight reference (CVODE
// at rtol = atol = 1e-13).
double ErrorUm(const Trajectory& flight, const Throw& t, const Environment& air,
               const CaptureOptions& capture) {
  CvodeOptions tight;
  tight.relative_tolerance = tight.absolute_tolerance = 1e-13;
  CvodeIntegrator reference(tight);
  const Trajectory truth = reference.Fly(t, air, capture);
  double worst = 0.0;
  for (size_t k = 0; k < truth.position_m.size() && k < flight.position_m.size(); ++k) {
    worst = std::max(worst, (truth.position_m[k] - flight.position_m[k]).norm());
  }
  if (truth.catch_event && flight.catch_event) {
    worst = std::max(worst, (truth.catch_event->position_m - flight.catch_event->position_m).norm());
  }
  return 1e6 * worst;
}

// One throw of the paper's defaults by `integrator`, with its steps, right-hand sides and its
// error against the reference.
template <class Integrator>
void FlyOneThrow(benchmark::State& state, Integrator& integrator) {
  const Throw t;
  const Environment air;
  const CaptureOptions capture;
  Trajectory flight;
  for (auto _ : state) {
    flight = integrator.Fly(t, air, capture);
    benchmark::DoNotOptimize(flight);
  }
  state.counters["steps"] = static_cast<double>(integrator.last_summary().steps);
  state.counters["rhs"] = static_cast<double>(integrator.last_summary().rhs_evaluations);
  state.counters["error_um"] = ErrorUm(flight, t, air, capture);
}

// CVODE at a given tolerance (1e-<arg>).
void BM_OneThrowCvodeTolerance(benchmark::State& state) {
  CvodeOptions options;
  options.relative_tolerance = options.absolute_tolerance =
      std::pow(10.0, -static_cast<double>(state.range(0)));
  CvodeIntegrator integrator(options);
  FlyOneThrow(state, integrator);
}
BENCHMARK(BM_OneThrowCvodeTolerance)->Arg(9)->Arg(7)->Arg(5);

// ARKODE's explicit Runge-Kutta pairs (0: Dormand-Prince 5(4), 1: Verner 6(5), 2: Fehlberg
// 8(7)) at a tolerance of 1e-<second arg>.
void BM_OneThrowErk(benchmark::State& state) {
  ErkOptions options;
  options.method = static_cast<ErkMethod>(state.range(0));
  options.relative_tolerance = options.absolute_tolerance =
      std::pow(10.0, -static_cast<double>(state.range(1)));
  ErkIntegrator integrator(options);
  FlyOneThrow(state, integrator);
}
BENCHMARK(BM_OneThrowErk)->ArgsProduct({{0, 1, 2}, {9, 7, 5}});

void BM_ThousandThrows(benchmark::State& state) {
  CvodeIntegrator integrator;
  LaunchOptions options;
  options.jitter.speed_m_s = 0.3;
  options.jitter.azimuth_deg = 2;
  options.jitter.inclination_deg = 2;
  options.throws = 1000;
  const std::vector<Throw> throws = DrawThrows(options, ObjectProperties{}, 42);
  const Environment air;
  const CaptureOptions capture;
  for (auto _ : state) {
    for (const Throw& t : throws) {
      Trajectory flight = integrator.Fly(t, air, capture);
      benchmark::DoNotOptimize(flight);
    }
  }
  state.counters["per_throw_us"] = benchmark::Counter(
      1000.0 * state.iterations(), benchmark::Counter::kIsRate | benchmark::Counter::kInvert,
      benchmark::Counter::kIs1000);
}
BENCHMARK(BM_ThousandThrows)->Unit(benchmark::kMillisecond);

// The aluminium cylinder of issue 34 (20 mm x 60 mm) thrown as the paper's ball, tumbling at
// 30 rad/s about an axis across it: in vacuum (/0) and with drag on its projected area (/1),
// at the ball's default tolerances (1e-10).
void BM_OneTumblingPart(benchmark::State& state) {
  RigidBodyModel model;
  model.mass = SolidCylinder(2700.0 * kPi * 1e-4 * 0.06, 0.01, 0.06);
  if (state.range(0) == 1) {
    RigidBodyAero aero;
    aero.drag_coefficient = 0.9;
    aero.projected_area_m2 = [](const Vec3& u) { return CylinderProjectedArea(0.01, 0.06, u); };
    model.aero = aero;
  }
  Throw t;
  AttitudeLaunch attitude;
  attitude.angular_velocity_body_rad_s = Vec3(30.0, 2.0, 5.0);
  const RigidBodyState launch = RigidLaunchOf(t, attitude, 1);
  RigidBodyIntegrator integrator;
  const CaptureOptions capture;
  for (auto _ : state) {
    RigidTrajectory flight = integrator.Fly(model, launch, capture);
    benchmark::DoNotOptimize(flight);
  }
}
BENCHMARK(BM_OneTumblingPart)->Arg(0)->Arg(1);

}  // namespace
}  // namespace throwcam

BENCHMARK_MAIN();

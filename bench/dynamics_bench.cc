// Flight integration: one throw of the paper scene (17 frames + catch event), and 1000 throws.
#include <benchmark/benchmark.h>

#include "dynamics/cvode_integrator.h"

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

}  // namespace
}  // namespace throwcam

BENCHMARK_MAIN();

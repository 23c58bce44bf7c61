// One catch-point prediction (12 frames in, 5 out) per model, as the catching robot calls it:
// the paper's Bi-LSTM (50 units each way), the physics predictor (fit + fly on), the
// parabola, and k-NN over 2700 training throws. Noisy observations (0.3 mm) of realistic
// throws (+/-0.3 m/s, +/-2 degrees, C_d 0.35-0.55).
#include <benchmark/benchmark.h>

#include "core/random.h"
#include "dynamics/cvode_integrator.h"
#include "dynamics/flight_model.h"
#include "imaging/error_model.h"
#include "prediction/bilstm.h"
#include "prediction/catch_filter.h"
#include "prediction/knn_predictor.h"
#include "prediction/physics_predictor.h"

namespace throwcam {
namespace {

// With `lift`, the realistic study's spin (+/-5 rad/s per axis) and Magnus lift (C_L 0.02).
FlightPrior Prior(bool lift = false) {
  FlightPrior p;
  p.object.drag_coefficient = 0.45;
  p.capture.catch_plane_y_m = 3.1;
  p.drag_jitter = 0.1;
  if (lift) {
    p.object.lift_coefficient = 0.02;
    p.spin_jitter_rad_s = Vec3(5, 5, 5);
  }
  return p;
}

PredictionDataset MakeDataset(int throws, bool lift = false) {
  const FlightPrior prior = Prior(lift);
  LaunchOptions launch;
  launch.jitter.speed_m_s = 0.3;
  launch.jitter.azimuth_deg = 2;
  launch.jitter.inclination_deg = 2;
  launch.jitter.drag_coefficient = 0.1;
  launch.jitter.spin_rad_s = prior.spin_jitter_rad_s;
  CvodeIntegrator integrator;
  PredictionDataset data;
  for (int i = 0; i < throws; ++i) {
    const Throw t = DrawThrow(launch, prior.object, 7, i);
    const Trajectory f = integrator.Fly(t, prior.environment, prior.capture);
    Rng rng(7, static_cast<std::uint64_t>(i) + 100000);
    PredictionSample s;
    s.throw_index = i;
    s.split = i % 10 == 0 ? Split::kValidation : Split::kTrain;
    for (int k = 0; k < 12; ++k) {
      s.observed.t_s.push_back(f.t_s[static_cast<size_t>(k)]);
      s.observed.position_m.push_back(f.position_m[static_cast<size_t>(k)] +
                                      3e-4 * Vec3(rng.Normal(), rng.Normal(), rng.Normal()));
      s.observed.sigma_m.push_back(3e-4);
    }
    for (int k = 12; k < 17; ++k) {
      s.future_t_s.push_back(f.t_s[static_cast<size_t>(k)]);
      s.future_m.push_back(f.position_m[static_cast<size_t>(k)]);
    }
    data.samples.push_back(s);
  }
  return data;
}

void Run(benchmark::State& state, const Predictor& p, const PredictionDataset& data) {
  size_t i = 0;
  for (auto _ : state) {
    const PredictionSample& s = data.samples[i++ % data.samples.size()];
    PredictedTrack t = p.Predict(s.observed, s.future_t_s);
    benchmark::DoNotOptimize(t);
  }
}

void BM_PredictBiLstm(benchmark::State& state) {
  const PredictionDataset data = MakeDataset(100);
  BiLstmOptions options;  // the paper's 50 units each way; latency does not depend on training
  options.max_epochs = 1;
  const BiLstmPredictor model = BiLstmPredictor::Train(data, options, 1, nullptr);
  Run(state, model, data);
}
BENCHMARK(BM_PredictBiLstm)->Unit(benchmark::kMicrosecond);

// 0: drag fitted (4 sensitivities); 1: the spin's lift too (7).
void BM_PredictPhysics(benchmark::State& state) {
  const bool lift = state.range(0) == 1;
  const PhysicsPredictor p(Prior(lift), PhysicsOptions{});
  Run(state, p, MakeDataset(50, lift));
  state.SetLabel(lift ? "drag and lift fitted" : "drag fitted");
}
BENCHMARK(BM_PredictPhysics)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

void BM_PredictParabola(benchmark::State& state) {
  const ParabolaPredictor p(Prior());
  Run(state, p, MakeDataset(50));
}
BENCHMARK(BM_PredictParabola)->Unit(benchmark::kMicrosecond);

void BM_PredictKnn(benchmark::State& state) {
  const PredictionDataset data = MakeDataset(2700);
  const KnnPredictor p(data.Select(Split::kTrain), 5);
  Run(state, p, data);
}
BENCHMARK(BM_PredictKnn)->Unit(benchmark::kMicrosecond);

// The online filter (prediction/catch_filter.h) as the real-time path calls it: one frame set
// of three cameras (the paper's C1, C3, C4; analytic measurements) into the update, and the
// catch point with its covariance from the updated state.
struct FilterFixture {
  std::vector<Camera> cameras;
  std::vector<double> t_s;
  std::vector<std::vector<Measurement>> frames;

  FilterFixture() {
    SensorOptions sensor;
    sensor.resolution_px = {752, 480};
    sensor.pixel_pitch_m = 6e-6;
    sensor.focal_length_m = 6e-3;
    for (const Vec3& p : {Vec3(-0.2, -0.5, 0.1), Vec3(0.2, 2.9, 0.2), Vec3(0.1, 3.0, 0.4)}) {
      Camera c;
      c.intrinsics = Intrinsics::Ideal(sensor);
      c.pose = CameraPose::LookAt(p, Vec3::Zero());
      cameras.push_back(c);
    }
    const FlightPrior prior = Prior();
    const AnalyticSensor analytic(cameras, NoiseModel{});
    CvodeIntegrator integrator;
    const Trajectory f = integrator.Fly(FlightModel::Make(prior.object, prior.environment,
                                                          Vec3::Zero()),
                                        Vec3::Zero(), Vec3(0, 10.9, 1.5), prior.capture);
    Rng rng(9, 1);
    for (size_t k = 0; k < f.position_m.size(); ++k) {
      std::vector<Measurement> ms;
      for (int c = 0; c < 3; ++c) {
        ms.push_back(analytic.Measure(c, f.position_m[k], prior.object.radius_m, rng));
      }
      t_s.push_back(f.t_s[k]);
      frames.push_back(ms);
    }
  }
};

void BM_CatchFilterUpdate(benchmark::State& state) {
  const FilterFixture fx;
  CatchFilter filter(fx.cameras, Prior());
  for (int k = 0; k < 8; ++k) filter.Update(fx.t_s[static_cast<size_t>(k)], fx.frames[static_cast<size_t>(k)]);
  const CatchFilter warm = filter;
  size_t k = 8;
  for (auto _ : state) {
    if (k >= fx.frames.size()) {
      state.PauseTiming();
      filter = warm;
      k = 8;
      state.ResumeTiming();
    }
    benchmark::DoNotOptimize(filter.Update(fx.t_s[k], fx.frames[k]));
    ++k;
  }
}
BENCHMARK(BM_CatchFilterUpdate)->Unit(benchmark::kMicrosecond);

void BM_CatchFilterCatchPoint(benchmark::State& state) {
  const FilterFixture fx;
  CatchFilter filter(fx.cameras, Prior());
  for (int k = 0; k < 9; ++k) filter.Update(fx.t_s[static_cast<size_t>(k)], fx.frames[static_cast<size_t>(k)]);
  for (auto _ : state) benchmark::DoNotOptimize(filter.Estimate());
}
BENCHMARK(BM_CatchFilterCatchPoint)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace throwcam

BENCHMARK_MAIN();

#include "imaging/error_budget.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/random.h"
#include "imaging/error_model.h"
#include "imaging/reconstruction.h"
#include "imaging/rig.h"
#include "imaging/sphere_model.h"

namespace throwcam {
namespace {

constexpr double kBallRadius = 0.0322;
const Vec3 kGravity(0, 0, -9.81);

Camera AimedAt(const std::string& name, const Vec3& position) {
  Camera c;
  c.name = name;
  c.intrinsics = Intrinsics::Ideal(SensorOptions{});
  c.pose = CameraPose::LookAt(position, Vec3::Zero());
  return c;
}

// The paper's C1, C3, C4 and a drag-free throw like the paper's: 17 frames at 60 fps.
struct Scene {
  std::vector<Camera> cameras = {AimedAt("C1", Vec3(-0.2, -0.5, 0.1)),
                                 AimedAt("C3", Vec3(0.2, 2.9, 0.2)),
                                 AimedAt("C4", Vec3(0.1, 3.0, 0.4))};
  std::vector<double> t_s;
  std::vector<Vec3> position_m;
  std::vector<Vec3> velocity_m_s;
  Scene() {
    const Vec3 v0(0.0, 10.9, 1.53);
    for (int k = 0; k < 17; ++k) {
      const double t = k / 60.0;
      t_s.push_back(t);
      position_m.push_back(v0 * t + 0.5 * t * t * kGravity);
      velocity_m_s.push_back(v0 + t * kGravity);
    }
  }
};

RigBudget BudgetOf(const std::vector<Camera>& cameras, const RigOptions& rig) {
  RigBudget b;
  for (const Camera& c : cameras) {
    b.cameras.push_back(ToleranceOf(rig, c.name, 60.0));
    b.names.push_back(c.name);
  }
  b.fallback = ToleranceOf(rig, "", 60.0);
  b.radius_sigma_m = rig.object.radius_sigma_m;
  b.out_of_roundness_m = rig.object.out_of_roundness_m;
  return b;
}

// One throw measured by the true rig's cameras (their clocks, the true ball) with the analytic
// sensor, and reconstructed with the believed rig under the budget: each frame's error (m).
std::vector<std::optional<Vec3>> ObserveWithTrueRig(const Scene& scene, const RigBudget& budget,
                                                    const TrueRig& rig, const NoiseModel& noise,
                                                    int throw_index) {
  const AnalyticSensor sensor(rig.cameras, noise);
  std::vector<std::vector<Measurement>> frames;
  for (size_t k = 0; k < scene.t_s.size(); ++k) {
    std::vector<Measurement> ms;
    for (size_t c = 0; c < rig.cameras.size(); ++c) {
      Rng rng(99, (static_cast<std::uint64_t>(throw_index) * 100 + k) * 8 + c);
      const double late = rig.clock_offset_s[c] + rig.jitter_sigma_s[c] * rng.Normal();
      const double radius = rig.radius_m + rig.out_of_roundness_m * rng.Normal();
      ms.push_back(sensor.MeasureMoving(
          static_cast<int>(c),
          scene.position_m[k] + scene.velocity_m_s[k] * late + 0.5 * late * late * kGravity,
          scene.velocity_m_s[k] + late * kGravity, kGravity, rig.readout_s[c], radius, rng));
    }
    frames.push_back(ms);
  }
  const ThrowReconstruction r =
      ReconstructThrow(scene.cameras, budget, frames, scene.t_s, kBallRadius);
  std::vector<std::optional<Vec3>> out;
  for (size_t k = 0; k < frames.size(); ++k) {
    if (r.frames[k].ok()) {
      out.push_back(r.frames[k].position_m - scene.position_m[k]);
    } else {
      out.push_back(std::nullopt);
    }
  }
  return out;
}

// Measured over `draws` true rigs against the model: the ratio of the frames' mean E|e|, over
// the frames the model expects the cameras to reconstruct (every one of them is).
double MeasuredOverPredicted(const Scene& scene, const std::vector<Camera>& cameras,
                             const RigOptions& options, int draws) {
  Scene s = scene;
  s.cameras = cameras;
  const RigBudget budget = BudgetOf(cameras, options);
  const NoiseModel noise;
  const std::vector<FrameBudgetForecast> forecast = PredictFlightBudget(
      cameras, s.position_m, s.velocity_m_s, kBallRadius, noise, SceneModel{}, budget);
  double predicted = 0.0;
  for (const FrameBudgetForecast& f : forecast) {
    if (f.budget) predicted += ExpectedErrorNorm(f.budget->total);
  }
  std::vector<int> streams;
  for (size_t c = 0; c < cameras.size(); ++c) streams.push_back(static_cast<int>(c));
  double measured = 0.0;
  for (int d = 0; d < draws; ++d) {
    const TrueRig rig = DrawTrueRig(cameras, streams, budget, kBallRadius, 5, d);
    const std::vector<std::optional<Vec3>> errors = ObserveWithTrueRig(s, budget, rig, noise, d);
    for (size_t k = 0; k < errors.size(); ++k) {
      EXPECT_EQ(errors[k].has_value(), forecast[k].budget.has_value()) << k << " of " << cameras.size() << " cameras, draw " << d;
      if (errors[k] && forecast[k].budget) measured += errors[k]->norm() / draws;
    }
  }
  return measured / predicted;
}

TEST(ErrorBudget, MeasuredErrorOverDrawnRigsIsWhatTheModelPredictsForEachSourceAndAll) {
  const Scene scene;
  const RigOptions none = RigOptions::Ideal();
  std::vector<std::pair<std::string, RigOptions>> cases;
  RigOptions extrinsics = none;
  extrinsics.extrinsics = RigOptions{}.extrinsics;
  cases.push_back({"extrinsics", extrinsics});
  RigOptions intrinsics = none;
  intrinsics.intrinsics = RigOptions{}.intrinsics;
  cases.push_back({"intrinsics", intrinsics});
  RigOptions time = none;
  time.time.sync_sigma_s = 0.5e-3;
  cases.push_back({"clock", time});
  // Free-running at 60 fps: clocks 4.8 ms apart, a late camera's measurements tens of
  // millimetres along the flight; what is left is their mean, which no throw can see.
  RigOptions free_running = none;
  free_running.time.trigger = Trigger::kFreeRunning;
  free_running.time.sync_sigma_s.reset();
  cases.push_back({"free-running clocks", free_running});
  RigOptions jitter = none;
  jitter.time.timestamp_jitter_s = 0.1e-3;
  cases.push_back({"jitter", jitter});
  RigOptions rolling = none;
  rolling.time.readout_s = 0.01;
  cases.push_back({"rolling shutter", rolling});
  RigOptions tiny = none;  // not ideal: the budget's reconstruction of the pixel noise alone
  tiny.time.readout_s = 1e-12;
  cases.push_back({"pixel noise", tiny});
  RigOptions object = none;
  object.object = RigOptions{}.object;
  cases.push_back({"object", object});
  RigOptions all;
  all.time.trigger = Trigger::kSoftware;
  cases.push_back({"all", all});
  for (const auto& [name, rig] : cases) {
    SCOPED_TRACE(name);
    const double ratio = MeasuredOverPredicted(scene, scene.cameras, rig, 400);
    // (The rolling shutter's rows and outline are corrected in the reconstruction, and what the
    // outline leaves is a random error of each frame: RowShapeResidualPx.)
    EXPECT_GT(ratio, 0.9) << name;
    EXPECT_LT(ratio, 1.1) << name;
  }
  // One camera: its size-only depth carries the radius tolerance.
  const double one = MeasuredOverPredicted(scene, {scene.cameras[1]}, object, 400);
  EXPECT_GT(one, 0.9);
  EXPECT_LT(one, 1.1);
}

TEST(ErrorBudget, ABallLargerThanLabelledCostsThreeCamerasLittleAndOneCameraWhatTheModelSays) {
  const Scene scene;
  RigOptions options = RigOptions::Ideal();
  options.object.radius_sigma_m = RigOptions{}.object.radius_sigma_m;
  const NoiseModel noise;
  const auto mean_error = [&](const std::vector<Camera>& cameras, double true_radius) {
    Scene s = scene;
    s.cameras = cameras;
    const RigBudget budget = BudgetOf(cameras, options);
    TrueRig rig = BelievedRig(cameras, true_radius);
    double sum = 0.0;
    int n = 0;
    for (int i = 0; i < 20; ++i) {
      for (const std::optional<Vec3>& e : ObserveWithTrueRig(s, budget, rig, noise, i)) {
        EXPECT_TRUE(e.has_value());
        if (!e) continue;
        sum += e->norm();
        ++n;
      }
    }
    return sum / n;
  };
  const double exact = mean_error(scene.cameras, kBallRadius);
  const double larger = mean_error(scene.cameras, kBallRadius + 0.4e-3);
  EXPECT_LT(larger, 2.0 * exact) << "exact " << exact * 1e3 << " mm, larger " << larger * 1e3;
  // Without the radius as a nuisance (the rig's weighting of old) it is hundreds of times more.
  const RigBudget ideal;
  std::vector<std::vector<Measurement>> frames;
  const AnalyticSensor sensor(scene.cameras, noise);
  double old_sum = 0.0;
  for (size_t k = 0; k < scene.t_s.size(); ++k) {
    std::vector<Measurement> ms;
    Rng rng(3, k);
    for (int c = 0; c < 3; ++c) ms.push_back(sensor.Measure(c, scene.position_m[k], kBallRadius + 0.4e-3, rng));
    const Reconstruction r = ReconstructFused(scene.cameras, ms, kBallRadius);
    ASSERT_TRUE(r.ok());
    old_sum += (r.position_m - scene.position_m[k]).norm();
  }
  EXPECT_GT(old_sum / static_cast<double>(scene.t_s.size()), 50 * larger);
  // One camera (C3): the radius's error scales its depth, as the model's d X / d R says.
  const std::vector<Camera> one = {scene.cameras[1]};
  Scene s = scene;
  s.cameras = one;
  const RigBudget budget = BudgetOf(one, options);
  const std::vector<std::optional<Vec3>> errors =
      ObserveWithTrueRig(s, budget, BelievedRig(one, kBallRadius + 0.4e-3), noise, 0);
  const std::vector<FrameBudgetForecast> forecast =
      PredictFlightBudget(one, s.position_m, s.velocity_m_s, kBallRadius, noise, SceneModel{}, budget);
  double measured = 0.0;
  double predicted = 0.0;
  for (size_t k = 0; k < errors.size(); ++k) {
    ASSERT_EQ(errors[k].has_value(), forecast[k].budget.has_value()) << k;
    if (!errors[k]) continue;  // C3 does not see the last frames
    measured += errors[k]->norm();
    // The object's part is R's error through d X / d R: for a fixed 0.4 mm, |dX/dR| 0.4 mm.
    const Mat3& c = forecast[k].budget->by_source[static_cast<size_t>(ErrorSource::kObject)];
    predicted += std::sqrt(c.trace()) / budget.radius_sigma_m * 0.4e-3;
  }
  EXPECT_GT(measured / predicted, 0.8);
  EXPECT_LT(measured / predicted, 1.25);
}

TEST(ErrorBudget, AnIdealBudgetIsTheModelWithoutOne) {
  const Scene scene;
  const NoiseModel noise;
  const std::vector<FrameBudgetForecast> forecast =
      PredictFlightBudget(scene.cameras, scene.position_m, scene.velocity_m_s, kBallRadius, noise,
                          SceneModel{}, RigBudget{});
  for (size_t k = 0; k < forecast.size(); ++k) {
    const auto covariance = PredictCovariance(scene.cameras, scene.position_m[k], kBallRadius, noise);
    ASSERT_TRUE(covariance && forecast[k].budget);
    EXPECT_LT((forecast[k].budget->total - *covariance).norm(), 1e-9 * covariance->norm()) << k;
    const Mat3& pixel = forecast[k].budget->by_source[static_cast<size_t>(ErrorSource::kPixelNoise)];
    EXPECT_LT((pixel - *covariance).norm(), 1e-9 * covariance->norm()) << k;
  }
}

TEST(ErrorBudget, TheSourcesAddUpToTheTotal) {
  const Scene scene;
  RigOptions rig;
  rig.time.trigger = Trigger::kFreeRunning;
  rig.time.readout_s = 0.01;
  const std::vector<FrameBudgetForecast> forecast =
      PredictFlightBudget(scene.cameras, scene.position_m, scene.velocity_m_s, kBallRadius,
                          NoiseModel{}, SceneModel{}, BudgetOf(scene.cameras, rig));
  for (const FrameBudgetForecast& f : forecast) {
    ASSERT_TRUE(f.budget.has_value());
    Mat3 sum = Mat3::Zero();
    for (const Mat3& c : f.budget->by_source) {
      sum += c;
      EXPECT_GE(c.trace(), 0.0);
    }
    EXPECT_LT((sum - f.budget->total).norm(), 1e-12 + 1e-9 * f.budget->total.norm());
  }
}

}  // namespace
}  // namespace throwcam

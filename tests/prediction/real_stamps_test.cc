// The predictors on a real capture's clock: stamps jittered by up to 30 % of the frame period
// and a fifth of the frames dropped give the catch point of the same flight on a regular
// clock, to well within its sigma; the same positions taken at their nominal frame times do
// not (the stamps matter, and are used).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "dynamics/cvode_integrator.h"
#include "dynamics/flight_model.h"
#include "dynamics/flight_sensitivity.h"
#include "prediction/catch_filter.h"
#include "prediction/physics_predictor.h"

namespace throwcam {
namespace real_stamps {
namespace {

FlightPrior Prior() {
  FlightPrior p;
  p.capture.frames = 17;
  p.capture.catch_plane_y_m = 2.9;
  p.drag_jitter = 0.05;
  return p;
}

struct Capture {
  ObservedTrack observed;    // with the stamps as recorded
  ObservedTrack nominal;     // the same positions at their frame numbers' times
  Vec3 catch_m;              // where the flight truly crosses the plane
  std::vector<Vec3> after_m; // where it truly is 1-5 periods after the last stamp
};

std::vector<double> After(const ObservedTrack& o, double fps) {
  std::vector<double> out;
  for (int k = 1; k <= 5; ++k) out.push_back(o.t_s.back() + k / fps);
  return out;
}

// The flight from p0, v0 at a 60 fps clock's first 12 frame slots: regular, or each stamp
// jittered uniformly within +-30 % of the period and every fifth frame after the first two
// dropped; positions with N(0, sigma) noise.
Capture Record(const FlightPrior& prior, const Vec3& p0, const Vec3& v0, bool jittered,
               double sigma_m, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  std::normal_distribution<double> noise(0.0, 1.0);
  const double period = 1.0 / prior.capture.fps;
  std::vector<double> times;
  std::vector<int> slots;
  for (int k = 0; k < 12; ++k) {
    if (jittered && k >= 2 && k % 5 == 3) continue;  // 2 of 12 dropped: frames 3 and 8
    times.push_back(k * period + (jittered && k > 0 ? jitter(rng) * period : 0.0));
    slots.push_back(k);
  }
  CvodeOptions tight;
  tight.relative_tolerance = 1e-11;
  tight.absolute_tolerance = 1e-12;
  SensitivityIntegrator integrator(tight);
  LiftingFlight model;
  model.gravity_m_s2 = Vec3(0, 0, -prior.environment.gravity_m_s2);
  model.drag_per_m = FlightModel::Make(prior.object, prior.environment, Vec3::Zero()).drag_per_m;
  std::vector<double> all = times;
  for (int k = 1; k <= 5; ++k) all.push_back(times.back() + k * period);
  const SensitiveTrajectory t =
      integrator.Fly(model, p0, v0, all, false, prior.capture.catch_plane_y_m);
  Capture c;
  for (size_t i = 0; i < times.size(); ++i) {
    const Vec3 p = t.position_m[i] + sigma_m * Vec3(noise(rng), noise(rng), noise(rng));
    for (ObservedTrack* o : {&c.observed, &c.nominal}) {
      o->t_s.push_back(o == &c.observed ? times[i] : slots[i] * period);
      o->position_m.push_back(p);
      o->sigma_m.push_back(sigma_m);
    }
  }
  c.catch_m = t.catch_event->position_m;
  c.after_m.assign(t.position_m.begin() + static_cast<long>(times.size()), t.position_m.end());
  return c;
}

TEST(RealStamps, PhysicsAndEkfTakeJitteredStampsAndDroppedFramesAsTheyAre) {
  const FlightPrior prior = Prior();
  const PhysicsPredictor physics(prior, PhysicsOptions{});
  const EkfPredictor ekf(prior);
  const Vec3 p0(0.01, -0.02, 0.03), v0(0.2, 10.9, 1.6);
  for (unsigned seed : {1u, 2u, 3u}) {
    SCOPED_TRACE(seed);
    const double sigma = 0.3e-3;
    const Capture regular = Record(prior, p0, v0, false, sigma, seed);
    const Capture real = Record(prior, p0, v0, true, sigma, seed);
    ASSERT_EQ(real.observed.frames(), 10);
    // The catch point's sigma, from the filter on the regular clock.
    const CatchFilter on_regular = ekf.Run(regular.observed);
    const CatchEstimate e = on_regular.Estimate();
    ASSERT_TRUE(e.catch_m.has_value());
    const double sigma_x = std::sqrt(e.catch_covariance_m2(0, 0));
    const double sigma_z = std::sqrt(e.catch_covariance_m2(2, 2));
    for (const Predictor* p : {static_cast<const Predictor*>(&physics),
                               static_cast<const Predictor*>(&ekf)}) {
      SCOPED_TRACE(p->name());
      const auto predict = [&](const ObservedTrack& o) {
        PredictedTrack t = p->Predict(o, After(o, prior.capture.fps));
        EXPECT_EQ(t.future_m.size(), 5u);
        EXPECT_TRUE(t.catch_m.has_value());
        return t;
      };
      const Vec3 truth = regular.catch_m;
      const PredictedTrack on_real = predict(real.observed);
      const Vec3 from_regular = *predict(regular.observed).catch_m, from_real = *on_real.catch_m;
      // Each within 3 sigma of the truth, as the regular clock's is.
      EXPECT_LT(std::abs(from_regular.x() - truth.x()), 3 * sigma_x);
      EXPECT_LT(std::abs(from_regular.z() - truth.z()), 3 * sigma_z);
      EXPECT_LT(std::abs(from_real.x() - truth.x()), 3 * sigma_x);
      EXPECT_LT(std::abs(from_real.z() - truth.z()), 3 * sigma_z);
      // Where the ball is 5 periods after the last stamp: to a few millimetres; the same
      // positions taken at their frame numbers' times miss by far more. (The catch point, a
      // place on the path, hardly depends on the clock; when the ball is there does.)
      const PredictedTrack on_nominal = predict(real.nominal);
      const double real_miss = (on_real.future_m[4] - real.after_m[4]).norm();
      EXPECT_LT(real_miss, 0.005);
      EXPECT_GT((on_nominal.future_m[4] - real.after_m[4]).norm(), 5 * real_miss);
    }
  }
}

// Noise-free, the physics predictor recovers the flight from jittered stamps as exactly as
// from regular ones.
TEST(RealStamps, NoiseFreeJitteredFlightsAreFittedExactly) {
  const FlightPrior prior = Prior();
  PhysicsOptions fixed;
  fixed.drag = DragMode::kFixed;
  const PhysicsPredictor physics(prior, fixed);
  const Capture real = Record(prior, Vec3::Zero(), Vec3(0.1, 11.0, 1.5), true, 0.0, 7);
  const LaunchFit fit = physics.Fit(real.observed);
  EXPECT_LT((fit.position_m - Vec3::Zero()).norm(), 1e-6);
  EXPECT_LT((fit.velocity_m_s - Vec3(0.1, 11.0, 1.5)).norm(), 1e-5);
  const PredictedTrack t = physics.Predict(real.observed, After(real.observed, 60.0));
  ASSERT_TRUE(t.catch_m.has_value());
  EXPECT_LT((*t.catch_m - real.catch_m).norm(), 1e-5);
}

}  // namespace
}  // namespace real_stamps
}  // namespace throwcam

// The CVODES flight with forward sensitivities (dynamics/flight_sensitivity.h) against the
// online filter's fine RK4 with its variational equations (an independent integration of the
// same model), against CVODE's flight where there is no lift, and the physics predictor that
// fits through it, spin included.
#include "dynamics/flight_sensitivity.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/check.h"
#include "core/random.h"
#include "dynamics/cvode_integrator.h"
#include "dynamics/flight_model.h"
#include "prediction/catch_filter.h"
#include "prediction/physics_predictor.h"

namespace throwcam {
namespace {

FlightPrior SpinningPrior() {
  FlightPrior p;
  p.object.drag_coefficient = 0.45;
  p.object.lift_coefficient = 0.02;
  p.capture.frames = 17;
  p.capture.catch_plane_y_m = 2.9;
  p.drag_jitter = 0.1;
  p.spin_jitter_rad_s = Vec3(5, 5, 5);
  return p;
}

LiftingFlight ModelOf(const FlightPrior& prior, double c_d, const Vec3& s) {
  ObjectProperties o = prior.object;
  o.drag_coefficient = c_d;
  const FlightModel m = FlightModel::Make(o, prior.environment, Vec3::Zero());
  LiftingFlight out;
  out.gravity_m_s2 = m.gravity_m_s2;
  out.drag_per_m = m.drag_per_m;
  out.lift_per_m = m.lift_per_m;
  out.spin_state = s;
  return out;
}

TEST(SensitivityIntegrator, PositionsAndSensitivitiesAreTheFineRk4sAndItsTransition) {
  const FlightPrior prior = SpinningPrior();
  CatchFilterOptions fine;
  fine.rk4_steps_per_frame = 400;
  const CatchFilter filter({}, prior, fine);
  SensitivityIntegrator cvodes;
  Rng rng(12, 1);
  for (int trial = 0; trial < 5; ++trial) {
    const Vec3 p0(rng.Symmetric(0.1), rng.Symmetric(0.1), rng.Symmetric(0.1));
    const Vec3 v0(rng.Symmetric(0.5), 10.8 + rng.Symmetric(0.5), 1.4 + rng.Symmetric(0.5));
    const Vec3 s(rng.Symmetric(1.0), rng.Symmetric(1.0), rng.Symmetric(1.0));
    const LiftingFlight model = ModelOf(prior, 0.4 + rng.Uniform(0, 0.2), s);
    ASSERT_GT(model.lift_per_m, 0.0);
    const std::vector<double> times = {0.0, 4 / 60.0, 11 / 60.0, 16 / 60.0};
    const SensitiveTrajectory t = cvodes.Fly(model, p0, v0, times, true);
    ASSERT_EQ(t.position_m.size(), times.size());
    ASSERT_EQ(t.d_position.size(), times.size());
    StateVec x0;
    x0 << p0, v0, model.drag_per_m, s;
    for (size_t i = 0; i < times.size(); ++i) {
      StateMat phi = StateMat::Identity();
      const StateVec x = times[i] > 0 ? filter.Propagate(x0, times[i], &phi) : x0;
      EXPECT_LT((t.position_m[i] - x.head<3>()).norm(), 1e-8) << trial << " " << i;
      const PositionSensitivity& d = t.d_position[i];
      // d p / d v0 (s), d p / d k (m^2), d p / d s (m).
      EXPECT_LT((d.leftCols<3>() - phi.block<3, 3>(0, 3)).norm(), 1e-7) << trial << " " << i;
      EXPECT_LT((d.col(3) - phi.block<3, 1>(0, 6)).norm(), 1e-7 * std::max(1.0, d.col(3).norm()));
      EXPECT_LT((d.rightCols<3>() - phi.block<3, 3>(0, 7)).norm(), 1e-8) << trial << " " << i;
      // The lift matters to the flight (the sensitivity to s is not 0 after the start).
      if (times[i] > 0.2) {
        EXPECT_GT(d.rightCols<3>().norm(), 1e-4);
      }
    }
  }
}

TEST(SensitivityIntegrator, WithoutLiftItFliesAsCvodeAndFindsTheSameCatch) {
  FlightPrior prior = SpinningPrior();
  prior.object.lift_coefficient = 0.0;
  const LiftingFlight model = ModelOf(prior, 0.5, Vec3::Zero());
  CvodeOptions tight;
  tight.relative_tolerance = tight.absolute_tolerance = 1e-12;
  CvodeIntegrator cvode(tight);
  ObjectProperties o = prior.object;
  o.drag_coefficient = 0.5;
  const Vec3 v0(0.2, 10.9, 1.5);
  const Trajectory truth = cvode.Fly(FlightModel::Make(o, prior.environment, Vec3::Zero()),
                                     Vec3::Zero(), v0, prior.capture);
  ASSERT_TRUE(truth.catch_event);
  SensitivityIntegrator cvodes;
  const SensitiveTrajectory t =
      cvodes.Fly(model, Vec3::Zero(), v0, truth.t_s, false, prior.capture.catch_plane_y_m);
  EXPECT_TRUE(t.d_position.empty());
  for (size_t k = 0; k < truth.t_s.size(); ++k) {
    EXPECT_LT((t.position_m[k] - truth.position_m[k]).norm(), 1e-8) << k;
  }
  ASSERT_TRUE(t.catch_event);
  EXPECT_NEAR(t.catch_event->t_s, truth.catch_event->t_s, 1e-9);
  EXPECT_LT((t.catch_event->position_m - truth.catch_event->position_m).norm(), 1e-8);
  // Asked for frames beyond the plane, it flies on past it and still reports the crossing.
  const SensitiveTrajectory beyond =
      cvodes.Fly(model, Vec3::Zero(), v0, {0.1, 0.4}, true, prior.capture.catch_plane_y_m);
  ASSERT_TRUE(beyond.catch_event);
  EXPECT_NEAR(beyond.catch_event->t_s, truth.catch_event->t_s, 1e-8);
  EXPECT_GT(beyond.position_m[1].y(), prior.capture.catch_plane_y_m);
  EXPECT_THROW(cvodes.Fly(model, Vec3::Zero(), v0, {0.2, 0.1}, false), Error);
}

// Spinning throws of the truth's model (the lift along w x v at every instant), seen without
// noise for 12 frames: the predictor that fits the spin's lift predicts the last frame and the
// catch point far better than the same predictor that knows of no spin.
TEST(PhysicsPredictor, FitsTheSpinsLiftOfSpinningThrows) {
  const FlightPrior prior = SpinningPrior();
  FlightPrior unaware = prior;
  unaware.object.lift_coefficient = 0.0;
  unaware.spin_jitter_rad_s = Vec3::Zero();
  const PhysicsPredictor aware_predictor(prior, PhysicsOptions{});
  const PhysicsPredictor unaware_predictor(unaware, PhysicsOptions{});
  CvodeIntegrator cvode;
  Rng rng(21, 1);
  double aware_sq = 0, unaware_sq = 0, aware_catch_sq = 0;
  const int n = 20;
  for (int i = 0; i < n; ++i) {
    ObjectProperties o = prior.object;
    o.drag_coefficient = 0.45 + rng.Symmetric(0.1);
    const Vec3 w(rng.Symmetric(5), rng.Symmetric(5), rng.Symmetric(5));
    const Trajectory t = cvode.Fly(FlightModel::Make(o, prior.environment, w), Vec3::Zero(),
                                   Vec3(rng.Symmetric(0.3), 10.9, 1.5), prior.capture);
    ASSERT_GE(t.position_m.size(), 17u);
    ASSERT_TRUE(t.catch_event);
    ObservedTrack observed;
    for (size_t k = 0; k < 12; ++k) {
      observed.t_s.push_back(t.t_s[k]);
      observed.position_m.push_back(t.position_m[k]);
      observed.sigma_m.push_back(1e-4);
    }
    const std::vector<double> future(t.t_s.begin() + 12, t.t_s.begin() + 17);
    const PredictedTrack a = aware_predictor.Predict(observed, future);
    const PredictedTrack b = unaware_predictor.Predict(observed, future);
    ASSERT_EQ(a.future_m.size(), 5u);
    ASSERT_TRUE(a.catch_m);
    aware_sq += (a.future_m.back() - t.position_m[16]).squaredNorm();
    unaware_sq += (b.future_m.back() - t.position_m[16]).squaredNorm();
    aware_catch_sq += (*a.catch_m - t.catch_event->position_m).squaredNorm();
  }
  const double aware_rms = std::sqrt(aware_sq / n), unaware_rms = std::sqrt(unaware_sq / n);
  EXPECT_LT(aware_rms, 0.3 * unaware_rms) << aware_rms << " " << unaware_rms;
  EXPECT_LT(aware_rms, 2e-4);  // m
  EXPECT_LT(std::sqrt(aware_catch_sq / n), 5e-4);
}

}  // namespace
}  // namespace throwcam

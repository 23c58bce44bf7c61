// The catch-point objective: its planar E|e| against closed forms, its flight sensitivity
// against central differences of tight CVODE flights, and its forecast against what the online
// estimator measures on throws through the analytic sensor (the Cramer-Rao bound it should
// reach), with drag that varies between throws.
#include "planner/catch_objective.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>

#include "core/random.h"
#include "dynamics/cvode_integrator.h"

namespace throwcam {
namespace {

constexpr double kCd = 0.45;
constexpr double kCdJitter = 0.10;

FlightPrior Prior(double cd_jitter = kCdJitter) {
  FlightPrior p;
  p.object.drag_coefficient = kCd;
  p.capture.frames = 17;
  p.capture.catch_plane_y_m = 2.9;
  p.drag_jitter = cd_jitter;
  return p;
}

Camera PaperCamera(const Vec3& position) {
  SensorOptions sensor;
  sensor.resolution_px = {752, 480};
  sensor.pixel_pitch_m = 6e-6;
  sensor.focal_length_m = 6e-3;
  Camera c;
  c.intrinsics = Intrinsics::Ideal(sensor);
  c.pose = CameraPose::LookAt(position, Vec3::Zero());
  return c;
}

std::vector<Camera> C1C3C4() {
  return {PaperCamera(Vec3(-0.2, -0.5, 0.1)), PaperCamera(Vec3(0.2, 2.9, 0.2)),
          PaperCamera(Vec3(0.1, 3.0, 0.4))};
}

// Throws with launch and drag jitter (uniform), as CVODE flies them, with their drag.
struct JitteredThrows {
  std::vector<Trajectory> flights;
  std::vector<double> drag;
};
JitteredThrows Draw(int n, std::uint64_t seed, double cd_jitter = kCdJitter) {
  const FlightPrior prior = Prior(cd_jitter);
  CvodeIntegrator cvode;
  Rng rng(seed, 1);
  JitteredThrows out;
  while (static_cast<int>(out.flights.size()) < n) {
    const double speed = 11.0 + rng.Symmetric(0.3);
    const double az = DegToRad(rng.Symmetric(2.0));
    const double inc = DegToRad(8.0 + rng.Symmetric(2.0));
    const Vec3 v0 =
        speed * Vec3(std::sin(az) * std::cos(inc), std::cos(az) * std::cos(inc), std::sin(inc));
    ObjectProperties o = prior.object;
    o.drag_coefficient = kCd + (cd_jitter > 0 ? rng.Symmetric(cd_jitter) : 0.0);
    const Trajectory t = cvode.Fly(FlightModel::Make(o, prior.environment, Vec3::Zero()),
                                   Vec3::Zero(), v0, prior.capture);
    if (!t.catch_event || t.frames() < 12) continue;
    out.flights.push_back(t);
    out.drag.push_back(o.drag_coefficient);
  }
  return out;
}

TEST(ExpectedPlanarErrorNorm, IsTheRayleighMeanAndTheHalfNormalMean) {
  // Isotropic sigma in the x-z plane: |e| is Rayleigh, mean sigma sqrt(pi / 2).
  Mat3 s = Mat3::Zero();
  s(0, 0) = s(2, 2) = 4e-6;
  EXPECT_NEAR(ExpectedPlanarErrorNorm(s), 2e-3 * std::sqrt(M_PI / 2), 1e-12);
  // One axis only: |e| is half-normal, mean sigma sqrt(2 / pi).
  s(2, 2) = 0;
  EXPECT_NEAR(ExpectedPlanarErrorNorm(s), 2e-3 * std::sqrt(2 / M_PI), 1e-9);
  // Anisotropic and turned: against 200000 draws.
  Mat3 a = Mat3::Zero();
  a(0, 0) = 9e-6;
  a(2, 2) = 1e-6;
  a(0, 2) = a(2, 0) = 2e-6;
  const Eigen::LLT<Eigen::Matrix2d> llt(
      (Eigen::Matrix2d() << a(0, 0), a(0, 2), a(2, 0), a(2, 2)).finished());
  Rng rng(5, 0);
  double sum = 0;
  constexpr int kDraws = 200000;
  for (int i = 0; i < kDraws; ++i) {
    sum += (llt.matrixL() * Eigen::Vector2d(rng.Normal(), rng.Normal())).norm();
  }
  EXPECT_NEAR(ExpectedPlanarErrorNorm(a), sum / kDraws, 3e-3 * sum / kDraws);
}

// d c / d x_0 of the catch point against central differences of CVODE's crossing at 1e-12:
// position, velocity and drag (C_d perturbed, through k = rho C_d A / 2m).
TEST(CatchObjective, TheFlightsCatchSensitivityIsCvodesCentralDifferences) {
  const FlightPrior prior = Prior();
  const CatchFilter flight({}, prior);
  CvodeOptions tight;
  tight.relative_tolerance = tight.absolute_tolerance = 1e-12;
  CvodeIntegrator cvode(tight);
  CaptureOptions to_plane = prior.capture;
  to_plane.frames = 1000;
  const Vec3 p0(0.01, 0.05, 0.02), v0(0.3, 10.8, 1.5);
  auto catch_point = [&](const Vec3& p, const Vec3& v, double c_d) {
    ObjectProperties o = prior.object;
    o.drag_coefficient = c_d;
    const Trajectory t =
        cvode.Fly(FlightModel::Make(o, prior.environment, Vec3::Zero()), p, v, to_plane);
    return t.catch_event->position_m;
  };
  const StateVec x0 = flight.NominalState(p0, v0);
  const CatchFilter::Sensitivity s = flight.FlightSensitivity(0.0, x0, {0.0, 0.05, 0.1});
  ASSERT_TRUE(s.catch_point);
  ASSERT_EQ(s.position.size(), 3u);
  EXPECT_LT((s.position[0].leftCols<6>() - Eigen::Matrix<double, 3, 6>::Identity()).norm(), 1e-12);
  for (int j = 0; j < 6; ++j) {
    constexpr double h = 1e-5;
    Vec3 dp = Vec3::Zero(), dv = Vec3::Zero();
    (j < 3 ? dp : dv)[j % 3] = h;
    const Vec3 d =
        (catch_point(p0 + dp, v0 + dv, kCd) - catch_point(p0 - dp, v0 - dv, kCd)) / (2 * h);
    const Vec3 g = s.catch_point->col(j);
    EXPECT_NEAR(g.x(), d.x(), 1e-6) << j;
    EXPECT_NEAR(g.z(), d.z(), 1e-6) << j;
  }
  // Drag: dc/dk = dc/dC_d / (dk/dC_d).
  const double dk_dcd = x0[6] / kCd;
  const double h = 1e-4;
  const Vec3 d = (catch_point(p0, v0, kCd + h) - catch_point(p0, v0, kCd - h)) / (2 * h) / dk_dcd;
  EXPECT_NEAR(s.catch_point->col(6).x(), d.x(), 1e-5 * d.norm());
  EXPECT_NEAR(s.catch_point->col(6).z(), d.z(), 1e-5 * d.norm());
}

// The forecast is what the estimator measures: the online filter on 300 throws through the
// analytic sensor of C1, C3 and C4, its catch point after 8 frames against the truth, mean
// distance against the objective's mean E|e| on the same throws; after 6 frames, where the
// drag is less known and the error larger; and with a drag that does not vary (the paper's
// regime), where the filter's prior keeps a floor the throws do not have.
TEST(CatchObjective, ForecastsTheOnlineEstimatorsCatchErrorOnThrowsItNeverSaw) {
  const std::vector<Camera> cameras = C1C3C4();
  const AnalyticSensor sensor(cameras, NoiseModel{});
  for (const auto& [decision, cd_jitter] :
       std::vector<std::pair<int, double>>{{6, kCdJitter}, {8, kCdJitter}, {8, 0.0}}) {
    const JitteredThrows throws = Draw(300, 11, cd_jitter);
    const FlightPrior prior = Prior(cd_jitter);
    const CatchObjective objective(throws.flights, prior, prior.object.radius_m, NoiseModel{},
                                   decision, 1000.0);
    const double forecast = objective.Evaluate(cameras).total_mm;
    Rng rng(21, static_cast<std::uint64_t>(decision + (cd_jitter > 0 ? 0 : 100)));
    double measured = 0;
    for (const Trajectory& t : throws.flights) {
      CatchFilter filter(cameras, prior);
      for (int k = 0; k < decision; ++k) {
        std::vector<Measurement> ms;
        for (int c = 0; c < 3; ++c) {
          ms.push_back(
              sensor.Measure(c, t.position_m[static_cast<size_t>(k)], prior.object.radius_m, rng));
        }
        filter.Update(t.t_s[static_cast<size_t>(k)], ms);
      }
      const CatchEstimate e = filter.Estimate();
      ASSERT_TRUE(e.catch_m);
      measured += 1000 * (*e.catch_m - t.catch_event->position_m).norm() / 300.0;
    }
    std::printf("decision frame %d, C_d jitter %.2f: estimator %.4f mm, forecast %.4f mm\n",
                decision, cd_jitter, measured, forecast);
    EXPECT_GT(measured / forecast, 0.85) << decision << ": " << measured << " vs " << forecast;
    EXPECT_LT(measured / forecast, 1.15) << decision << ": " << measured << " vs " << forecast;
  }
}

// Information only adds: another camera never raises the catch error, a later decision never
// does; a camera set that sees nothing before the decision costs the penalty.
TEST(CatchObjective, MoreCamerasAndLaterDecisionsNeverHurtAndBlindSetsPayThePenalty) {
  const JitteredThrows throws = Draw(10, 3);
  const FlightPrior prior = Prior();
  const std::vector<Camera> all = C1C3C4();
  auto value = [&](const std::vector<Camera>& cameras, int decision) {
    return CatchObjective(throws.flights, prior, prior.object.radius_m, NoiseModel{}, decision,
                          1000.0)
        .Evaluate(cameras);
  };
  const double one = value({all[0]}, 8).total_mm;
  const double two = value({all[0], all[1]}, 8).total_mm;
  const double three = value(all, 8).total_mm;
  EXPECT_LT(two, one);
  EXPECT_LT(three, two);
  EXPECT_LT(value(all, 10).total_mm, three);
  EXPECT_GT(value(all, 4).total_mm, three);
  // Looking away from the flight: no frame seen, every throw at the penalty.
  Camera away = PaperCamera(Vec3(0, -1, 0));
  away.pose = CameraPose::LookAt(Vec3(0, -1, 0), Vec3(0, -3, 0));
  const ObjectiveValue blind = value({away}, 8);
  EXPECT_DOUBLE_EQ(blind.total_mm, 1000.0);
  EXPECT_DOUBLE_EQ(blind.lost_frames, 8.0);
}

}  // namespace
}  // namespace throwcam

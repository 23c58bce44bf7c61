#include "imaging/error_model.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "core/check.h"
#include "core/random.h"
#include "imaging/image_pipeline.h"
#include "imaging/reconstruction.h"
#include "imaging/sphere_model.h"
#include "imaging/sphere_projection.h"
#include "tests/imaging/fisheye_camera.h"

namespace throwcam {
namespace {

double MonteCarloNorm(const Mat3& covariance, int samples) {
  const Mat3 l = covariance.llt().matrixL();
  Rng rng(41, 1);
  double sum = 0;
  for (int i = 0; i < samples; ++i)
    sum += (l * Vec3(rng.Normal(), rng.Normal(), rng.Normal())).norm();
  return sum / samples;
}

TEST(ErrorModel, ExpectedNormMatchesClosedFormsAndMonteCarlo) {
  EXPECT_NEAR(ExpectedErrorNorm(4.0 * Mat3::Identity()), 2.0 * std::sqrt(8.0 / kPi), 1e-3);
  Mat3 s;
  s << 9, 1, 0.5, 1, 1, 0.2, 0.5, 0.2, 0.04;
  EXPECT_NEAR(ExpectedErrorNorm(s), MonteCarloNorm(s, 400000), 0.01 * MonteCarloNorm(s, 400000));
  const Mat3 line = Vec3(1, 0, 0) * Vec3(1, 0, 0).transpose() + 1e-10 * Mat3::Identity();
  EXPECT_NEAR(ExpectedErrorNorm(line), std::sqrt(2.0 / kPi), 0.01);
}

TEST(ErrorModel, PredictedCovarianceMatchesTheReconstructionsScatter) {
  Camera a;
  a.intrinsics = Intrinsics::Ideal(SensorOptions{});
  a.pose = CameraPose::LookAt(Vec3(-0.2, -0.5, 0.1), Vec3::Zero());
  Camera b = a;
  b.pose = CameraPose::LookAt(Vec3(0.2, 2.9, 0.2), Vec3::Zero());
  const std::vector<Camera> cameras = {a, b};
  NoiseModel noise;
  const AnalyticSensor sensor(cameras, noise);
  const Vec3 x(0.0, 1.2, 0.09);
  const auto predicted = PredictCovariance(cameras, x, 0.0322, noise);
  ASSERT_TRUE(predicted.has_value());
  Rng rng(42, 2);
  Mat3 scatter = Mat3::Zero();
  double norm_sum = 0;
  const int n = 4000;
  for (int i = 0; i < n; ++i) {
    std::vector<Measurement> ms = {sensor.Measure(0, x, 0.0322, rng),
                                   sensor.Measure(1, x, 0.0322, rng)};
    const Reconstruction r = ReconstructFused(cameras, ms, 0.0322);
    ASSERT_TRUE(r.ok());
    const Vec3 e = r.position_m - x;
    scatter += e * e.transpose() / n;
    norm_sum += e.norm() / n;
  }
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(std::sqrt(scatter(k, k)), std::sqrt((*predicted)(k, k)),
                0.06 * std::sqrt((*predicted)(k, k)));
  }
  EXPECT_NEAR(norm_sum, ExpectedErrorNorm(*predicted), 0.05 * norm_sum);
}

// A 180-degree fisheye (1920 x 1200, f = 382 px) with the ball 60 degrees off its axis: the
// noise the analytic sensor draws is isotropic in the camera's own pixels, which the lens maps
// to ideal pixels 2.6 times wider radially than tangentially there. The predicted covariance
// (MeasurementWeight) matches the scatter of one camera's reconstructions all the same.
TEST(ErrorModel, AFisheyesPredictedCovarianceMatchesTheScatterFarOffItsAxis) {
  const Camera c = FisheyeCamera(Vec3(0, 0, 0), Vec3(0, 0, 1));
  const std::vector<Camera> cameras = {c};
  NoiseModel noise;
  const AnalyticSensor sensor(cameras, noise);
  const double a = DegToRad(60);
  const Vec3 x = 0.8 * Vec3(std::sin(a), 0, std::cos(a));
  const auto predicted = PredictCovariance(cameras, x, 0.0322, noise);
  ASSERT_TRUE(predicted.has_value());
  Rng rng(43, 2);
  Mat3 scatter = Mat3::Zero();
  const int n = 4000;
  for (int i = 0; i < n; ++i) {
    const Reconstruction r = ReconstructFused(cameras, {sensor.Measure(0, x, 0.0322, rng)}, 0.0322);
    ASSERT_TRUE(r.ok());
    const Vec3 e = r.position_m - x;
    scatter += e * e.transpose() / n;
  }
  // Each axis, and the direction the model's weight changed most: across the ray in the
  // radial plane (x-z), where the lens compresses the image.
  const Vec3 radial = Vec3(std::cos(a), 0, -std::sin(a));
  for (const Vec3& u : {Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1), radial}) {
    const double p = std::sqrt(u.dot(*predicted * u));
    EXPECT_NEAR(std::sqrt(u.dot(scatter * u)), p, 0.06 * p) << u.transpose();
  }
}

// The table is indexed by the radius the detector sees in the image, and the off-axis rows
// multiply it; beyond max_off_axis_deg nothing is measured.
TEST(ErrorModel, AFisheyesMeasurementTakesTheImageRadiusAndTheOffAxisFactor) {
  const Camera c = FisheyeCamera(Vec3(0, 0, 0), Vec3(0, 0, 1));
  NoiseModel noise;
  noise.off_axis_deg = {45, 55};
  noise.off_axis_factor = {1.0, 3.0};
  noise.max_off_axis_deg = 58;
  for (double deg : {0.0, 30.0, 50.0, 57.0}) {
    const double a = DegToRad(deg);
    const Vec3 x = 0.8 * Vec3(std::sin(a), 0, std::cos(a));
    const auto m = AnalyticMeasurement(c, 0, x, 0.0322, noise);
    ASSERT_TRUE(m.has_value()) << deg;
    const double factor = deg <= 45 ? 1.0 : deg >= 55 ? 3.0 : 1.0 + 2.0 * (deg - 45) / 10;
    EXPECT_NEAR(noise.OffAxisFactor(deg), factor, 1e-12);
    EXPECT_NEAR(m->sigma_center_px, factor * noise.SigmaCenterPx(m->radius_px), 1e-15) << deg;
    EXPECT_NEAR(m->sigma_radius_px, factor * noise.SigmaRadiusPx(m->radius_px), 1e-15) << deg;
    // The image radius: the ideal one times the lens's local scale, less than it off the axis.
    const auto ideal = PredictSphere(c, x, 0.0322);
    if (deg > 0) {
      EXPECT_LT(m->radius_px, ideal->radius_px) << deg;
    }
  }
  const double a = DegToRad(59);
  EXPECT_FALSE(AnalyticMeasurement(c, 0, 0.8 * Vec3(std::sin(a), 0, std::cos(a)), 0.0322, noise));
  // The detector's measurement likewise: beyond the angle it is not used.
  Detection d;
  d.status = DetectionStatus::kFound;
  d.radius_px = 10;
  const double theta_59 = a;  // equidistant: 382 px per radian from the principal point
  d.center_px = Vec2(c.intrinsics.cx_px + c.intrinsics.fx_px * theta_59, c.intrinsics.cy_px);
  EXPECT_FALSE(MeasurementFromDetection(0, d, noise, c.intrinsics).visible);
  d.center_px.x() = c.intrinsics.cx_px + c.intrinsics.fx_px * DegToRad(50);
  const Measurement m = MeasurementFromDetection(0, d, noise, c.intrinsics);
  EXPECT_TRUE(m.visible);
  EXPECT_NEAR(m.sigma_center_px, 2.0 * noise.SigmaCenterPx(10), 1e-12);
}

TEST(ErrorModel, NoCameraSeesNothingPredicted) {
  Camera a;
  a.intrinsics = Intrinsics::Ideal(SensorOptions{});
  a.pose = CameraPose::LookAt(Vec3(0, -0.5, 0), Vec3(0, -2, 0));  // looking away
  int seeing = -1;
  EXPECT_FALSE(PredictCovariance({a}, Vec3(0, 1, 0), 0.0322, NoiseModel{}, &seeing).has_value());
  EXPECT_EQ(seeing, 0);
}

TEST(NoiseModel, InterpolatesLogLogAndHoldsBeyondTheTable) {
  NoiseModel m;
  m.radius_px = {2, 8};
  m.sigma_center_px = {0.4, 0.1};
  m.sigma_radius_px = {0.2, 0.05};
  m.bias_radius_px = {-0.04, 0.0};
  m.Validate();
  EXPECT_NEAR(m.BiasRadiusPx(4), -0.02, 1e-12);  // linear in log r
  EXPECT_NEAR(m.BiasRadiusPx(50), 0.0, 1e-12);
  EXPECT_NEAR(m.SigmaCenterPx(4), 0.2, 1e-12);
  EXPECT_NEAR(m.SigmaCenterPx(1), 0.4, 1e-12);
  EXPECT_NEAR(m.SigmaRadiusPx(100), 0.05, 1e-12);
  m.radius_px = {8, 2};
  EXPECT_THROW(m.Validate(), Error);
  m.radius_px = {2, 8};
  m.bias_radius_px = {0.0};
  EXPECT_THROW(m.Validate(), Error);
}

// The ball's image with the camera mounted at every corner of a tolerance box (its centre off
// by +-p along each world axis, turned by +-a about each of its axes) stays within the linear
// worst case MountingShift gives: its bounds (centre and radius), and its radius.
TEST(ErrorModel, MountingShiftBoundsTheImageAtEveryCornerOfTheTolerance) {
  Rng rng(7, 3);
  const double p = 0.01, a = DegToRad(0.5);
  double worst_ratio = 0.0;
  int checked = 0;
  for (int trial = 0; trial < 300; ++trial) {
    Camera camera;
    camera.intrinsics = Intrinsics::Ideal(SensorOptions{});
    const Vec3 position(rng.Uniform(-1.5, 1.5), rng.Uniform(-0.5, 3.5), rng.Uniform(-0.5, 1.5));
    const Vec3 target(rng.Uniform(-0.5, 0.5), rng.Uniform(0, 3), rng.Uniform(0, 0.5));
    if ((target - position).norm() < 0.3) continue;
    camera.pose = CameraPose::LookAt(position, target, rng.Symmetric(0.5));
    // A ball somewhere in the image, 0.15-3 m away.
    const Vec3 ray = camera.pose.WorldFromCam(
                         Vec3(rng.Symmetric(0.3), rng.Symmetric(0.2), 1.0).normalized()) -
                     camera.pose.Center();
    const Vec3 ball = camera.pose.Center() + rng.Uniform(0.15, 3.0) * ray.normalized();
    const double radius_m = 0.0322;
    const SphereImage nominal = ProjectSphere(camera, ball, radius_m);
    const auto sphere = PredictSphere(camera, ball, radius_m);
    if (nominal.visibility != Visibility::kInImage || !sphere) continue;
    const MountShift shift = MountingShift(camera, ball, radius_m, p, a);
    for (int corner = 0; corner < 64; ++corner) {
      const auto sign = [&](int bit) { return (corner >> bit) & 1 ? 1.0 : -1.0; };
      const Vec3 center = camera.pose.Center() + p * Vec3(sign(0), sign(1), sign(2));
      const Mat3 turn = (Eigen::AngleAxisd(sign(3) * a, Vec3::UnitX()) *
                         Eigen::AngleAxisd(sign(4) * a, Vec3::UnitY()) *
                         Eigen::AngleAxisd(sign(5) * a, Vec3::UnitZ()))
                            .toRotationMatrix();
      Camera mounted = camera;
      mounted.pose.rotation = turn.transpose() * camera.pose.rotation;
      mounted.pose.translation = -mounted.pose.rotation * center;
      const SphereImage moved = ProjectSphere(mounted, ball, radius_m);
      const auto moved_sphere = PredictSphere(mounted, ball, radius_m);
      ASSERT_TRUE(moved_sphere);
      const double du = shift.u_px + shift.radius_px, dv = shift.v_px + shift.radius_px;
      const Vec4 d = (moved.bounds_px - nominal.bounds_px).cwiseAbs();
      const double rb = std::max({d[0] / du, d[2] / du, d[1] / dv, d[3] / dv});
      const double rr = std::abs(moved_sphere->radius_px - sphere->radius_px) / shift.radius_px;
      worst_ratio = std::max({worst_ratio, rb, rr});
      ++checked;
    }
  }
  EXPECT_GT(checked, 5000);
  // It holds at every corner, and it is not a loose bound.
  EXPECT_LE(worst_ratio, 1.0) << worst_ratio;
  EXPECT_GT(worst_ratio, 0.85) << worst_ratio;
}

}  // namespace
}  // namespace throwcam

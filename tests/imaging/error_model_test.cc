#include "imaging/error_model.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/check.h"
#include "imaging/reconstruction.h"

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

}  // namespace
}  // namespace throwcam

#include "imaging/rig.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/random.h"
#include "imaging/sphere_model.h"
#include "tests/imaging/fisheye_camera.h"

namespace throwcam {
namespace {

Camera PaperCameraAt(const Vec3& position) {
  Camera c;
  c.name = "C";
  c.intrinsics = Intrinsics::Ideal(SensorOptions{});
  c.pose = CameraPose::LookAt(position, Vec3::Zero());
  return c;
}

// What the believed camera's reconstruction is given when the true camera (the believed one
// deviated by d) measures the ball at X, moving at v, exposed d_clock late: the true camera's
// outline in its own pixels, taken to ideal pixels with the believed intrinsics.
Vec3 MeasuredThroughDeviation(const Camera& believed, const Vec3& x, double radius,
                              const Vec3& velocity, const RigVector& d) {
  const Camera truth = DeviatedCamera(believed, d);
  const auto seen = PredictSphere(truth, x + velocity * d[kRigClock], radius);
  Measurement ideal;
  ideal.visible = true;
  ideal.center_px = seen->center_px;
  ideal.radius_px = seen->radius_px;
  ideal.sigma_center_px = ideal.sigma_radius_px = 1.0;
  const Measurement back = ToIdealPixels(believed, FromIdealPixels(truth, ideal));
  return Vec3(back.center_px.x(), back.center_px.y(), back.radius_px);
}

void ExpectSensitivityMatchesDifferences(const Camera& believed, const Vec3& x) {
  const double radius = 0.0322;
  const Vec3 velocity(0.3, 10.8, -1.2);
  const RigVector all = RigVector::Ones();
  const auto s = SensitivityOf(believed, x, radius, velocity, all);
  ASSERT_TRUE(s.has_value());
  const std::array<double, kRigParams> step = {1e-6, 1e-6, 1e-6, 1e-7, 1e-7, 1e-7,
                                               1e-7, 1e-4, 1e-4, 1e-7, 1e-7, 1e-7,
                                               1e-7, 1e-7, 1e-7, 1e-7, 1e-7, 1e-6};
  for (int j = 0; j < kRigParams; ++j) {
    // A fisheye has four coefficients.
    if (believed.intrinsics.model == LensModel::kEquidistant && j >= kRigDistortion + 4 &&
        j < kRigClock) {
      continue;
    }
    RigVector plus = RigVector::Zero();
    RigVector minus = RigVector::Zero();
    plus[j] = step[static_cast<size_t>(j)];
    minus[j] = -step[static_cast<size_t>(j)];
    const Vec3 numeric = (MeasuredThroughDeviation(believed, x, radius, velocity, plus) -
                          MeasuredThroughDeviation(believed, x, radius, velocity, minus)) /
                         (2 * step[static_cast<size_t>(j)]);
    const Vec3 analytic = s->rig.col(j);
    const double scale = std::max(1.0, numeric.norm());
    for (int r = 0; r < 3; ++r) {
      EXPECT_NEAR(analytic[r], numeric[r], 2e-4 * scale) << "deviation " << j << ", row " << r;
    }
  }
  // d(u, v, r) / dR.
  constexpr double kStep = 1e-7;
  const auto up = PredictSphere(believed, x, radius + kStep);
  const auto down = PredictSphere(believed, x, radius - kStep);
  const Vec3 numeric((up->center_px - down->center_px).x(), (up->center_px - down->center_px).y(),
                     up->radius_px - down->radius_px);
  EXPECT_LT((s->radius - numeric / (2 * kStep)).norm(), 1e-4 * s->radius.norm());
}

TEST(Rig, SensitivityMatchesFiniteDifferencesThroughADeviatedCamera) {
  // The paper's C1, the ball off its axis; a lens with radial and tangential distortion; a
  // fisheye 50 degrees off its axis.
  ExpectSensitivityMatchesDifferences(PaperCameraAt(Vec3(-0.2, -0.5, 0.1)), Vec3(0.05, 1.1, 0.12));
  Camera distorted = PaperCameraAt(Vec3(0.2, 2.9, 0.2));
  distorted.intrinsics.distortion = {-0.12, 0.05, 0.001, -0.0007, 0.01, 0, 0, 0};
  ExpectSensitivityMatchesDifferences(distorted, Vec3(-0.1, 1.6, 0.05));
  const Camera fisheye = FisheyeCamera(Vec3(0, -1, 0.3), Vec3(0, 1, 0.3));
  ExpectSensitivityMatchesDifferences(fisheye, Vec3(0.9, 0.2, 0.5));
}

TEST(Rig, OnlyTheColumnsWithAVarianceAreWorkedOut) {
  const Camera c = PaperCameraAt(Vec3(-0.2, -0.5, 0.1));
  RigVector some = RigVector::Zero();
  some[kRigFocal] = 1e-6;
  some[kRigClock] = 1e-6;
  const auto s = SensitivityOf(c, Vec3(0, 1, 0.1), 0.0322, Vec3(0, 11, 0), some);
  ASSERT_TRUE(s.has_value());
  for (int j = 0; j < kRigParams; ++j) {
    if (j == kRigFocal || j == kRigClock) {
      EXPECT_GT(s->rig.col(j).norm(), 0.0) << j;
    } else {
      EXPECT_EQ(s->rig.col(j).norm(), 0.0) << j;
    }
  }
}

TEST(Rig, TrueRigsAreDrawnWithTheTolerancesVariancesAndTheSameWhateverTheOtherCameras) {
  const std::vector<Camera> believed = {PaperCameraAt(Vec3(-0.2, -0.5, 0.1)),
                                        PaperCameraAt(Vec3(0.2, 2.9, 0.2))};
  RigOptions options;
  RigBudget budget;
  for (const Camera& c : believed) budget.cameras.push_back(ToleranceOf(options, c.name, 60.0));
  budget.radius_sigma_m = options.object.radius_sigma_m;
  const RigVector expected = DeviationVariances(budget.cameras[1]);
  const int draws = 4000;
  RigVector sum = RigVector::Zero();
  RigVector sum2 = RigVector::Zero();
  double radius_sum2 = 0.0;
  for (int d = 0; d < draws; ++d) {
    const TrueRig rig = DrawTrueRig(believed, {0, 1}, budget, 0.0322, 7, d);
    const Camera& t = rig.cameras[1];
    RigVector dev = RigVector::Zero();
    dev.segment<3>(kRigPosition) = t.pose.Center() - believed[1].pose.Center();
    const Eigen::AngleAxisd turn(believed[1].pose.rotation * t.pose.rotation.transpose());
    dev.segment<3>(kRigAngle) = turn.angle() * turn.axis();
    dev[kRigFocal] = t.intrinsics.fx_px / believed[1].intrinsics.fx_px - 1.0;
    dev[kRigPrincipal] = t.intrinsics.cx_px - believed[1].intrinsics.cx_px;
    dev[kRigPrincipal + 1] = t.intrinsics.cy_px - believed[1].intrinsics.cy_px;
    for (int k = 0; k < 8; ++k) dev[kRigDistortion + k] = t.intrinsics.distortion[static_cast<size_t>(k)];
    dev[kRigClock] = rig.clock_offset_s[1];
    sum += dev;
    sum2 += dev.cwiseProduct(dev);
    radius_sum2 += (rig.radius_m - 0.0322) * (rig.radius_m - 0.0322);
    // Camera 1 is drawn the same alone (stream 1) as beside camera 0.
    if (d < 5) {
      const TrueRig alone = DrawTrueRig({believed[1]}, {1}, budget, 0.0322, 7, d);
      EXPECT_EQ(alone.cameras[0].pose.translation, t.pose.translation);
      EXPECT_EQ(alone.clock_offset_s[0], rig.clock_offset_s[1]);
    }
  }
  for (int j = 0; j < kRigParams; ++j) {
    const double variance = sum2[j] / draws;
    if (expected[j] == 0) {
      EXPECT_EQ(variance, 0.0) << j;
      continue;
    }
    EXPECT_NEAR(variance / expected[j], 1.0, 0.08) << j;
    EXPECT_LT(std::abs(sum[j] / draws), 4.0 * std::sqrt(expected[j] / draws)) << j;
  }
  EXPECT_NEAR(radius_sum2 / draws / (budget.radius_sigma_m * budget.radius_sigma_m), 1.0, 0.08);
  // Deterministic, and the believed rig when ideal.
  EXPECT_EQ(DrawTrueRig(believed, {0, 1}, budget, 0.0322, 7, 3).cameras[0].pose.translation,
            DrawTrueRig(believed, {0, 1}, budget, 0.0322, 7, 3).cameras[0].pose.translation);
  const TrueRig ideal = DrawTrueRig(believed, {0, 1}, RigBudget{}, 0.0322, 7, 3);
  EXPECT_EQ(ideal.cameras[0].pose.translation, believed[0].pose.translation);
  EXPECT_EQ(ideal.radius_m, 0.0322);
}

TEST(Rig, ToleranceOfTakesTheRigsThenTheCalibrationsThenTheCamerasOwn) {
  RigOptions rig;
  CameraTolerance t = ToleranceOf(rig, "C1", 60.0);
  EXPECT_DOUBLE_EQ(t.position_sigma_m, 1e-3);
  EXPECT_DOUBLE_EQ(t.angle_sigma_rad, DegToRad(0.05));
  EXPECT_DOUBLE_EQ(t.clock_sigma_s, 1e-6);  // hardware trigger
  EXPECT_DOUBLE_EQ(t.jitter_sigma_s, 0.0);
  rig.time.trigger = Trigger::kFreeRunning;
  EXPECT_NEAR(ToleranceOf(rig, "C1", 60.0).clock_sigma_s, 1.0 / (60 * std::sqrt(12.0)), 1e-12);
  ReportedIntrinsicSigma reported;
  reported.focal_px = Vec2(0.0, 12.0);  // fixed aspect ratio: fx's sigma 0
  reported.principal_point_px = Vec2(2.0, 3.0);
  reported.distortion = std::vector<double>{0.01, 0.02};
  Intrinsics in = Intrinsics::Ideal(SensorOptions{});
  t = ToleranceOf(rig, "C1", 60.0, &reported, &in);
  EXPECT_DOUBLE_EQ(t.focal_sigma, 12.0 / in.fy_px);
  EXPECT_EQ(t.principal_point_sigma_px, Vec2(2.0, 3.0));
  EXPECT_DOUBLE_EQ(t.distortion_sigma[1], 0.02);
  CameraToleranceOverride mine;
  mine.name = "C1";
  mine.focal_sigma = 0.01;
  mine.trigger = Trigger::kSoftware;
  rig.cameras.push_back(mine);
  t = ToleranceOf(rig, "C1", 60.0, &reported, &in);
  EXPECT_DOUBLE_EQ(t.focal_sigma, 0.01);
  EXPECT_DOUBLE_EQ(t.clock_sigma_s, 0.5e-3);  // its own trigger's default
  EXPECT_DOUBLE_EQ(t.jitter_sigma_s, 0.1e-3);
  EXPECT_DOUBLE_EQ(ToleranceOf(rig, "C2", 60.0).focal_sigma, 0.003);
  // An ideal rig ignores what the calibration reports.
  t = ToleranceOf(RigOptions::Ideal(), "C1", 60.0, &reported, &in);
  EXPECT_EQ(t.focal_sigma, 0.0);
}

TEST(Rig, IdealIsAPresetThatNamesItselfBack) {
  EXPECT_TRUE(RigOptions::Ideal().IsIdeal());
  EXPECT_EQ(RigOptions::Ideal().PresetName(), std::optional<std::string>("ideal"));
  EXPECT_FALSE(RigOptions{}.IsIdeal());
  EXPECT_EQ(RigOptions{}.PresetName(), std::nullopt);
  EXPECT_FALSE(RigOptions::FromPreset("exact").has_value());
  RigOptions almost = RigOptions::Ideal();
  almost.object.radius_sigma_m = 1e-4;
  EXPECT_FALSE(almost.IsIdeal());
}

TEST(Rig, ARollingShuttersRowsAreExposedAfterTheMiddleRowBelowItAndBeforeAbove) {
  const Intrinsics in = Intrinsics::Ideal(SensorOptions{});  // 480 rows
  EXPECT_DOUBLE_EQ(RowTimeS(in, 0.01, 239.5), 0.0);
  EXPECT_NEAR(RowTimeS(in, 0.01, 479.5), 0.005, 1e-12);
  EXPECT_NEAR(RowTimeS(in, 0.01, -0.5), -0.005, 1e-12);
  EXPECT_EQ(RowTimeS(in, 0.0, 0.0), 0.0);
  EXPECT_EQ(RigOfThrow(0, 10, 20), 0);
  EXPECT_EQ(RigOfThrow(9, 10, 20), 9);  // at most one rig per throw
  EXPECT_EQ(RigOfThrow(9, 10, 2), 1);
  EXPECT_EQ(RigOfThrow(4, 10, 2), 0);
}

}  // namespace
}  // namespace throwcam

#include "imaging/reconstruction.h"

#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>

#include "core/random.h"
#include "imaging/error_model.h"
#include "imaging/sphere_model.h"
#include "tests/imaging/fisheye_camera.h"

namespace throwcam {
namespace {

constexpr double kRadius = 0.0322;

Camera Cam(const Vec3& position, const Vec3& target = Vec3(0, 1.4, 0.05)) {
  Camera c;
  c.intrinsics = Intrinsics::Ideal(SensorOptions{});
  c.pose = CameraPose::LookAt(position, target);
  return c;
}

Measurement Exact(const std::vector<Camera>& cameras, int i, const Vec3& x) {
  const auto m = AnalyticMeasurement(cameras[static_cast<size_t>(i)], i, x, kRadius, NoiseModel{});
  EXPECT_TRUE(m.has_value());
  return *m;
}

TEST(Reconstruction, RecoversTheCentreFromNoiseFreeMeasurements) {
  const std::vector<Camera> cameras = {Cam(Vec3(-0.2, -0.5, 0.1)), Cam(Vec3(0.2, 2.9, 0.2)),
                                       Cam(Vec3(2.5, 1.4, 0.6)), Cam(Vec3(0.1, 3.0, 0.4))};
  Rng rng(31, 1);
  for (int trial = 0; trial < 50; ++trial) {
    const Vec3 x(rng.Symmetric(0.1), rng.Uniform(0.8, 2.0), rng.Uniform(0.0, 0.15));
    for (size_t n = 1; n <= cameras.size(); ++n) {
      std::vector<Measurement> ms;
      for (size_t i = 0; i < n; ++i) ms.push_back(Exact(cameras, static_cast<int>(i), x));
      const Reconstruction r = ReconstructFused(cameras, ms, kRadius);
      ASSERT_TRUE(r.ok()) << ToString(r.status);
      EXPECT_LT((r.position_m - x).norm(), 1e-9) << n << " cameras";
      EXPECT_EQ(r.cameras_used, static_cast<int>(n));
    }
  }
}

// One 180-degree fisheye camera measures the ball alone out to 85 degrees off its axis: the
// size cue and the centre give the position back, as they do on a pinhole's axis.
TEST(Reconstruction, OneFisheyeCameraRecoversTheCentreFarOffItsAxis) {
  const Camera c = FisheyeCamera(Vec3(1.2, 0.6, 0.5), Vec3(0, 0, 0));
  const std::vector<Camera> cameras = {c};
  for (double off_axis_deg = 0; off_axis_deg <= 85; off_axis_deg += 5) {
    const double a = off_axis_deg * kPi / 180;
    for (double distance : {0.5, 1.5, 3.0}) {
      const Vec3 x = c.pose.WorldFromCam(distance * Vec3(std::sin(a), 0.3 * std::sin(a),
                                                         std::cos(a)).normalized());
      const std::vector<Measurement> ms = {Exact(cameras, 0, x)};
      const Reconstruction r = ReconstructFused(cameras, ms, kRadius);
      ASSERT_TRUE(r.ok()) << ToString(r.status) << " at " << off_axis_deg << " deg, " << distance
                          << " m";
      EXPECT_LT((r.position_m - x).norm(), 1e-9) << off_axis_deg << " deg, " << distance << " m";
    }
  }
}

TEST(Reconstruction, TriangulationEqualsOpenCv) {
  const std::vector<Camera> cameras = {Cam(Vec3(-0.2, -0.5, 0.1)), Cam(Vec3(0.2, 2.9, 0.2))};
  Rng rng(32, 2);
  for (int trial = 0; trial < 30; ++trial) {
    const Vec3 x(rng.Symmetric(0.1), rng.Uniform(0.5, 2.3), rng.Uniform(0.0, 0.15));
    std::vector<Measurement> ms = {Exact(cameras, 0, x), Exact(cameras, 1, x)};
    for (Measurement& m : ms) m.center_px += Vec2(rng.Symmetric(0.5), rng.Symmetric(0.5));
    const auto ours = TriangulateCentres(cameras, ms);
    ASSERT_TRUE(ours.has_value());
    cv::Mat p[2];
    cv::Mat pts[2];
    for (int i = 0; i < 2; ++i) {
      Eigen::Matrix<double, 3, 4> rt;
      rt.leftCols<3>() = cameras[i].pose.rotation;
      rt.col(3) = cameras[i].pose.translation;
      const Eigen::Matrix<double, 3, 4> proj = cameras[i].intrinsics.K() * rt;
      p[i] = cv::Mat(3, 4, CV_64F);
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 4; ++c) p[i].at<double>(r, c) = proj(r, c);
      }
      pts[i] = (cv::Mat_<double>(2, 1) << ms[i].center_px.x(), ms[i].center_px.y());
    }
    cv::Mat x4;
    cv::triangulatePoints(p[0], p[1], pts[0], pts[1], x4);
    const Vec3 cv_x(x4.at<double>(0) / x4.at<double>(3), x4.at<double>(1) / x4.at<double>(3),
                    x4.at<double>(2) / x4.at<double>(3));
    EXPECT_LT((*ours - cv_x).norm(), 1e-9) << "trial " << trial;
  }
}

TEST(Reconstruction, ParallelRaysWithoutTheSizeCueAreDegenerate) {
  // Two cameras on one line through the ball: their rays coincide.
  const Vec3 x(0, 1.5, 0.1);
  const std::vector<Camera> cameras = {Cam(Vec3(0, -0.5, 0.1), x), Cam(Vec3(0, -1.0, 0.1), x)};
  std::vector<Measurement> ms = {Exact(cameras, 0, x), Exact(cameras, 1, x)};
  EXPECT_FALSE(TriangulateCentres(cameras, ms).has_value());
  for (Measurement& m : ms) m.sigma_radius_px = 0.0;  // centres only
  EXPECT_EQ(ReconstructFused(cameras, ms, kRadius).status, ReconstructionStatus::kDegenerate);
  // With the size cue the same two views are enough.
  ms = {Exact(cameras, 0, x), Exact(cameras, 1, x)};
  const Reconstruction r = ReconstructFused(cameras, ms, kRadius);
  ASSERT_TRUE(r.ok());
  EXPECT_LT((r.position_m - x).norm(), 1e-9);
}

TEST(Reconstruction, NothingSeenAndBallOutOfViewInSomeFrames) {
  const std::vector<Camera> cameras = {Cam(Vec3(-0.2, -0.5, 0.1)), Cam(Vec3(0.2, 2.9, 0.2))};
  std::vector<Measurement> ms(2);
  ms[0].camera = 0;
  ms[1].camera = 1;
  EXPECT_EQ(ReconstructFused(cameras, ms, kRadius).status, ReconstructionStatus::kNoMeasurement);
  EXPECT_EQ(ReconstructPaper(cameras, ms, kRadius).status, ReconstructionStatus::kNoMeasurement);
  const Vec3 x(0.02, 1.0, 0.08);
  ms[1] = Exact(cameras, 1, x);  // only camera 1 sees it
  const Reconstruction r = ReconstructFused(cameras, ms, kRadius);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.cameras_used, 1);
  EXPECT_LT((r.position_m - x).norm(), 1e-9);
}

TEST(Reconstruction, OnAxisFormulaIsBiasedOffAxis) {
  const Camera camera = Cam(Vec3(0, -0.5, 0), Vec3(0, 2, 0));
  double previous_bias = -1;
  for (double angle_deg : {0.0, 5.0, 10.0, 15.0}) {
    const double d = 1.5;
    const Vec3 x(d * std::sin(DegToRad(angle_deg)), -0.5 + d * std::cos(DegToRad(angle_deg)), 0);
    const Measurement m = Exact({camera}, 0, x);
    const auto estimate = OnAxisSizeEstimate(camera, m, kRadius);
    ASSERT_TRUE(estimate.has_value());
    const double bias = (*estimate - x).norm();
    if (angle_deg == 0.0) {
      EXPECT_LT(bias, 0.001);  // only the sqrt(d^2 - R^2) term on axis
    }
    EXPECT_GT(bias, previous_bias);
    previous_bias = bias;
    const Reconstruction exact = ReconstructFused({camera}, {m}, kRadius);
    EXPECT_LT((exact.position_m - x).norm(), 1e-9);
  }
}

}  // namespace
}  // namespace throwcam

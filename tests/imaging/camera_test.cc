#include "imaging/camera.h"

#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>

#include "core/check.h"
#include "core/random.h"

namespace throwcam {
namespace {

Camera PaperCamera(const Vec3& position, const Vec3& target) {
  Camera c;
  c.name = "test";
  c.intrinsics = Intrinsics::Ideal(SensorOptions{});
  c.pose = CameraPose::LookAt(position, target);
  return c;
}

Vec2 OpenCvProject(const Camera& camera, const Vec3& point) {
  cv::Mat r_mat(3, 3, CV_64F);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) r_mat.at<double>(i, j) = camera.pose.rotation(i, j);
  }
  cv::Mat rvec;
  cv::Rodrigues(r_mat, rvec);
  const cv::Mat tvec = (cv::Mat_<double>(3, 1) << camera.pose.translation.x(),
                        camera.pose.translation.y(), camera.pose.translation.z());
  const Intrinsics& k = camera.intrinsics;
  const cv::Mat k_mat =
      (cv::Mat_<double>(3, 3) << k.fx_px, 0, k.cx_px, 0, k.fy_px, k.cy_px, 0, 0, 1);
  const cv::Mat dist = (cv::Mat_<double>(1, 5) << k.distortion[0], k.distortion[1], k.distortion[2],
                        k.distortion[3], k.distortion[4]);
  std::vector<cv::Point3d> object{{point.x(), point.y(), point.z()}};
  std::vector<cv::Point2d> image;
  cv::projectPoints(object, rvec, tvec, k_mat, dist, image);
  return {image[0].x, image[0].y};
}

TEST(Camera, ProjectionEqualsOpenCvOnRandomPoses) {
  Rng rng(1, 2);
  for (int trial = 0; trial < 200; ++trial) {
    const Vec3 position(rng.Uniform(-1.5, 1.5), rng.Uniform(-0.5, 3.5), rng.Uniform(-0.5, 1.5));
    const Vec3 target(rng.Uniform(-0.5, 0.5), rng.Uniform(0, 3), rng.Uniform(0, 0.5));
    if ((target - position).norm() < 0.3) continue;
    Camera camera = PaperCamera(position, target);
    camera.pose = CameraPose::LookAt(position, target, rng.Symmetric(0.5));
    if (trial % 2 == 1) {  // with lens distortion too
      camera.intrinsics.distortion = {rng.Symmetric(0.3), rng.Symmetric(0.1), rng.Symmetric(0.002),
                                      rng.Symmetric(0.002), rng.Symmetric(0.02)};
      camera.intrinsics.fy_px *= 1.01;
    }
    const Vec3 point = target + Vec3(rng.Symmetric(0.3), rng.Symmetric(0.3), rng.Symmetric(0.3));
    const PointProjection p = ProjectPoint(camera, point);
    if (p.visibility == Visibility::kBehindCamera) continue;
    EXPECT_LT((p.pixel - OpenCvProject(camera, point)).norm(), 1e-9) << "trial " << trial;
  }
}

TEST(Camera, YawPitchRollInvertsFromYawPitch) {
  Rng rng(11, 12);
  for (int trial = 0; trial < 200; ++trial) {
    const Vec3 angles(rng.Symmetric(kPi * 0.999), rng.Symmetric(kPi / 2 * 0.999),
                      rng.Symmetric(kPi * 0.999));
    const CameraPose pose = CameraPose::FromYawPitch(Vec3(1, 2, 3), angles.x(), angles.y(), angles.z());
    EXPECT_LT((pose.YawPitchRollRad() - angles).norm(), 1e-9) << trial;
  }
}

TEST(Camera, LookAtPosesLookAtTheirTargetWithWorldUpUpInTheImage) {
  Rng rng(3, 4);
  for (int trial = 0; trial < 100; ++trial) {
    const Vec3 position(rng.Uniform(-2, 2), rng.Uniform(-1, 4), rng.Uniform(-1, 2));
    const Vec3 target(rng.Uniform(-1, 1), rng.Uniform(0, 3), rng.Uniform(-0.5, 0.5));
    const Camera camera = PaperCamera(position, target);
    const PointProjection p = ProjectPoint(camera, target);
    ASSERT_EQ(p.visibility, Visibility::kInImage);
    EXPECT_NEAR(p.pixel.x(), camera.intrinsics.cx_px, 1e-9);
    EXPECT_NEAR(p.pixel.y(), camera.intrinsics.cy_px, 1e-9);
    // A point straight above the target appears above it (smaller v), not left or right.
    const PointProjection above = ProjectPoint(camera, target + Vec3(0, 0, 0.05));
    EXPECT_LT(above.pixel.y(), p.pixel.y());
    EXPECT_NEAR(above.pixel.x(), p.pixel.x(), 1e-6 * (1 + std::abs(above.pixel.x())) + 1e-6);
    // The rotation is proper.
    EXPECT_NEAR(camera.pose.rotation.determinant(), 1.0, 1e-12);
    EXPECT_LT((camera.pose.Center() - position).norm(), 1e-12);
  }
}

TEST(Camera, YawPitchAndLookAtAgree) {
  const Vec3 position(0.2, 2.9, 0.2);
  const double yaw = DegToRad(-170);
  const double pitch = DegToRad(-5);
  const Vec3 forward(std::sin(yaw) * std::cos(pitch), std::cos(yaw) * std::cos(pitch),
                     std::sin(pitch));
  const CameraPose a = CameraPose::FromYawPitch(position, yaw, pitch, 0.1);
  const CameraPose b = CameraPose::LookAt(position, position + 2.0 * forward, 0.1);
  EXPECT_LT((a.rotation - b.rotation).norm(), 1e-12);
  EXPECT_LT((a.translation - b.translation).norm(), 1e-12);
}

TEST(Camera, LookingStraightDownIsWellDefined) {
  const CameraPose pose = CameraPose::LookAt(Vec3(0, 1, 3), Vec3(0, 1, 0));
  EXPECT_TRUE(pose.rotation.allFinite());
  EXPECT_NEAR(pose.rotation.determinant(), 1.0, 1e-12);
  EXPECT_LT((pose.Forward() - Vec3(0, 0, -1)).norm(), 1e-12);
}

TEST(Camera, RejectsACameraAtItsOwnTarget) {
  EXPECT_THROW(CameraPose::LookAt(Vec3(1, 2, 3), Vec3(1, 2, 3)), Error);
}

TEST(Camera, BehindAndOutsideAreOutcomesNotCrashes) {
  const Camera camera = PaperCamera(Vec3(0, -1, 0), Vec3(0, 0, 0));
  EXPECT_EQ(ProjectPoint(camera, Vec3(0, -2, 0)).visibility, Visibility::kBehindCamera);
  EXPECT_EQ(ProjectPoint(camera, Vec3(0, -1, 0)).visibility, Visibility::kBehindCamera);
  EXPECT_EQ(ProjectPoint(camera, Vec3(5, 0, 0)).visibility, Visibility::kOutsideImage);
  EXPECT_EQ(ProjectPoint(camera, Vec3(0, 1, 0)).visibility, Visibility::kInImage);
}

TEST(Intrinsics, IdealSensorOfThePaper) {
  const Intrinsics k = Intrinsics::Ideal(SensorOptions{});
  EXPECT_DOUBLE_EQ(k.fx_px, 1000.0);
  EXPECT_DOUBLE_EQ(k.cx_px, 375.5);
  EXPECT_DOUBLE_EQ(k.cy_px, 239.5);
  EXPECT_NEAR(RadToDeg(k.HorizontalFovRad()), 41.2, 0.05);  // Table 2 of the paper
}

TEST(Intrinsics, UndistortInvertsDistortAsOpenCvDoes) {
  Intrinsics k = Intrinsics::Ideal(SensorOptions{});
  k.distortion = {-0.25, 0.08, 0.001, -0.0015, -0.01};
  const cv::Mat k_mat =
      (cv::Mat_<double>(3, 3) << k.fx_px, 0, k.cx_px, 0, k.fy_px, k.cy_px, 0, 0, 1);
  const cv::Mat dist = (cv::Mat_<double>(1, 5) << k.distortion[0], k.distortion[1], k.distortion[2],
                        k.distortion[3], k.distortion[4]);
  Rng rng(5, 6);
  for (int i = 0; i < 100; ++i) {
    const Vec2 uv(rng.Uniform(0, 751), rng.Uniform(0, 479));
    const Vec2 xy = k.NormalizedFromPixel(uv);
    EXPECT_LT((k.PixelFromNormalized(xy) - uv).norm(), 1e-9);
    std::vector<cv::Point2d> in{{uv.x(), uv.y()}};
    std::vector<cv::Point2d> out;
    cv::undistortPoints(
        in, out, k_mat, dist, cv::noArray(), cv::noArray(),
        cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 100, 1e-15));
    EXPECT_LT((xy - Vec2(out[0].x, out[0].y)).norm(), 1e-6);
  }
}

// The grid of every pixel's normalised coordinates, each solved from its neighbours', against
// one cold Undistort per pixel (and so against cv::undistortPoints above): radtan with strong
// barrel and pincushion, the rational model, and the equidistant fisheye.
TEST(Intrinsics, TheNormalizedGridIsEveryPixelsUndistort) {
  Rng rng(11, 12);
  for (int trial = 0; trial < 6; ++trial) {
    Intrinsics k = Intrinsics::Ideal(SensorOptions{});
    k.width_px = 320;
    k.height_px = 240;
    k.cx_px = 161.3;
    k.cy_px = 118.7;
    k.fx_px = k.fy_px = 300.0;  // a wide field: the corners 28 degrees off the axis
    if (trial == 5) {
      k.model = LensModel::kEquidistant;
      k.distortion = {0.02, -0.01, 0.003, 0, 0, 0, 0, 0};
    } else {
      k.distortion = {trial % 2 ? 0.2 : -0.3, rng.Symmetric(0.08), rng.Symmetric(0.002),
                      rng.Symmetric(0.002), rng.Symmetric(0.01), 0, 0, 0};
      // Trial 4's rational term folds the corners (no inverse there): off the field, the grid
      // must not do worse than a cold Undistort.
      if (trial >= 3) k.distortion[5] = rng.Symmetric(0.2);
    }
    const std::vector<Vec2> grid = k.NormalizedGrid();
    ASSERT_EQ(grid.size(), 320u * 240u);
    double worst = 0.0;
    int worse = 0;
    for (int v = 0; v < k.height_px; ++v) {
      for (int u = 0; u < k.width_px; ++u) {
        const Vec2 uv(u, v);
        const Vec2 cold = k.NormalizedFromPixel(uv);
        const Vec2 warm = grid[static_cast<size_t>(v * k.width_px + u)];
        const double cold_px = (k.PixelFromNormalized(cold) - uv).norm();
        const double warm_px = (k.PixelFromNormalized(warm) - uv).norm();
        // Where the pixel is inside the lens's field (the cold solution inverts it), the same
        // point (on the folded lens the fold's other root may invert it as well); anywhere,
        // never a worse one.
        if (cold_px < 1e-9 && trial != 4) worst = std::max(worst, (warm - cold).norm());
        worse += warm_px > std::max(cold_px, 1e-9);
      }
    }
    EXPECT_LT(worst, 1e-13) << trial;
    EXPECT_EQ(worse, 0) << trial;
  }
  // Without distortion: the pinhole's coordinates exactly.
  const Intrinsics ideal = Intrinsics::Ideal(SensorOptions{});
  const std::vector<Vec2> grid = ideal.NormalizedGrid();
  EXPECT_EQ(grid[5 * 752 + 7], Vec2((7 - ideal.cx_px) / ideal.fx_px, (5 - ideal.cy_px) / ideal.fy_px));
}

// The rational model (ROS's rational_polynomial): k1-k6 with p1, p2, as cv::projectPoints with
// 8 coefficients, and its analytic Jacobian against finite differences.
TEST(Intrinsics, TheRationalModelIsOpenCvsEightTermModel) {
  Rng rng(7, 8);
  for (int trial = 0; trial < 100; ++trial) {
    Camera camera = PaperCamera(Vec3(rng.Symmetric(1), -1, rng.Symmetric(0.5)), Vec3(0, 1.5, 0));
    Intrinsics& k = camera.intrinsics;
    k.distortion = {rng.Symmetric(0.3), rng.Symmetric(0.1), rng.Symmetric(0.002),
                    rng.Symmetric(0.002), rng.Symmetric(0.02), rng.Symmetric(0.2),
                    rng.Symmetric(0.05), rng.Symmetric(0.01)};
    const Vec3 point = Vec3(0, 1.5, 0) + Vec3(rng.Symmetric(0.4), rng.Symmetric(0.4), rng.Symmetric(0.3));
    const PointProjection p = ProjectPoint(camera, point);
    if (p.visibility == Visibility::kBehindCamera) continue;
    cv::Mat r_mat, rvec;
    cv::eigen2cv(camera.pose.rotation, r_mat);
    cv::Rodrigues(r_mat, rvec);
    const cv::Mat tvec = (cv::Mat_<double>(3, 1) << camera.pose.translation.x(),
                          camera.pose.translation.y(), camera.pose.translation.z());
    cv::Mat k_mat;
    cv::eigen2cv(k.K(), k_mat);
    const cv::Mat dist(1, 8, CV_64F, k.distortion.data());
    std::vector<cv::Point2d> image;
    cv::projectPoints(std::vector<cv::Point3d>{{point.x(), point.y(), point.z()}}, rvec, tvec,
                      k_mat, dist, image);
    EXPECT_LT((p.pixel - Vec2(image[0].x, image[0].y)).norm(), 1e-9) << trial;
    const Vec2 xy(rng.Symmetric(0.3), rng.Symmetric(0.2));
    Mat2 numeric;
    for (int c = 0; c < 2; ++c) {
      Vec2 h = Vec2::Zero();
      h[c] = 1e-6;
      numeric.col(c) = (k.Distort(xy + h) - k.Distort(xy - h)) / 2e-6;
    }
    EXPECT_LT((k.DistortJacobian(xy) - numeric).norm(), 1e-7) << trial;
    EXPECT_LT((k.Undistort(k.Distort(xy)) - xy).norm(), 1e-12) << trial;
  }
}

// The equidistant fisheye model against cv::fisheye: projection, undistortion and the analytic
// Jacobian, out to 85 degrees from the axis on a 180-degree lens.
TEST(Intrinsics, TheEquidistantModelIsCvFisheye) {
  Rng rng(9, 10);
  for (int trial = 0; trial < 200; ++trial) {
    Intrinsics k;
    k.width_px = 752;
    k.height_px = 480;
    k.model = LensModel::kEquidistant;
    k.fx_px = 240.0 / (kPi / 2) * (1 + rng.Symmetric(0.05));  // the image circle's 240 px: 180 deg
    k.fy_px = k.fx_px * (1 + rng.Symmetric(0.01));
    k.cx_px = 375.5 + rng.Symmetric(3);
    k.cy_px = 239.5 + rng.Symmetric(3);
    if (trial % 2 == 1) {
      k.distortion = {rng.Symmetric(0.05), rng.Symmetric(0.01), rng.Symmetric(0.002),
                      rng.Symmetric(0.0005), 0, 0, 0, 0};
    }
    const double theta = rng.Uniform(0, DegToRad(85));
    const double phi = rng.Uniform(0, 2 * kPi);
    const Vec3 ray(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
    const Vec2 xy(ray.x() / ray.z(), ray.y() / ray.z());
    const Vec2 uv = k.PixelFromNormalized(xy);

    cv::Mat k_mat;
    cv::eigen2cv(k.K(), k_mat);
    const cv::Mat d = (cv::Mat_<double>(1, 4) << k.distortion[0], k.distortion[1], k.distortion[2],
                       k.distortion[3]);
    std::vector<cv::Point2d> image;
    cv::fisheye::projectPoints(std::vector<cv::Point3d>{{ray.x(), ray.y(), ray.z()}}, image,
                               cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), k_mat, d);
    EXPECT_LT((uv - Vec2(image[0].x, image[0].y)).norm(), 1e-9) << trial;

    std::vector<cv::Point2d> undistorted;
    cv::fisheye::undistortPoints(std::vector<cv::Point2d>{{uv.x(), uv.y()}}, undistorted, k_mat, d,
                                 cv::noArray(), cv::noArray(),
                                 cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 100, 1e-15));
    const Vec2 back = k.NormalizedFromPixel(uv);
    // Both recover the ray: compare directions (far off-axis x/z is large).
    const Vec3 mine = Vec3(back.x(), back.y(), 1).normalized();
    const Vec3 opencv = Vec3(undistorted[0].x, undistorted[0].y, 1).normalized();
    EXPECT_LT((mine - ray).norm(), 1e-9) << trial;
    // OpenCV 4.6 inverts by a fixed-point iteration that, with distortion, stalls beyond
    // about 80 degrees (1e-2 rad off at 84); Newton's method does not (the line above).
    if (theta < DegToRad(75)) {
      EXPECT_LT((opencv - ray).norm(), 1e-7) << trial;
    }

    Mat2 numeric;
    const double h = 1e-7 * (1 + xy.norm());
    for (int c = 0; c < 2; ++c) {
      Vec2 step = Vec2::Zero();
      step[c] = h;
      numeric.col(c) = (k.Distort(xy + step) - k.Distort(xy - step)) / (2 * h);
    }
    EXPECT_LT((k.DistortJacobian(xy) - numeric).norm(), 1e-6 * (1 + numeric.norm())) << trial;
  }
  // 90 degrees off the axis is the image circle; the centre is the principal point.
  Intrinsics k;
  k.model = LensModel::kEquidistant;
  k.fx_px = k.fy_px = 240.0 / (kPi / 2);
  k.cx_px = 375.5;
  k.cy_px = 239.5;
  EXPECT_TRUE(k.HasDistortion());
  EXPECT_NEAR((k.PixelFromNormalized(Vec2(1e8, 0)) - Vec2(375.5 + 240.0, 239.5)).norm(), 0, 1e-5);
  EXPECT_LT((k.PixelFromNormalized(Vec2(0, 0)) - Vec2(375.5, 239.5)).norm(), 1e-12);
}

}  // namespace
}  // namespace throwcam

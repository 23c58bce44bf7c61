#include "imaging/sphere_model.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/random.h"
#include "imaging/sphere_projection.h"

namespace throwcam {
namespace {

Camera RandomCamera(Rng& rng) {
  Camera c;
  c.intrinsics = Intrinsics::Ideal(SensorOptions{});
  c.intrinsics.fy_px *= rng.Uniform(0.98, 1.02);
  const Vec3 position(rng.Uniform(-1.5, 1.5), rng.Uniform(-0.5, 3.5), rng.Uniform(-0.5, 1.5));
  c.pose = CameraPose::LookAt(position, Vec3(rng.Symmetric(0.3), rng.Uniform(0.5, 2.5), 0.1),
                              rng.Symmetric(0.3));
  return c;
}

TEST(SphereModel, AgreesWithTheConicOutline) {
  Rng rng(21, 1);
  int tested = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const Camera camera = RandomCamera(rng);
    const Vec3 x(rng.Symmetric(0.3), rng.Uniform(0.0, 2.9), rng.Uniform(0.0, 0.4));
    const double radius = rng.Uniform(0.02, 0.08);
    const SphereImage image = ProjectSphere(camera, x, radius);
    const auto predicted = PredictSphere(camera, x, radius);
    if (image.visibility == Visibility::kBehindCamera) {
      EXPECT_FALSE(predicted.has_value());
      continue;
    }
    ASSERT_TRUE(predicted.has_value());
    ++tested;
    const Ellipse& e = image.outline_ideal_px;
    EXPECT_LT((predicted->center_px - e.center).norm(), 1e-7 * (1 + e.center.norm()));
    EXPECT_NEAR(predicted->radius_px, std::sqrt(e.semi_major * e.semi_minor),
                1e-9 * (1 + predicted->radius_px));
  }
  EXPECT_GT(tested, 150);
}

TEST(SphereModel, AnalyticJacobianEqualsCentralDifferences) {
  Rng rng(22, 2);
  for (int trial = 0; trial < 200; ++trial) {
    const Camera camera = RandomCamera(rng);
    const Vec3 x(rng.Symmetric(0.3), rng.Uniform(0.0, 2.9), rng.Uniform(0.0, 0.4));
    const double radius = 0.0322;
    Mat3 j;
    if (!PredictSphere(camera, x, radius, &j)) continue;
    if (camera.pose.CamFromWorld(x).z() < 0.2) continue;  // keep the differences well-posed
    Mat3 numeric;
    const double h = 1e-6;
    for (int k = 0; k < 3; ++k) {
      Vec3 dx = Vec3::Zero();
      dx[k] = h;
      const auto plus = PredictSphere(camera, x + dx, radius);
      const auto minus = PredictSphere(camera, x - dx, radius);
      numeric.col(k) << (plus->center_px - minus->center_px) / (2 * h),
          (plus->radius_px - minus->radius_px) / (2 * h);
    }
    EXPECT_LT((j - numeric).norm(), 1e-5 * (1 + j.norm())) << "trial " << trial;
  }
}

TEST(SphereModel, IdealAndDistortedPixelsRoundTrip) {
  Rng rng(23, 3);
  Camera camera = RandomCamera(rng);
  camera.intrinsics.distortion = {-0.2, 0.05, 0.001, -0.001, 0.0};
  Measurement m;
  m.visible = true;
  m.center_px = Vec2(500.3, 120.7);
  m.radius_px = 12.5;
  m.sigma_center_px = 0.05;
  m.sigma_radius_px = 0.03;
  const Measurement back = FromIdealPixels(camera, ToIdealPixels(camera, m));
  EXPECT_LT((back.center_px - m.center_px).norm(), 1e-9);
  EXPECT_NEAR(back.radius_px, m.radius_px, 1e-9);
  EXPECT_NEAR(back.sigma_radius_px, m.sigma_radius_px, 1e-12);
}

}  // namespace
}  // namespace throwcam

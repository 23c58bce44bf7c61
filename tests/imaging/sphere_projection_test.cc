#include "imaging/sphere_projection.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/random.h"

namespace throwcam {
namespace {

Camera MakeCamera(const Vec3& position, const Vec3& target) {
  Camera c;
  c.intrinsics = Intrinsics::Ideal(SensorOptions{});
  c.pose = CameraPose::LookAt(position, target);
  return c;
}

// The ray through an outline pixel makes the cone's half-angle with the ray to the centre.
void ExpectOnTangentCone(const Camera& camera, const Vec3& center, double radius,
                         const std::vector<Vec2>& outline) {
  const Vec3 c = camera.pose.CamFromWorld(center);
  const double cos_alpha = std::sqrt(c.squaredNorm() - radius * radius) / c.norm();
  for (const Vec2& uv : outline) {
    const Vec2 xy = camera.intrinsics.NormalizedFromPixel(uv);
    const Vec3 ray = Vec3(xy.x(), xy.y(), 1.0).normalized();
    EXPECT_NEAR(ray.dot(c.normalized()), cos_alpha, 1e-12);
  }
}

TEST(SphereProjection, OutlinePointsLieOnTheTangentCone) {
  Rng rng(11, 12);
  int tested = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const Vec3 position(rng.Uniform(-1.5, 1.5), rng.Uniform(-0.5, 3.5), rng.Uniform(-0.5, 1.5));
    const Camera camera = MakeCamera(position, Vec3::Zero());
    const Vec3 center(rng.Uniform(-0.3, 0.3), rng.Uniform(0.0, 2.9), rng.Uniform(0.0, 0.4));
    const double radius = rng.Uniform(0.01, 0.1);
    const SphereImage image = ProjectSphere(camera, center, radius);
    if (!image.Visible()) continue;
    ++tested;
    ExpectOnTangentCone(camera, center, radius, SphereOutlinePx(camera, image, 16));
    EXPECT_GE(image.outline_ideal_px.semi_major, image.outline_ideal_px.semi_minor);
  }
  EXPECT_GT(tested, 60);
}

TEST(SphereProjection, OutlineWithLensDistortionStaysOnTheCone) {
  Camera camera = MakeCamera(Vec3(-0.2, -0.5, 0.1), Vec3::Zero());
  camera.intrinsics.distortion = {-0.2, 0.05, 0.001, 0.0005, 0.0};
  const Vec3 center(0.15, 1.0, -0.15);
  const SphereImage image = ProjectSphere(camera, center, 0.0322);
  ASSERT_TRUE(image.Visible());
  ExpectOnTangentCone(camera, center, 0.0322, SphereOutlinePx(camera, image, 32));
}

TEST(SphereProjection, OnTheOpticalAxisTheImageIsACircleOfClosedFormRadius) {
  const Camera camera = MakeCamera(Vec3(0, -1, 0), Vec3::Zero());
  const double d = 3.0;
  const double r = 0.0322;
  const SphereImage image = ProjectSphere(camera, Vec3(0, d - 1, 0), r);
  ASSERT_EQ(image.visibility, Visibility::kInImage);
  const double expected = camera.intrinsics.fx_px * r / std::sqrt(d * d - r * r);
  EXPECT_NEAR(image.outline_ideal_px.semi_major, expected, 1e-9);
  EXPECT_NEAR(image.outline_ideal_px.semi_minor, expected, 1e-9);
  EXPECT_NEAR(image.outline_ideal_px.center.x(), camera.intrinsics.cx_px, 1e-9);
  // The paper's on-axis formula d = f R / (r_px pitch) is off by the sqrt(d^2 - R^2) term only.
  EXPECT_NEAR(1000.0 * r / expected, d, 2e-4);
}

TEST(SphereProjection, OffAxisTheImageIsAnEllipseElongatedRadially) {
  const Camera camera = MakeCamera(Vec3(0, -1, 0), Vec3::Zero());
  // About 15 degrees off-axis to the right.
  const SphereImage image = ProjectSphere(camera, Vec3(0.5, 0.9, 0.0), 0.0322);
  ASSERT_EQ(image.visibility, Visibility::kInImage);
  const Ellipse& e = image.outline_ideal_px;
  EXPECT_GT(e.semi_major / e.semi_minor, 1.02);
  EXPECT_NEAR(std::abs(std::cos(e.angle_rad)), 1.0, 1e-9);  // major axis along u
  // The ellipse's centre lies farther from the axis than the image of the sphere's centre.
  EXPECT_GT(e.center.x(), image.center_px.x());
}

TEST(SphereProjection, ReportsBehindOutsidePartlyAndInside) {
  const Camera camera = MakeCamera(Vec3(0, -1, 0), Vec3::Zero());
  EXPECT_EQ(ProjectSphere(camera, Vec3(0, -2, 0), 0.03).visibility, Visibility::kBehindCamera);
  // Straddling the camera plane.
  EXPECT_EQ(ProjectSphere(camera, Vec3(0.5, -1.01, 0), 0.03).visibility, Visibility::kBehindCamera);
  EXPECT_EQ(ProjectSphere(camera, Vec3(0, -1.01, 0), 0.03).visibility,
            Visibility::kCameraInsideSphere);
  EXPECT_EQ(ProjectSphere(camera, Vec3(3, 0, 0), 0.03).visibility, Visibility::kOutsideImage);
  // Half out of frame: centre on the right edge of the image.
  const double x_edge = 1.0 * (camera.intrinsics.width_px / 2.0) / camera.intrinsics.fx_px;
  const SphereImage half = ProjectSphere(camera, Vec3(x_edge, 0, 0), 0.03);
  EXPECT_EQ(half.visibility, Visibility::kPartlyInImage);
}

}  // namespace
}  // namespace throwcam

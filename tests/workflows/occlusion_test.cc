// Occlusion is exact: where a box hides frames of the flight from a camera, the analytic model
// and the image pipeline both lose exactly those frames, as an independent ray-box computation
// (slabs over the sphere's tangent cone, not Embree) says.
#include <gtest/gtest.h>

#include "imaging/sphere_projection.h"
#include "tests/workflows/test_studies.h"
#include "workflows/observe.h"

namespace throwcam {
namespace {

// Whether the segment from `origin` along unit `dir` meets the axis-aligned box before `t_max`.
bool SlabBlocks(const Vec3& lo, const Vec3& hi, const Vec3& origin, const Vec3& dir, double t_max) {
  double enter = 0.0, leave = t_max;
  for (int k = 0; k < 3; ++k) {
    const double a = (lo[k] - origin[k]) / dir[k];
    const double b = (hi[k] - origin[k]) / dir[k];
    enter = std::max(enter, std::min(a, b));
    leave = std::min(leave, std::max(a, b));
  }
  return enter < leave;
}

// How much of the ball the box hides from the camera: rays to 256 points of the tangent cone
// widened by `margin_rad`, and to the centre.
bool ConeBlocked(const Vec3& lo, const Vec3& hi, const Vec3& camera, const Vec3& x, double r,
                 double margin_rad) {
  const double d = (x - camera).norm();
  const Vec3 u = (x - camera) / d;
  if (SlabBlocks(lo, hi, camera, u, d - r)) return true;
  const Vec3 e1 = u.unitOrthogonal(), e2 = u.cross(e1);
  const double beta = std::asin(r / d) + margin_rad;
  for (int j = 0; j < 256; ++j) {
    const double phi = 2 * kPi * j / 256;
    const Vec3 dir = std::cos(beta) * u + std::sin(beta) * (std::cos(phi) * e1 + std::sin(phi) * e2);
    if (SlabBlocks(lo, hi, camera, dir, d * std::cos(beta))) return true;
  }
  return false;
}

TEST(Occlusion, TheModelAndThePipelineLoseExactlyTheFramesABoxHides) {
  // A camera beside the flight, a box between them hiding its middle.
  const Vec3 lo(0.35, 1.25, -0.3), hi(0.45, 1.85, 0.5);
  const std::string box =
      "plant:\n  boxes:\n    - {name: screen, center_m: [0.4, 1.55, 0.1], size_m: [0.1, 0.6, 0.8], "
      "color_rgb: [60, 60, 200]}\n";
  std::string text = PaperSceneText(3);
  text = text.substr(0, text.find("plant_file:")) + box;
  text.replace(text.find("cameras:"), std::string("cameras:").size(),
               "cameras:\n  - name: side\n    position_m: [2.5, 1.5, 0.25]\n"
               "    look_at_m: [0.0, 1.5, 0.1]");
  const Study study = LoadStudyFromString(text, "occlusion.yaml").study;
  const auto side = SelectCameras(study, {"side"}, [](size_t) { return SourceLocation{}; });
  const Camera& camera = side.front().camera;
  const Vec3 centre = camera.pose.Center();
  const double r = study.object.radius_m;
  ObserveOptions options;
  options.sensor = SensorKind::kImage;
  const auto image = ObserveAll(study, side, options);
  options.sensor = SensorKind::kAnalytic;
  const auto analytic = ObserveAll(study, side, options);
  const double pixel = 1.0 / camera.intrinsics.fx_px;
  int hidden = 0, seen = 0;
  for (size_t t = 0; t < image.size(); ++t) {
    for (size_t k = 0; k < image[t].frames.size(); ++k) {
      const Vec3& x = image[t].truth.position_m[k];
      if (ProjectSphere(camera, x, r).visibility != Visibility::kInImage) continue;
      const bool blocked = ConeBlocked(lo, hi, centre, x, r, 0.0);
      const bool clear = !ConeBlocked(lo, hi, centre, x, r, 2.5 * pixel);
      ASSERT_TRUE(blocked || clear) << "frame " << k << " grazes the box: move it";
      const bool image_lost = !image[t].frames[k].error_mm.has_value();
      const bool model_lost = analytic[t].frames[k].predicted_lost_probability > 0.5;
      EXPECT_EQ(image_lost, blocked) << "throw " << t << " frame " << k;
      EXPECT_EQ(model_lost, blocked) << "throw " << t << " frame " << k;
      (blocked ? hidden : seen) += 1;
    }
  }
  EXPECT_GE(hidden, 6) << "the box hides a stretch of every throw";
  EXPECT_GE(seen, 12);
}

}  // namespace
}  // namespace throwcam

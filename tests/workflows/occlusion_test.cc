// Occlusion is exact: where a box hides frames of the flight from a camera, the analytic model
// and the image pipeline both lose exactly those frames, as an independent ray-box computation
// (slabs over the sphere's tangent cone, not Embree) says.
#include <gtest/gtest.h>

#include "imaging/sphere_projection.h"
#include "tests/workflows/ray_box.h"
#include "tests/workflows/test_studies.h"
#include "workflows/observe.h"
#include "workflows/plan.h"
#include "workflows/planning.h"

namespace throwcam {
namespace {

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

// No plan, whatever its strategy or camera count, places a camera whose view of a frame the
// model counts as seen is blocked by the plant.
TEST(Occlusion, NoPlanCountsABlockedViewAsSeen) {
  struct Box {
    Vec3 lo, hi;
  };
  // Posts either side of the flight, so that most places see some frames behind one.
  std::vector<Box> boxes;
  for (const double x : {-0.4, 0.4}) {
    for (const double y : {0.6, 1.4, 2.2}) {
      boxes.push_back({Vec3(x - 0.06, y - 0.06, -0.6), Vec3(x + 0.06, y + 0.06, 1.7)});
    }
  }
  std::ostringstream plant;
  plant << "plant:\n  boxes:\n";
  for (const Box& b : boxes) {
    const Vec3 c = 0.5 * (b.lo + b.hi), size = b.hi - b.lo;
    plant << "    - {center_m: [" << c.x() << ", " << c.y() << ", " << c.z() << "], size_m: ["
          << size.x() << ", " << size.y() << ", " << size.z() << "], color_rgb: [60, 60, 200]}\n";
  }
  std::string text = PaperSceneText(3);
  text = text.substr(0, text.find("plant_file:")) + plant.str();
  const Study study = LoadStudyFromString(text, "screens.yaml").study;
  const TrajectoryObjective objective = MakeTrajectoryObjective(study);
  const double r = study.object.radius_m;
  int seen = 0, hidden = 0;
  for (const Strategy strategy : {Strategy::kJoint, Strategy::kGreedy}) {
    for (const int cameras : {1, 2}) {
      PlanOptions options;
      options.cameras = cameras;
      options.strategy = strategy;
      options.global_evaluations = 60;
      options.local_evaluations = 30;
      options.starts = 2;
      options.validate_throws = 0;
      const PlanResult plan = PlanCameras(study, options);
      for (const PlannedCamera& p : plan.search.cameras) {
        const auto forecast = objective.Forecast({p.camera});
        for (size_t t = 0; t < forecast.size(); ++t) {
          for (size_t k = 0; k < forecast[t].size(); ++k) {
            const Vec3& x = objective.throws()[t].position_m[k];
            bool blocked = false;
            for (const Box& b : boxes) blocked |= ConeBlocked(b.lo, b.hi, p.position_m, x, r, 0.0);
            const bool counted = forecast[t][k].error_mm && forecast[t][k].lost_probability < 0.5;
            EXPECT_FALSE(counted && blocked)
                << ToString(strategy) << ", " << cameras << " camera(s): frame " << k
                << " of throw " << t << " is blocked from " << p.position_m.transpose();
            (blocked ? hidden : seen) += 1;
          }
        }
      }
    }
  }
  EXPECT_GT(seen, 100);
  std::cout << "[ info ] plans' frames: " << seen << " clear, " << hidden << " blocked\n";
}

}  // namespace
}  // namespace throwcam

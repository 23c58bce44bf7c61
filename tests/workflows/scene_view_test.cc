// The scene the 3-D page draws, against independent truths: OpenCV's projection for the
// frames' pixels and the frusta's corners, a slab test for what the plant hides, and the study
// and plan specs for the poses.
#include "workflows/scene_view.h"

#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>

#include "imaging/sphere_projection.h"
#include "tests/workflows/ray_box.h"
#include "tests/workflows/test_studies.h"

namespace throwcam {
namespace {

Vec2 OpenCvPixel(const SceneCameraView& c, const Vec3& x, const std::array<double, 8>& distortion) {
  const Mat3 cam_from_world = c.world_from_camera.transpose();
  cv::Mat R, rvec;
  cv::eigen2cv(cam_from_world, R);
  cv::Rodrigues(R, rvec);
  const Vec3 t = -cam_from_world * c.position_m;
  const cv::Mat tvec = (cv::Mat_<double>(3, 1) << t.x(), t.y(), t.z());
  const cv::Mat K = (cv::Mat_<double>(3, 3) << c.fx_px, 0, c.cx_px, 0, c.fy_px, c.cy_px, 0, 0, 1);
  const cv::Mat d(1, 8, CV_64F, const_cast<double*>(distortion.data()));
  std::vector<cv::Point3d> world = {{x.x(), x.y(), x.z()}};
  std::vector<cv::Point2d> px;
  cv::projectPoints(world, rvec, tvec, K, d, px);
  return Vec2(px[0].x, px[0].y);
}

CameraSpec Planned(const std::string& name, const Vec3& at, double yaw, double pitch) {
  CameraSpec s;
  s.name = name;
  s.position_m = at;
  s.yaw_deg = yaw;
  s.pitch_deg = pitch;
  return s;
}

TEST(SceneView, PosesPixelsAndFrustaAreOpenCvsAndTheSetsCountTheirCameras) {
  const Study study = PaperScene(6);
  SceneViewOptions options;
  options.plan = {Planned("P1", Vec3(0.3, -0.4, 0.1), -20.0, -5.0),
                  Planned("P2", Vec3(1.2, 1.4, 0.2), -80.0, -3.0)};
  options.images = false;
  const SceneView view = BuildSceneView(study, options);
  ASSERT_EQ(view.cameras.size(), study.cameras.size() + 2);
  EXPECT_EQ(view.frames_m.size(), static_cast<size_t>(study.capture.frames));
  EXPECT_EQ(view.throws_m.size(), 6u);
  ASSERT_TRUE(view.catch_point_m.has_value());
  EXPECT_NEAR(view.catch_point_m->y(), study.capture.catch_plane_y_m, 1e-9);

  const std::vector<Camera> cameras = study.MakeCameras();
  for (size_t c = 0; c < view.cameras.size(); ++c) {
    const SceneCameraView& v = view.cameras[c];
    const bool planned = c >= cameras.size();
    EXPECT_EQ(v.group, planned ? "plan" : "study");
    const Vec3 given = planned ? options.plan[c - cameras.size()].position_m
                               : study.cameras[c].position_m;
    EXPECT_LT((v.position_m - given).norm(), 1e-12) << v.name;
    if (planned) {
      EXPECT_NEAR(v.yaw_deg, *options.plan[c - cameras.size()].yaw_deg, 1e-9);
      EXPECT_NEAR(v.pitch_deg, *options.plan[c - cameras.size()].pitch_deg, 1e-9);
    }
    const auto& distortion = planned ? std::array<double, 8>{} : cameras[c].intrinsics.distortion;
    for (size_t k = 0; k < v.frames.size(); ++k) {
      if (!v.frames[k].pixel) continue;
      const Vec2 px = OpenCvPixel(v, view.frames_m[k], distortion);
      EXPECT_LT((*v.frames[k].pixel - px).norm(), 1e-9) << v.name << " frame " << k;
    }
    // The frustum's corner rays meet the sensor's corners (an ideal lens: the plan's).
    if (planned) {
      const std::array<Vec2, 4> corners = {
          Vec2(-0.5, -0.5), Vec2(v.width_px - 0.5, -0.5),
          Vec2(v.width_px - 0.5, v.height_px - 0.5), Vec2(-0.5, v.height_px - 0.5)};
      for (size_t i = 0; i < 4; ++i) {
        const Vec2 px = OpenCvPixel(v, v.position_m + 2.0 * v.corner_rays[i], distortion);
        EXPECT_LT((px - corners[i]).norm(), 1e-9) << v.name << " corner " << i;
        EXPECT_NEAR(v.corner_rays[i].norm(), 1.0, 1e-12);
      }
    }
  }

  ASSERT_EQ(view.sets.size(), 2u);
  for (const SceneSet& set : view.sets) {
    int lost = 0;
    for (size_t k = 0; k < set.frames.size(); ++k) {
      const SetFrameView& f = set.frames[k];
      lost += f.error_mm ? 0 : 1;
      for (const std::string& name : f.seen_by) {
        const auto it = std::find_if(view.cameras.begin(), view.cameras.end(),
                                     [&](const SceneCameraView& c) { return c.name == name; });
        ASSERT_NE(it, view.cameras.end());
        EXPECT_TRUE(it->frames[k].seen);
      }
      // One camera sees enough (by the ball's size); none does not.
      EXPECT_EQ(f.error_mm.has_value(), !f.seen_by.empty()) << set.name << " frame " << k;
    }
    EXPECT_EQ(set.lost_frames, lost);
  }
  EXPECT_EQ(view.sets[0].cameras.size(), study.cameras.size());
  EXPECT_EQ(view.sets[1].cameras, (std::vector<std::string>{"P1", "P2"}));

  size_t boxes = 0;
  for (const SceneSurface& s : view.surfaces) {
    EXPECT_FALSE(s.triangles.empty()) << s.name;
    if (s.kind != "box") continue;
    EXPECT_LT((s.center_m - study.plant.boxes[boxes].center_m).norm(), 1e-12);
    EXPECT_EQ(s.name, study.plant.boxes[boxes].name.empty() ? "box" : study.plant.boxes[boxes].name);
    ++boxes;
  }
  EXPECT_EQ(boxes, study.plant.boxes.size());
}

// A box between a camera and the middle of the flight: the frames it hides are those a slab
// test hides, and their line of sight names the box.
TEST(SceneView, TheFramesABoxHidesNameTheBox) {
  const Vec3 lo(0.35, 1.25, -0.3), hi(0.45, 1.85, 0.5);
  std::string text = PaperSceneText(3);
  text = text.substr(0, text.find("plant_file:")) +
         "plant:\n  boxes:\n    - {name: screen, center_m: [0.4, 1.55, 0.1], size_m: [0.1, 0.6, "
         "0.8]}\n";
  text.replace(text.find("cameras:"), std::string("cameras:").size(),
               "cameras:\n  - name: side\n    position_m: [2.5, 1.5, 0.25]\n"
               "    look_at_m: [0.0, 1.5, 0.1]");
  const Study study = LoadStudyFromString(text, "hidden.yaml").study;
  SceneViewOptions options;
  options.images = false;
  const SceneView view = BuildSceneView(study, options);
  const SceneCameraView& side = view.cameras.front();
  ASSERT_EQ(side.name, "side");
  int hidden = 0;
  for (size_t k = 0; k < side.frames.size(); ++k) {
    const Vec3& x = view.frames_m[k];
    const Vec3 d = x - side.position_m;
    const bool centre_blocked = SlabBlocks(lo, hi, side.position_m, d.normalized(), d.norm());
    if (centre_blocked) {
      EXPECT_TRUE(side.frames[k].hidden) << k;
      EXPECT_FALSE(side.frames[k].seen) << k;
      EXPECT_EQ(side.frames[k].hidden_by, "screen") << k;
      ++hidden;
    }
    if (!side.frames[k].hidden) {
      EXPECT_TRUE(side.frames[k].hidden_by.empty()) << k;
    }
  }
  EXPECT_GE(hidden, 4);
}

// A plant of more triangles than the page draws: the largest surfaces become their bounding
// boxes until the rest fits, the others are drawn as they are.
TEST(SceneView, APlantTooLargeForThePageIsDrawnWithBoundingBoxes) {
  const Study study = PaperScene(2);
  SceneViewOptions options;
  options.images = false;
  const SceneView full = BuildSceneView(study, options);
  size_t total = 0;
  for (const SceneSurface& s : full.surfaces) {
    EXPECT_FALSE(s.simplified);
    EXPECT_EQ(s.triangles.size() / 3, s.source_triangles);
    total += s.source_triangles;
  }
  options.max_triangles = total / 2;
  const SceneView simple = BuildSceneView(study, options);
  size_t drawn = 0, boxes = 0;
  for (size_t i = 0; i < simple.surfaces.size(); ++i) {
    const SceneSurface& s = simple.surfaces[i];
    drawn += s.triangles.size() / 3;
    if (!s.simplified) {
      EXPECT_EQ(s.triangles, full.surfaces[i].triangles);
      continue;
    }
    ++boxes;
    EXPECT_EQ(s.triangles.size(), 36u);
    // The box holds every vertex of the surface.
    for (size_t v = 0; v + 2 < full.surfaces[i].xyz.size(); v += 3) {
      for (int c = 0; c < 3; ++c) {
        EXPECT_GE(full.surfaces[i].xyz[v + c], s.xyz[static_cast<size_t>(c)]);
        EXPECT_LE(full.surfaces[i].xyz[v + c], s.xyz[21 + static_cast<size_t>(c)]);
      }
    }
  }
  EXPECT_GE(boxes, 1u);
  EXPECT_LE(drawn, options.max_triangles);
}

TEST(SceneView, AnImageFrameTheFlightDoesNotHaveIsRefused) {
  const Study study = PaperScene(2);
  SceneViewOptions options;
  options.images = false;
  options.image_frame = 17;
  EXPECT_THROW(BuildSceneView(study, options), InputError);
}

}  // namespace
}  // namespace throwcam

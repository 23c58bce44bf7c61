// The scene of a study as the 3-D page shows it (app/view.cc writes it as view.html): the
// plant's meshes, the nominal flight and the spread of the study's throws, the catch plane,
// each camera's pose and frustum, and per frame what each camera and each camera set sees and
// the error the analytic model predicts for it. Plain data; no JSON, no HTML.
#pragma once

#include <array>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/types.h"
#include "imaging/error_budget.h"
#include "studies/study.h"
#include "workflows/progress.h"

namespace throwcam {

// One of several alternative camera networks (throwcam network's placed front points): drawn
// in the plan's colour, one at a time, each its own camera set. Its cameras' names are unique
// across the page and name their rig overrides in the study.
struct SceneNetwork {
  std::string name;  // the set's name, e.g. "target: 1070 EUR"
  std::vector<CameraSpec> cameras;
};

struct SceneViewOptions {
  std::vector<CameraSpec> plan;  // a plan's cameras (studies/plan_file.h), beside the study's
  std::vector<SceneNetwork> networks;  // after the plan's, each its own set
  int image_frame = -1;          // the frame each camera renders (-1: the middle one)
  int cloud_throws = 100;        // of the study's throws, drawn as the spread (at most)
  int curve_oversample = 8;      // points of the nominal curve per frame interval
  // The page draws at most this many of the plant's triangles: beyond it the largest meshes
  // are drawn as their bounding boxes (a CAD cell of millions of triangles stays a page of a
  // few megabytes).
  size_t max_triangles = 200000;
  bool images = true;            // render each camera's image of image_frame
  // Of `networks`, only the first this many render theirs (the study's and plan's always do).
  size_t image_networks = static_cast<size_t>(-1);
  ProgressFn progress;
};

struct SceneSurface {
  std::string name;
  std::string kind;  // floor, walls, box, generated, keep-out, cylinder, mesh
  std::array<int, 3> rgb = {128, 128, 128};
  std::vector<float> xyz;                 // the world's triangles (Embree's copy)
  std::vector<std::uint32_t> triangles;
  Vec3 center_m = Vec3::Zero();           // of a box or cylinder as the study gives it
  size_t source_triangles = 0;            // in the world; more than drawn when simplified
  bool simplified = false;                // drawn as its bounding box (max_triangles)
};

// How one camera sees the ball at one frame of the nominal flight, as the analytic model says.
struct CameraFrameView {
  std::string visibility;      // in image, partly in image, outside image, behind camera, ...
  bool seen = false;           // the model expects the detector to measure it
  bool hidden = false;         // the plant hides the ball or part of its outline
  std::string hidden_by;       // the surface on the line of sight, when hidden
  double detect_probability = 0.0;
  std::optional<double> error_mm;  // this camera alone (size-based), when seen
  std::optional<Vec2> pixel;       // the ball's centre on the sensor, when in front
  double radius_px = 0.0;
};

struct SceneCameraView {
  std::string name;
  std::string group;  // "study" or "plan"
  std::string network;  // the SceneNetwork it belongs to (group "plan"); empty: none
  Vec3 position_m = Vec3::Zero();
  Mat3 world_from_camera = Mat3::Identity();  // columns: the camera's x (right), y (down), z
  double yaw_deg = 0.0;
  double pitch_deg = 0.0;
  double roll_deg = 0.0;
  int width_px = 0;
  int height_px = 0;
  double fx_px = 0.0, fy_px = 0.0, cx_px = 0.0, cy_px = 0.0;
  std::array<Vec3, 4> corner_rays;  // unit, world frame: the sensor's corners, clockwise from
                                    // the top left
  std::vector<CameraFrameView> frames;
  cv::Mat image;  // BGR: image_frame of the nominal flight, rendered (empty without images)
  // Under a real rig (the study's rig is not ideal): this camera's error budget alone over the
  // nominal flight's frames (error_mm is then its error under the rig too).
  std::optional<ErrorBreakdown> budget;
};

// What a camera set (the study's cameras, the plan's) makes of each frame.
struct SetFrameView {
  std::vector<std::string> seen_by;  // the cameras that measure it
  std::optional<double> error_mm;    // E|e| of the fused reconstruction; empty: not observable
  double lost_probability = 1.0;
  // A part that is not a sphere: its pose's orientation error (deg, sqrt of the covariance's
  // trace about the observable axes); error_mm is then sqrt of its position's trace.
  std::optional<double> orientation_deg;
};

// A part that is not a sphere (object.shape): its surface in its body frame, as triangles with
// their colours (a cylinder's faceted), and its orientation at each frame of the nominal flight.
struct ScenePart {
  std::string kind;  // cylinder, box, mesh
  std::vector<float> xyz;                 // body frame, metres
  std::vector<std::uint32_t> triangles;
  std::vector<std::array<int, 3>> triangle_rgb;  // one per triangle
  std::vector<Quat> orientations;         // body to world, at each frame
  bool roll_unobservable = false;         // a cylinder's roll about its axis
};

struct SceneSet {
  std::string name;  // "study", "plan"
  std::vector<std::string> cameras;
  std::vector<SetFrameView> frames;
  double total_error_mm = 0.0;  // over the frames it reconstructs
  int lost_frames = 0;
  std::optional<ErrorBreakdown> budget;  // under a real rig: the set's error budget
};

// One of the study's network lanes (network.lanes), its nominal flight in the plant's frame.
struct SceneLane {
  std::string name;
  std::array<int, 3> rgb = {0, 0, 0};
  std::vector<Vec3> curve_m;
};
struct SceneView {
  std::string study;
  double ball_radius_m = 0.0;
  std::array<int, 3> ball_rgb = {0, 0, 0};
  std::vector<SceneSurface> surfaces;
  std::vector<double> frame_t_s;
  std::vector<Vec3> frames_m;    // the nominal flight at each frame
  std::vector<Vec3> curve_m;     // the nominal flight, oversampled
  std::vector<std::vector<Vec3>> throws_m;  // the study's throws at each frame
  double catch_plane_y_m = 0.0;
  std::optional<Vec3> catch_point_m;  // where the nominal flight crosses the catch plane
  std::vector<SceneCameraView> cameras;
  std::vector<SceneSet> sets;
  std::vector<SceneLane> lanes;  // a network study's lanes (empty: none)
  int image_frame = 0;
  std::optional<ScenePart> part;  // the thrown part, when it is not a sphere
};

// InputError (at the options' source) for an image frame that the flight does not have. A
// part's study (object.shape): the part's rigid-body flight drawn at each frame with its
// orientation, who sees it whole, and the pose error its images' information gives (a camera
// alone, and each set's cameras that see it, fused); networks are the ball's only.
SceneView BuildSceneView(const Study& study, const SceneViewOptions& options);

}  // namespace throwcam

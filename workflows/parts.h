// A study's part that is not a sphere (object.shape): its flight as a rigid body, what the
// cameras see of it, and the check of its pose model against the image pipeline.
//
// The check flies the study's throws, and at every frame two or more cameras see the part
// whole and unhidden (a held-out pose: no pose of it was used to tune anything) it renders each
// camera's frame with the study's sensor noise over its view of the plant, tracks the part
// (the first frame from its silhouettes alone, each next from the last two poses' motion),
// and compares the fitted pose's error, over independent noise draws, with the images' Fisher
// information at the true pose. A cylinder's roll about its axis is reported unobservable and
// neither fitted nor scored.
#pragma once

#include <optional>
#include <vector>

#include "dynamics/rigid_body.h"
#include "imaging/part_image.h"
#include "imaging/part_pose.h"
#include "imaging/renderer.h"
#include "planner/part_objective.h"
#include "planner/pose_search.h"
#include "studies/observed_track_file.h"
#include "studies/study.h"
#include "workflows/progress.h"

namespace throwcam {

struct StudyPart {
  RigidBodyModel model;     // its mass properties, gravity, drag on the area it shows the air
  AttitudeLaunch attitude;  // its launch attitude and spin, with their jitter
  PartGeometry geometry;    // for the cameras
  PartLook look;
};

// The study's part.
StudyPart PartOfStudy(const Study& study);
// The launch attitude and spin, with their jitter, of the study's part (every shape).
AttitudeLaunch PartAttitude(const Study& study);
// The rigid body's mass properties and air of the study's part (every shape, meshes too).
RigidBodyModel PartFlightModel(const Study& study);
// The study's nominal launch (no jitter) of its part, as the rigid body's state.
RigidBodyState NominalPartLaunch(const Study& study, const StudyPart& part);
// A frame's exposure as the study's camera takes it (imaging.render: its exposure and blur
// samples) of a part moving at `velocity_m_s` and turning at `angular_velocity_rad_s` (world
// axes); of a state, its own motion.
PartExposure ExposureOf(const RenderOptions& render, const Vec3& velocity_m_s,
                        const Vec3& angular_velocity_rad_s);
PartExposure ExposureOf(const RenderOptions& render, const RigidBodyState& state);
// Throw i of the study, flown as the rigid body: its frames at k / fps until the catch plane.
RigidTrajectory FlyPart(const Study& study, const RigidBodyModel& model,
                        const AttitudeLaunch& attitude, int throw_index);

struct PartCheckOptions {
  int first_throw = 0;
  int throws = 4;  // at most the study's
  int draws = 4;   // independent noise draws (tracks) of each throw
  int threads = 2;
  ProgressFn progress;
};

struct PartPoseCheck {
  int throw_index = 0;
  int frame = 0;
  Vec3 position_m = Vec3::Zero();
  int cameras = 0;  // that see it whole and unhidden
  double predicted_position_mm = 0.0;  // sqrt of the covariance's trace
  double measured_position_mm = 0.0;   // RMS over the draws
  double predicted_orientation_deg = 0.0;  // about the observable axes
  double measured_orientation_deg = 0.0;
  int cold_starts = 0;  // draws whose track (re)started from the silhouettes here
  double PositionRatio() const { return measured_position_mm / predicted_position_mm; }
  double OrientationRatio() const { return measured_orientation_deg / predicted_orientation_deg; }
};

// One track's catch pose from the online estimator, against the true crossing.
struct PartCatchCheck {
  int throw_index = 0;
  int draw = 0;
  int frames = 0;          // measurements it had by the decision frame
  double x_error_mm = 0.0;  // where it crosses the plane
  double z_error_mm = 0.0;
  double orientation_error_deg = 0.0;  // about the observable axes
  double nees = 0.0;
};

struct PartCheck {
  Study checked;
  std::vector<PartCatchCheck> catches;
  std::vector<PartPoseCheck> poses;
  bool roll_unobservable = false;  // a cylinder: its roll is neither fitted nor scored
  double position_ratio_median = 0.0;
  double position_ratio_min = 0.0;
  double position_ratio_max = 0.0;
  double orientation_ratio_median = 0.0;
  double orientation_ratio_min = 0.0;
  double orientation_ratio_max = 0.0;
  // Normalised estimation error squared per fit, mean over every fit: 3 for the position, the
  // observable turns' count for the orientation, when the model is right.
  double position_nees = 0.0;
  double orientation_nees = 0.0;
  int fits = 0;
  int cold_starts = 0;
  // The online estimator (prediction/part_filter.h) on each track's fits up to
  // planner.decision_frame: its catch pose at the plane against the true crossing.
  int decision_frame = 0;
  int catch_estimates = 0;      // tracks that gave one
  int catch_nees_within = 0;    // with the NEES in its chi-square 95 % bounds
  double catch_nees_mean = 0.0;
  int catch_dof = 0;            // 2 (where it crosses the plane) + the observable turns
  double measured_catch_position_mm = 0.0;     // RMS
  double predicted_catch_position_mm = 0.0;    // RMS of the filter's sqrt trace
  double measured_catch_orientation_deg = 0.0;  // RMS, about the observable axes
  double predicted_catch_orientation_deg = 0.0;
  // Both at the gripper's exchange rate (part_objective.h): the planner's figure, measured.
  double measured_catch_weighted_mm = 0.0;
  double predicted_catch_weighted_mm = 0.0;
};

PartCheck CheckPartModel(const Study& study, const PartCheckOptions& options);

// Throws first .. first + count - 1 of the study, flown as the part: each frame's pose, and the
// catch plane's crossing.
std::vector<PartFlight> PartFlights(const Study& study, const StudyPart& part, int first, int count);
// The catch-pose objective over the study's first `throws` throws, at planner.decision_frame,
// weighed by the study's gripper (its defaults without one), against the plant's floor colour.
PartCatchObjective MakePartObjective(const Study& study, const StudyPart& part, int throws);

struct PartPlanOptions {
  int cameras = 3;
  int objective_throws = 2;  // throws the objective averages over
  int global_evaluations = 150;
  int local_evaluations = 150;
  int validate_throws = 4;   // fresh throws through the image pipeline
  int draws = 4;             // noise draws of each
  bool compare_sphere_plan = true;  // plan as for a ball of the part's volume, and judge it too
  int threads = 2;
  ProgressFn progress;
};

// One plan's figures: the model's catch pose at the decision frame (RMS over the objective's
// flights), and its validation through the image pipeline.
struct PartPlanFigures {
  std::vector<CameraSpec> cameras;
  double predicted_weighted_mm = 0.0;
  double predicted_position_mm = 0.0;
  std::vector<double> predicted_orientation_deg;  // about each observable body axis at the catch
  double lost_frames = 0.0;  // per flight, before the decision frame (model)
  PartCheck validation;
  int validation_lost_frames = 0;  // frames before the decision no fit came from (pipeline)
};

struct PartPlanResult {
  PoseSearchSummary search;
  PartPlanFigures plan;
  std::optional<PartPlanFigures> sphere_plan;  // the sphere objective's plan for the same part
  double sphere_radius_m = 0.0;                // of the ball it planned for
  double wall_s = 0.0;
};

// InputError at the planner section when no feasible placement is found.
PartPlanResult PlanPart(const Study& study, const PartPlanOptions& options);

// A camera set for a part checked through the image pipeline and the estimator on fresh throws
// (options.validate_throws from `first_throw`, options.draws each): the check, and the frames
// before planner.decision_frame it had no pose for (no fit in some draw).
struct PartValidation {
  PartCheck check;
  int lost_frames = 0;
};
PartValidation ValidatePartCameras(const Study& study, const std::vector<CameraSpec>& cameras,
                                   int first_throw, const PartPlanOptions& options);

// The online estimator on a part's observed poses (`throwcam predict` on a part's study): the
// throw's state through the rigid body's flight, its catch pose at the plane with its
// covariance, and the frames after the last observed one.
struct PartPosePrediction {
  int observed = 0;                // poses taken
  double position_sigma_m = 0.0;   // as taken (the file's, or the default)
  double orientation_sigma_deg = 0.0;
  bool catches = false;            // the flight reaches the catch plane
  double catch_t_s = 0.0;          // on the file's clock
  RigidBodyState catch_state;
  Vec2 catch_sigma_m = Vec2::Zero();          // where it crosses: x, z
  std::vector<Vec3> catch_axes;               // observable body axes at the catch (world)
  std::vector<double> catch_axis_sigma_deg;   // about each
  std::vector<long long> frames;              // after the last observed, to capture.frames
  std::vector<double> t_s;
  std::vector<RigidBodyState> states;
  double latency_ms = 0.0;
};
// Unknown sigmas are taken as 0.1 mm and 0.1 degree a frame.
PartPosePrediction PredictPartPoses(const Study& study, const ObservedPosesFile& observed);

}  // namespace throwcam

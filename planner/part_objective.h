// The planner's objective for a part that is not a sphere: the error of its catch pose,
// predicted after the decision frame and weighed by the gripper's tolerances.
//
// Each frame up to the decision frame that two or more cameras see the part whole in gives the
// images' Fisher information about its pose (imaging/part_pose.h), drawn over a plain
// background of the plant's typical colour. The frames are fused through the flight's motion,
// linearised: the centre moves as p0 + v0 t + g t^2 / 2 and the orientation turns as
// theta0 + w t (a small turn about world axes), so that the information about (p0, v0, theta0,
// w) is the frames' summed, and the catch pose at the crossing time t_c is predicted with its
// covariance. The figure minimised is the catch pose's error in millimetres at the gripper's
// exchange rate: sqrt(tr S_p + tol_p^2 sum_i s_i^2 / tol_i^2) over the part's observable body
// axes i at the catch (a cylinder's roll is not one), mean over the flights; a flight that
// leaves the pose undetermined costs the lost-frame penalty, and each frame before the decision
// that fewer than two cameras see whole its share of it.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "dynamics/trajectory.h"
#include "imaging/part_image.h"
#include "imaging/part_pose.h"
#include "planner/gripper.h"
#include "planner/objective.h"

namespace throwcam {

struct PartFlight {
  std::vector<double> t_s;       // frame times
  std::vector<PartPose> poses;   // at each frame
  // Each frame's motion over its exposure (imaging/part_pose.h); empty: still frames.
  std::vector<PartExposure> exposures;
  double catch_t_s = 0.0;
  PartPose catch_pose;
  Trajectory centre;             // the centre's path (for the placement constraints)
};

struct CatchPoseForecast {
  bool determined = false;
  int frames_seen = 0;               // of those up to the decision frame
  Mat3 position_covariance_m2 = Mat3::Zero();
  Mat3 rotation_covariance_rad2 = Mat3::Zero();  // world axes
  std::vector<Vec3> observable_axes;  // the part's body axes at the catch it can be turned about
  std::vector<double> orientation_sigma_rad;  // about each of them
  double position_mm = 0.0;           // sqrt of the trace
  double weighted_mm = 0.0;           // the figure the planner minimises
};

class PartCatchObjective : public Objective {
 public:
  // `background_bgr` is the plain colour the part is seen against; `noise_sigma_dn` each
  // camera's sensor noise.
  PartCatchObjective(PartGeometry part, PartLook look, std::vector<PartFlight> flights,
                     int decision_frame, GripperSpec gripper, cv::Scalar background_bgr,
                     double noise_sigma_dn, double lost_penalty_mm);

  ObjectiveValue Evaluate(const std::vector<Camera>& cameras) const override;
  ErrorBreakdown Breakdown(const std::vector<Camera>& cameras) const override;
  const std::vector<Trajectory>& throws() const override { return centres_; }
  int frames() const override { return frames_; }

  CatchPoseForecast Forecast(const std::vector<Camera>& cameras, size_t flight) const;
  const std::vector<PartFlight>& flights() const { return flights_; }

 private:
  PartGeometry part_;
  PartLook look_;
  std::vector<PartFlight> flights_;
  std::vector<Trajectory> centres_;
  int decision_frame_;
  int frames_ = 0;
  GripperSpec gripper_;
  cv::Scalar background_bgr_;
  double noise_sigma_dn_;
  double lost_penalty_mm_;
};

}  // namespace throwcam

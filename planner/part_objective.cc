#include "planner/part_objective.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>

#include "core/check.h"
#include "imaging/part_pose.h"

namespace throwcam {
namespace {

using Mat12 = Eigen::Matrix<double, 12, 12>;
using Mat6x12 = Eigen::Matrix<double, 6, 12>;
using Mat6 = Eigen::Matrix<double, 6, 6>;

// The pose at time t of the linearised motion: position and turn from (p0, v0, theta0, w).
Mat6x12 MotionRow(double t) {
  Mat6x12 h = Mat6x12::Zero();
  h.block<3, 3>(0, 0) = Mat3::Identity();
  h.block<3, 3>(0, 3) = t * Mat3::Identity();
  h.block<3, 3>(3, 6) = Mat3::Identity();
  h.block<3, 3>(3, 9) = t * Mat3::Identity();
  return h;
}

// A frame's information in world axes: its parameters are the position and turns about its
// observable axes B (theta_obs = B^T theta_world).
Mat6 WorldInformation(const PartPoseUncertainty& u) {
  const Eigen::Index k = static_cast<Eigen::Index>(u.axes.size());
  Eigen::Matrix<double, 6, Eigen::Dynamic> t = Eigen::Matrix<double, 6, Eigen::Dynamic>::Zero(6, 3 + k);
  t.block<3, 3>(0, 0) = Mat3::Identity();
  for (Eigen::Index i = 0; i < k; ++i) t.block<3, 1>(3, 3 + i) = u.axes[static_cast<size_t>(i)];
  return t * u.information * t.transpose();
}

}  // namespace

PartCatchObjective::PartCatchObjective(PartGeometry part, PartLook look,
                                       std::vector<PartFlight> flights, int decision_frame,
                                       GripperSpec gripper, cv::Scalar background_bgr,
                                       double noise_sigma_dn, double lost_penalty_mm)
    : part_(part),
      look_(std::move(look)),
      flights_(std::move(flights)),
      decision_frame_(decision_frame),
      gripper_(gripper),
      background_bgr_(background_bgr),
      noise_sigma_dn_(noise_sigma_dn),
      lost_penalty_mm_(lost_penalty_mm) {
  THROWCAM_CHECK(!flights_.empty() && decision_frame_ >= 1, "flights =", flights_.size(),
                 "decision_frame =", decision_frame_);
  for (const PartFlight& f : flights_) {
    centres_.push_back(f.centre);
    frames_ = std::max(frames_, static_cast<int>(f.poses.size()));
  }
}

CatchPoseForecast PartCatchObjective::Forecast(const std::vector<Camera>& cameras,
                                               size_t flight) const {
  const PartFlight& f = flights_.at(flight);
  std::vector<cv::Mat> backgrounds;
  for (const Camera& c : cameras) {
    backgrounds.emplace_back(c.intrinsics.height_px, c.intrinsics.width_px, CV_8UC3, background_bgr_);
  }
  // A weak prior (1 m, 10 m/s, 10 rad, 100 rad/s) keeps a barely seen flight's information
  // invertible; its share of any determined catch is negligible.
  Mat12 information = Mat12::Zero();
  for (int i = 0; i < 3; ++i) {
    information(i, i) = 1.0;
    information(3 + i, 3 + i) = 1e-2;
    information(6 + i, 6 + i) = 1e-2;
    information(9 + i, 9 + i) = 1e-4;
  }
  CatchPoseForecast out;
  const int frames = std::min(decision_frame_, static_cast<int>(f.poses.size()));
  for (int k = 0; k < frames; ++k) {
    const PartPose& pose = f.poses[static_cast<size_t>(k)];
    std::vector<PartView> views;
    for (size_t c = 0; c < cameras.size(); ++c) {
      const Intrinsics& in = cameras[c].intrinsics;
      const cv::Rect b = PartPixelBounds(cameras[c], part_, pose);
      if (b.area() == 0 || (b & cv::Rect(0, 0, in.width_px, in.height_px)) != b) continue;
      views.push_back({&cameras[c], &backgrounds[c], nullptr, noise_sigma_dn_,
                       f.exposures.empty() ? PartExposure{} : f.exposures[static_cast<size_t>(k)]});
    }
    if (views.size() < 2) continue;
    const PartPoseUncertainty u = PartPoseInformation(views, part_, look_, pose);
    if (u.covariance.size() == 0) continue;
    ++out.frames_seen;
    const Mat6x12 h = MotionRow(f.t_s[static_cast<size_t>(k)] - f.t_s.front());
    information += h.transpose() * WorldInformation(u) * h;
  }
  const Mat6x12 hc = MotionRow(f.catch_t_s - f.t_s.front());
  const Mat6 catch_cov = hc * information.ldlt().solve(hc.transpose());
  out.position_covariance_m2 = catch_cov.topLeftCorner<3, 3>();
  out.rotation_covariance_rad2 = catch_cov.bottomRightCorner<3, 3>();
  out.position_mm = 1e3 * std::sqrt(out.position_covariance_m2.trace());
  // The orientation about the part's body axes at the catch, those the images can see.
  const Mat3 r = f.catch_pose.orientation.normalized().toRotationMatrix();
  double weighted = out.position_covariance_m2.trace();
  const double tol_p = gripper_.position_tolerance_m;
  for (int i = 0; i < 3; ++i) {
    if (part_.kind == PartKind::kCylinder && i == 2) continue;  // its roll
    const Vec3 axis = r.col(i);
    const double s2 = axis.dot(out.rotation_covariance_rad2 * axis);
    out.observable_axes.push_back(axis);
    out.orientation_sigma_rad.push_back(std::sqrt(s2));
    const double tol = DegToRad(gripper_.orientation_tolerance_deg[i]);
    weighted += tol_p * tol_p * s2 / (tol * tol);
  }
  out.weighted_mm = 1e3 * std::sqrt(weighted);
  out.determined = out.frames_seen >= 2;
  return out;
}

ObjectiveValue PartCatchObjective::Evaluate(const std::vector<Camera>& cameras) const {
  ObjectiveValue v;
  for (size_t i = 0; i < flights_.size(); ++i) {
    const CatchPoseForecast f = Forecast(cameras, i);
    const int frames = std::min(decision_frame_, static_cast<int>(flights_[i].poses.size()));
    const int lost = frames - f.frames_seen;
    v.lost_frames += lost;
    // Each frame lost before the decision costs its share of the penalty: a plan sees them all.
    v.total_mm += (f.determined ? f.weighted_mm : lost_penalty_mm_) +
                  lost_penalty_mm_ * lost / std::max(1, frames);
  }
  v.total_mm /= static_cast<double>(flights_.size());
  v.lost_frames /= static_cast<double>(flights_.size());
  v.sub_mm = {v.total_mm, 0, 0, 0};
  return v;
}

ErrorBreakdown PartCatchObjective::Breakdown(const std::vector<Camera>& /*cameras*/) const {
  return {};  // an exact rig: no budget to break down
}

}  // namespace throwcam

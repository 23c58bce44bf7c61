// The online estimator of a part that is not a sphere: its rigid body's state (position,
// velocity, orientation, angular velocity: SE(3) and its rates) from the frames' fitted poses
// (imaging/part_pose.h) with the fits' covariances, through the rigid body's own flight (CVODE,
// drag on its projected area).
//
// After each frame it is the maximum a-posteriori state of the throw so far: the state at the
// first frame that, flown, best explains every pose measured since (Gauss-Newton with
// Levenberg's damping over a twelve-entry error state, the flight's Jacobians by central
// differences), under a weak prior. An extended Kalman filter linearises once per frame about a
// state the first frames barely know; a part's spin about its axis shows only in how its axis
// curves over several frames, and a filter that linearised it from two would carry that first
// guess's error as certainty. The batch is re-solved from the last solution, so each frame costs
// a few iterations.
//
// The error state: position, velocity, a small turn about world axes (the orientation is
// q = exp(turn) q_ref) and the angular velocity in world axes (a turn of the body alone leaves
// it: a symmetric part's roll, which nothing sees, changes nothing else). A fit reports its
// orientation about the axes the images see (a cylinder's roll is not one): the estimator takes
// only those turns, and what nothing measured keeps its prior.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <vector>

#include "dynamics/rigid_body.h"

namespace throwcam {

// One frame's pose measurement: position, orientation and the fit's covariance over the
// position and the turns about `axes` (world, 2 or 3).
struct PartPoseMeasurement {
  double t_s = 0.0;
  Vec3 position_m = Vec3::Zero();
  Quat orientation = Quat::Identity();
  std::vector<Vec3> axes;
  Eigen::MatrixXd covariance;  // (3 + axes) x (3 + axes)
};

struct PartFilterOptions {
  // The weak prior, 1 sigma: the velocity about the launch's, the angular velocity about none
  // and the orientation about the first fit's.
  double velocity_sigma_m_s = 2.0;
  double angular_velocity_sigma_rad_s = 100.0;
  double turn_sigma_rad = kPi;
  int max_iterations = 30;
};

struct PartCatchEstimate {
  double t_s = 0.0;            // the crossing time
  RigidBodyState state;        // at the crossing
  Eigen::Matrix<double, 6, 6> covariance;  // position, turn (world) at the crossing
};

class PartFilter {
 public:
  // Frames at k / fps: measurements must fall on them.
  PartFilter(RigidBodyModel model, double catch_plane_y_m, double fps,
             PartFilterOptions options = {});

  // Adds a frame's measurement (in time order); the throw's state is re-solved when next asked
  // for. The launch's velocity is the prior's.
  void Update(const PartPoseMeasurement& z, const Vec3& launch_velocity_m_s);
  bool started() const { return !measurements_.empty(); }
  // The last measurement's orientation (precondition: started()).
  const Quat& last_orientation() const { return measurements_.back().orientation; }
  int measurements() const { return static_cast<int>(measurements_.size()); }
  // The state at the last measurement, and the first measurement's state's covariance (the
  // error state's, 12 x 12). Precondition: started().
  const RigidBodyState& state() const;
  const Eigen::Matrix<double, 12, 12>& initial_covariance() const;
  double cost() const;  // the whitened residuals' sum of squares
  // The state flown to the catch plane with its covariance; empty when it does not get there.
  std::optional<PartCatchEstimate> PredictCatch() const;

 private:
  using Vec12 = Eigen::Matrix<double, 12, 1>;
  // The states at each measurement's frame, flown from `start` (at the first's).
  std::vector<RigidBodyState> FlyToMeasurements(const RigidBodyState& start) const;
  Eigen::VectorXd Residuals(const RigidBodyState& start) const;
  void Solve() const;
  static RigidBodyState Perturbed(const RigidBodyState& s, const Vec12& d);

  RigidBodyModel model_;
  double catch_plane_y_m_;
  double fps_;
  PartFilterOptions options_;
  std::vector<PartPoseMeasurement> measurements_;
  std::vector<Eigen::MatrixXd> whitening_;  // L^-1 of each measurement's covariance
  Vec3 prior_velocity_m_s_ = Vec3::Zero();
  RigidBodyState reference_;  // the prior's centre, at the first measurement
  // The solution, re-solved when a measurement came since.
  mutable bool solved_ = false;
  mutable bool spin_searched_ = false;
  mutable RigidBodyState start_;  // at the first measurement
  mutable RigidBodyState state_;  // at the last
  mutable Eigen::Matrix<double, 12, 12> covariance_;
  mutable double cost_ = 0.0;
  mutable std::unique_ptr<RigidBodyIntegrator> integrator_;
};

}  // namespace throwcam

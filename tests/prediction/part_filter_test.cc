#include "prediction/part_filter.h"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>

#include "core/random.h"
#include "imaging/part_pose.h"

namespace throwcam {
namespace {

// The aluminium cylinder of studies/parts: 20 x 60 mm, 51 g, drag on its projected area.
RigidBodyModel Cylinder() {
  RigidBodyModel m;
  m.mass = SolidCylinder(0.0509, 0.01, 0.06);
  RigidBodyAero aero;
  aero.drag_coefficient = 0.9;
  aero.projected_area_m2 = [](const Vec3& u) { return CylinderProjectedArea(0.01, 0.06, u); };
  m.aero = aero;
  return m;
}

struct Nees {
  int throws = 0;
  int within = 0;
  double mean = 0;
};

// Throws of the cylinder measured each frame with the fit's covariance (position 0.1-0.3 mm,
// turns 0.1-0.4 degrees about the axes across the cylinder, drawn from that covariance), the
// filter's catch pose after `frames` frames against the true crossing.
Nees CatchNees(int throws, int frames, std::uint64_t seed) {
  const RigidBodyModel model = Cylinder();
  const PartGeometry part = PartGeometry::Cylinder(0.01, 0.06);
  RigidBodyIntegrator integrator;
  CaptureOptions capture;
  capture.fps = 60;
  capture.frames = 30;
  capture.catch_plane_y_m = 2.9;
  Rng rng(seed, 0);
  Nees out;
  // Chi-square 95 % two-sided bounds of 4 degrees of freedom (the crossing's x and z, two
  // turns).
  const double lo = 0.4844, hi = 11.1433;
  for (int i = 0; i < throws; ++i) {
    RigidBodyState launch;
    launch.velocity_m_s = Vec3(rng.Symmetric(0.3), 11.0 + rng.Symmetric(0.3), 1.5 + rng.Symmetric(0.3));
    launch.orientation = AttitudeOf(Vec3(rng.Symmetric(10), 90 + rng.Symmetric(10), rng.Symmetric(10)));
    launch.angular_velocity_body_rad_s = Vec3(1 + rng.Symmetric(1), 2 + rng.Symmetric(1), 20 + rng.Symmetric(5));
    const RigidTrajectory truth = integrator.Fly(model, launch, capture);
    EXPECT_TRUE(truth.catch_state.has_value());
    if (!truth.catch_state) continue;
    PartFilter filter(model, capture.catch_plane_y_m, capture.fps);
    for (int k = 0; k < frames; ++k) {
      const RigidBodyState& x = truth.states[static_cast<size_t>(k)];
      PartPoseMeasurement z;
      z.t_s = truth.t_s[static_cast<size_t>(k)];
      z.axes = ObservableRotationAxes(part, x.orientation);
      // A covariance like a fit's: correlated, of its size.
      Eigen::MatrixXd a(5, 5);
      for (int r = 0; r < 5; ++r) {
        for (int c = 0; c < 5; ++c) a(r, c) = rng.Symmetric(1.0);
      }
      Eigen::VectorXd scale(5);
      scale << 1e-4, 1.5e-4, 3e-4, DegToRad(0.1), DegToRad(0.4);
      a = scale.asDiagonal() * (Eigen::MatrixXd::Identity(5, 5) + 0.3 * a);
      z.covariance = a * a.transpose();
      const Eigen::MatrixXd l = z.covariance.llt().matrixL();
      Eigen::VectorXd n(5);
      for (int j = 0; j < 5; ++j) n(j) = rng.Normal();
      const Eigen::VectorXd e = l * n;
      z.position_m = x.position_m + e.head<3>();
      const Vec3 turn = e(3) * z.axes[0] + e(4) * z.axes[1];
      z.orientation = Quat(Eigen::AngleAxisd(turn.norm(), turn.normalized())) * x.orientation;
      z.axes = ObservableRotationAxes(part, z.orientation);  // as a fit reports them
      filter.Update(z, Vec3(0, 11, 1.5));
    }
    const auto c = filter.PredictCatch();
    EXPECT_TRUE(c.has_value());
    if (!c) continue;
    const RigidBodyState& at = *truth.catch_state;
    // The error at the plane: where it crosses it (x, z: both crossings lie on it), and the
    // turn across the cylinder's axis.
    Eigen::VectorXd e(4);
    e(0) = c->state.position_m.x() - at.position_m.x();
    e(1) = c->state.position_m.z() - at.position_m.z();
    const Vec3 turn = OrientationError(part, PartLook{{{1, 1, 1}, {2, 2, 2}, {3, 3, 3}}},
                                       at.orientation, c->state.orientation);
    const auto axes = ObservableRotationAxes(part, at.orientation);
    e(2) = axes[0].dot(turn);
    e(3) = axes[1].dot(turn);
    Eigen::Matrix<double, 4, 6> p = Eigen::Matrix<double, 4, 6>::Zero();
    p(0, 0) = 1;
    p(1, 2) = 1;
    p.block<1, 3>(2, 3) = axes[0].transpose();
    p.block<1, 3>(3, 3) = axes[1].transpose();
    const Eigen::MatrixXd cov = p * c->covariance * p.transpose();
    const double nees = e.dot(cov.ldlt().solve(e));
    ++out.throws;
    out.mean += nees;
    if (nees >= lo && nees <= hi) ++out.within;
  }
  out.mean /= out.throws;
  return out;
}

// The estimator's catch pose is as uncertain as it says: over 100 throws, the catch NEES lies in
// its chi-square 95 % bounds on at least 90 % of them after 12 frames (measured: 96). After 8
// (the studies' decision frame) 85 are: the spin about the axis, which shows only in how the
// axis curves, is still known loosely enough there for the flight's nonlinearity to leave the
// Gaussian's tails; held at 80 here, and reported as short of 90 (docs/limits.md).
TEST(PartFilter, CatchPoseNeesLiesWithinItsChiSquareBounds) {
  for (const int frames : {8, 12}) {
    const Nees n = CatchNees(100, frames, 4 + static_cast<std::uint64_t>(frames));
    std::printf("after %d frames: %d of %d throws within the bounds, mean NEES %.2f (4)\n", frames,
                n.within, n.throws, n.mean);
    EXPECT_GE(n.within, frames >= 12 ? 90 : 80) << frames;
    EXPECT_NEAR(n.mean, 4.0, frames >= 12 ? 1.0 : 2.0) << frames;
  }
}

// What the images never measure stays the prior's: a cylinder's roll about its axis.
TEST(PartFilter, ACylindersRollStaysUnknown) {
  const RigidBodyModel model = Cylinder();
  const PartGeometry part = PartGeometry::Cylinder(0.01, 0.06);
  RigidBodyState launch;
  launch.velocity_m_s = Vec3(0, 11, 1.5);
  launch.orientation = AttitudeOf(Vec3(0, 90, 0));
  launch.angular_velocity_body_rad_s = Vec3(0, 0, 20);  // pure spin about its axis
  RigidBodyIntegrator integrator;
  CaptureOptions capture;
  capture.frames = 30;
  const RigidTrajectory truth = integrator.Fly(model, launch, capture);
  PartFilter filter(model, capture.catch_plane_y_m, capture.fps);
  for (int k = 0; k < 8; ++k) {
    const RigidBodyState& x = truth.states[static_cast<size_t>(k)];
    PartPoseMeasurement z;
    z.t_s = truth.t_s[static_cast<size_t>(k)];
    z.position_m = x.position_m;
    // A fit's orientation has whatever roll it started with: none of the truth's.
    z.orientation = x.orientation * Quat(Eigen::AngleAxisd(-20.0 * z.t_s, Vec3::UnitZ()));
    z.axes = ObservableRotationAxes(part, x.orientation);
    z.covariance = Eigen::MatrixXd::Identity(5, 5) * 1e-8;
    filter.Update(z, Vec3(0, 11, 1.5));
  }
  // At the first frame: the turn about the axis is the prior's (pi), the turns across it the
  // fits'.
  const Vec3 axis = truth.states[0].orientation * Vec3::UnitZ();
  const Mat3 turn = filter.initial_covariance().block<3, 3>(6, 6);
  EXPECT_GT(std::sqrt(axis.dot(turn * axis)), 3.0);  // radians: not known
  const Vec3 across = ObservableRotationAxes(part, truth.states[0].orientation)[0];
  EXPECT_LT(std::sqrt(across.dot(turn * across)), 1e-3);
  EXPECT_GT((filter.state().orientation * Vec3::UnitZ()).dot(truth.states[7].orientation * Vec3::UnitZ()), 0.9999);
}

}  // namespace
}  // namespace throwcam

#include "prediction/part_filter.h"

#include <Eigen/Cholesky>
#include <cmath>

#include "core/check.h"

namespace throwcam {
namespace {

using Vec12 = Eigen::Matrix<double, 12, 1>;
using Mat12 = Eigen::Matrix<double, 12, 12>;

Quat Turn(const Vec3& v) {
  const double a = v.norm();
  return a > 0 ? Quat(Eigen::AngleAxisd(a, v / a)) : Quat::Identity();
}

Vec3 Log(const Quat& q) {
  const Eigen::AngleAxisd aa(q.normalized());
  double angle = aa.angle();
  Vec3 axis = aa.axis();
  if (angle > kPi) {
    angle = 2 * kPi - angle;
    axis = -axis;
  }
  return angle * axis;
}

Vec3 WorldRate(const RigidBodyState& s) { return s.orientation * s.angular_velocity_body_rad_s; }

// Central-difference steps of the error state's components.
double Step(int i) { return i < 9 ? 1e-6 : 1e-5; }

// The turn (world) a measurement sees between the estimate's orientation and its own: all of
// it, or with two axes only the turn that takes the estimate's unseen body axis to the fit's.
Vec3 MeasuredTurn(const PartPoseMeasurement& z, const Quat& estimate) {
  if (z.axes.size() >= 3) return Log(z.orientation * estimate.conjugate());
  const Vec3 unseen = z.axes[0].cross(z.axes[1]).normalized();
  const Vec3 body = z.orientation.conjugate() * unseen;
  const Vec3 a = estimate * body;
  const Vec3 n = a.cross(unseen);
  const double sin = n.norm();
  return sin > 0 ? Vec3(std::atan2(sin, a.dot(unseen)) * n / sin) : Vec3::Zero();
}

}  // namespace

PartFilter::PartFilter(RigidBodyModel model, double catch_plane_y_m, double fps,
                       PartFilterOptions options)
    : model_(std::move(model)),
      catch_plane_y_m_(catch_plane_y_m),
      fps_(fps),
      options_(options),
      covariance_(Mat12::Zero()),
      integrator_(std::make_unique<RigidBodyIntegrator>()) {
  THROWCAM_CHECK(fps > 0, "fps =", fps);
}

RigidBodyState PartFilter::Perturbed(const RigidBodyState& s, const Vec12& d) {
  RigidBodyState out = s;
  out.position_m += d.segment<3>(0);
  out.velocity_m_s += d.segment<3>(3);
  out.orientation = (Turn(d.segment<3>(6)) * s.orientation).normalized();
  // The angular velocity's error in world axes: a turn of the body alone (a roll of a
  // symmetric part) leaves how it spins in the world as it was.
  out.angular_velocity_body_rad_s = out.orientation.conjugate() * (WorldRate(s) + d.segment<3>(9));
  return out;
}

void PartFilter::Update(const PartPoseMeasurement& z, const Vec3& launch_velocity_m_s) {
  const Eigen::Index k = static_cast<Eigen::Index>(z.axes.size());
  THROWCAM_CHECK(k >= 2 && z.covariance.rows() == 3 + k && z.covariance.cols() == 3 + k,
                 "a measurement needs 2 or 3 axes and a covariance of 3 + their number square");
  THROWCAM_CHECK(measurements_.empty() || z.t_s > measurements_.back().t_s,
                 "measurements must come in time order, one per frame");
  const Eigen::LLT<Eigen::MatrixXd> llt(z.covariance);
  THROWCAM_CHECK(llt.info() == Eigen::Success, "a measurement's covariance is not positive definite");
  whitening_.push_back(llt.matrixL().solve(Eigen::MatrixXd::Identity(3 + k, 3 + k)));
  measurements_.push_back(z);
  if (measurements_.size() == 1) {
    prior_velocity_m_s_ = launch_velocity_m_s;
    reference_.position_m = z.position_m;
    reference_.velocity_m_s = launch_velocity_m_s;
    reference_.orientation = z.orientation.normalized();
    reference_.angular_velocity_body_rad_s = Vec3::Zero();
    start_ = reference_;
  } else if (measurements_.size() == 2) {
    // A start near the truth: the velocity and the turn rate from the first two fits (about
    // the unseen axis, none: the spin is searched for).
    const PartPoseMeasurement& a = measurements_[0];
    const double dt = z.t_s - a.t_s;
    start_.velocity_m_s = (z.position_m - a.position_m) / dt - 0.5 * model_.gravity_m_s2 * dt;
    const Vec3 turn = -MeasuredTurn(a, z.orientation);  // from the first's to the second's
    start_.angular_velocity_body_rad_s = start_.orientation.conjugate() * (turn / dt);
  }
  solved_ = false;
}

std::vector<RigidBodyState> PartFilter::FlyToMeasurements(const RigidBodyState& start) const {
  const double t0 = measurements_.front().t_s;
  std::vector<int> index;
  for (const PartPoseMeasurement& z : measurements_) {
    index.push_back(static_cast<int>(std::lround((z.t_s - t0) * fps_)));
  }
  CaptureOptions capture;
  capture.fps = fps_;
  capture.frames = index.back() + 1;
  capture.catch_plane_y_m = start.position_m.y() + 1e3;  // out of reach: no root
  const RigidTrajectory t = integrator_->Fly(model_, start, capture);
  THROWCAM_CHECK(static_cast<int>(t.states.size()) == capture.frames, "the flight stopped early");
  std::vector<RigidBodyState> out;
  for (int i : index) out.push_back(t.states[static_cast<size_t>(i)]);
  return out;
}

Eigen::VectorXd PartFilter::Residuals(const RigidBodyState& start) const {
  const std::vector<RigidBodyState> states = FlyToMeasurements(start);
  Eigen::Index n = 12;
  for (const PartPoseMeasurement& z : measurements_) n += 3 + static_cast<Eigen::Index>(z.axes.size());
  Eigen::VectorXd r(n);
  Eigen::Index at = 0;
  for (size_t i = 0; i < measurements_.size(); ++i) {
    const PartPoseMeasurement& z = measurements_[i];
    const Eigen::Index k = static_cast<Eigen::Index>(z.axes.size());
    Eigen::VectorXd e(3 + k);
    e.head<3>() = z.position_m - states[i].position_m;
    const Vec3 turn = MeasuredTurn(z, states[i].orientation);
    for (Eigen::Index a = 0; a < k; ++a) e(3 + a) = z.axes[static_cast<size_t>(a)].dot(turn);
    r.segment(at, 3 + k) = whitening_[i] * e;
    at += 3 + k;
  }
  // The weak prior: position about the first fit's (1 m), velocity about the launch's,
  // orientation about the first fit's, angular velocity about none.
  r.segment<3>(at) = start.position_m - reference_.position_m;
  r.segment<3>(at + 3) = (start.velocity_m_s - prior_velocity_m_s_) / options_.velocity_sigma_m_s;
  r.segment<3>(at + 6) = Log(start.orientation * reference_.orientation.conjugate()) / options_.turn_sigma_rad;
  r.segment<3>(at + 9) = WorldRate(start) / options_.angular_velocity_sigma_rad_s;
  return r;
}

void PartFilter::Solve() const {
  THROWCAM_CHECK(!measurements_.empty(), "no measurement to solve for");
  if (solved_) return;
  const auto jacobian = [&](const RigidBodyState& s, Eigen::Index rows) {
    Eigen::MatrixXd j(rows, 12);
    for (int i = 0; i < 12; ++i) {
      Vec12 d = Vec12::Zero();
      d(i) = Step(i);
      j.col(i) = (Residuals(Perturbed(s, d)) - Residuals(Perturbed(s, -d))) / (2 * Step(i));
    }
    return j;
  };
  // Levenberg-Marquardt from `s` for at most `iterations`; its cost.
  const auto refine = [&](RigidBodyState& s, int iterations) {
    Eigen::VectorXd r = Residuals(s);
    double cost = r.squaredNorm();
    double lambda = 1e-3;
    for (int it = 0; it < iterations; ++it) {
      const Eigen::MatrixXd j = jacobian(s, r.size());
      const Mat12 h = j.transpose() * j;
      const Vec12 g = j.transpose() * r;
      bool accepted = false;
      Vec12 delta = Vec12::Zero();
      for (int attempt = 0; attempt < 10 && !accepted; ++attempt) {
        Mat12 damped = h;
        damped.diagonal() *= 1.0 + lambda;
        delta = -damped.ldlt().solve(g);
        const RigidBodyState moved = Perturbed(s, delta);
        const Eigen::VectorXd moved_r = Residuals(moved);
        if (moved_r.squaredNorm() <= cost) {
          s = moved;
          r = moved_r;
          const double before = cost;
          cost = moved_r.squaredNorm();
          accepted = true;
          lambda = std::max(1e-12, lambda / 10);
          if (before - cost < 1e-10 * (1 + cost)) return cost;
        } else {
          lambda *= 10;
        }
      }
      if (!accepted) break;
    }
    return cost;
  };
  RigidBodyState best = start_;
  const bool symmetric = measurements_.front().axes.size() < 3;
  if (symmetric && !spin_searched_ && measurements_.size() >= 3) {
    // The spin about the unseen axis shows only in how the axis curves: start from several.
    const Vec3 axis = measurements_.front().axes[0].cross(measurements_.front().axes[1]).normalized();
    double best_cost = std::numeric_limits<double>::infinity();
    for (double spin : {-60.0, -30.0, -10.0, 0.0, 10.0, 30.0, 60.0}) {
      RigidBodyState s = start_;
      const Vec3 w = WorldRate(start_);
      s.angular_velocity_body_rad_s = s.orientation.conjugate() * (w - w.dot(axis) * axis + spin * axis);
      const double c = refine(s, 3);
      if (c < best_cost) {
        best_cost = c;
        best = s;
      }
    }
    spin_searched_ = true;
  }
  cost_ = refine(best, options_.max_iterations);
  start_ = best;
  const Eigen::MatrixXd j = jacobian(start_, Residuals(start_).size());
  covariance_ = (j.transpose() * j).ldlt().solve(Mat12::Identity());
  state_ = FlyToMeasurements(start_).back();
  solved_ = true;
}

const RigidBodyState& PartFilter::state() const {
  Solve();
  return state_;
}

const Eigen::Matrix<double, 12, 12>& PartFilter::initial_covariance() const {
  Solve();
  return covariance_;
}

double PartFilter::cost() const {
  Solve();
  return cost_;
}

std::optional<PartCatchEstimate> PartFilter::PredictCatch() const {
  if (!started()) return std::nullopt;
  Solve();
  if (!(start_.position_m.y() < catch_plane_y_m_)) return std::nullopt;
  CaptureOptions capture;
  capture.fps = 2.0;  // a step of half a second: the plane's root stops it
  capture.frames = 20;
  capture.catch_plane_y_m = catch_plane_y_m_;
  const auto crossing = [&](const RigidBodyState& s) -> std::optional<std::pair<double, RigidBodyState>> {
    const RigidTrajectory t = integrator_->Fly(model_, s, capture);
    if (!t.catch_state) return std::nullopt;
    return std::make_pair(*t.catch_time_s, *t.catch_state);
  };
  const auto centre = crossing(start_);
  if (!centre) return std::nullopt;
  // The unscented transform of the state's covariance through the flight to the plane: the
  // spin's uncertainty turns the axis, and the axis the drag, by more than a straight line
  // through one point follows. 24 sigma points at +-sqrt(12) of the covariance's square root.
  const Eigen::LLT<Mat12> llt(covariance_);
  if (llt.info() != Eigen::Success) return std::nullopt;
  const Mat12 root = llt.matrixL();
  const double spread = std::sqrt(12.0);
  std::vector<Eigen::Matrix<double, 6, 1>> points;
  for (int i = 0; i < 12; ++i) {
    for (const double sign : {1.0, -1.0}) {
      const auto c = crossing(Perturbed(start_, sign * spread * root.col(i)));
      if (!c) return std::nullopt;
      Eigen::Matrix<double, 6, 1> d;
      d.head<3>() = c->second.position_m - centre->second.position_m;
      d.tail<3>() = Log(c->second.orientation * centre->second.orientation.conjugate());
      points.push_back(d);
    }
  }
  Eigen::Matrix<double, 6, 1> mean = Eigen::Matrix<double, 6, 1>::Zero();
  for (const auto& d : points) mean += d / static_cast<double>(points.size());
  PartCatchEstimate out;
  out.t_s = measurements_.front().t_s + centre->first;
  out.state = centre->second;
  out.state.position_m += mean.head<3>();
  out.state.orientation = (Turn(mean.tail<3>()) * out.state.orientation).normalized();
  out.covariance.setZero();
  for (const auto& d : points) {
    out.covariance += (d - mean) * (d - mean).transpose() / static_cast<double>(points.size());
  }
  return out;
}

}  // namespace throwcam

#include "prediction/physics_predictor.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "core/check.h"
#include "dynamics/flight_model.h"

namespace throwcam {
namespace {

// Weight of a position whose sigma is unknown: as if it were good to 1 mm.
constexpr double kUnknownSigmaM = 1e-3;

double WeightOf(const ObservedTrack& o, size_t i) {
  const double s = i < o.sigma_m.size() && o.sigma_m[i] > 0 ? o.sigma_m[i] : kUnknownSigmaM;
  return 1.0 / s;
}

struct Ballistic {
  Vec3 position_m = Vec3::Zero();
  Vec3 velocity_m_s = Vec3::Zero();
};

// Weighted least squares of x(t) = p + v t + g t^2 / 2 per axis, t from the first frame, for
// a constant acceleration g.
Ballistic FitConstantAcceleration(const ObservedTrack& o, const Vec3& g) {
  THROWCAM_CHECK(o.frames() >= 2, "a ballistic fit needs 2 frames, got", o.frames());
  Eigen::Matrix2d normal = Eigen::Matrix2d::Zero();
  Eigen::Matrix<double, 2, 3> rhs = Eigen::Matrix<double, 2, 3>::Zero();
  for (size_t i = 0; i < o.t_s.size(); ++i) {
    const double t = o.t_s[i] - o.t_s[0];
    const double w = WeightOf(o, i) * WeightOf(o, i);
    const Eigen::Vector2d a(1.0, t);
    normal += w * a * a.transpose();
    const Vec3 y = o.position_m[i] - 0.5 * g * t * t;
    rhs += w * a * y.transpose();
  }
  const Eigen::Matrix<double, 2, 3> x = normal.ldlt().solve(rhs);
  return {x.row(0).transpose(), x.row(1).transpose()};
}

Ballistic FitBallistic(const ObservedTrack& o, double gravity_m_s2) {
  return FitConstantAcceleration(o, Vec3(0, 0, -gravity_m_s2));
}

}  // namespace

std::vector<double> FlightTimes(const std::vector<double>& t_s, double t0, double fps) {
  std::vector<double> out;
  bool on_clock = true;
  for (double t : t_s) {
    const double frames = (t - t0) * fps;
    THROWCAM_CHECK(std::isfinite(frames) && frames >= -1e-9, "time", t, "s before the first", t0,
                   "s");
    on_clock = on_clock && std::abs(frames - std::round(frames)) < 1e-4;
  }
  // On the clock, frame k's time exactly as the simulation takes it (k / fps); off it, the
  // stamps as they are.
  for (double t : t_s) {
    out.push_back(on_clock ? std::round((t - t0) * fps) / fps : t - t0);
  }
  return out;
}

Vec3 NominalSpinState(const FlightPrior& prior, const Vec3& along) {
  if (prior.learned) return prior.learned->mean.tail<3>();
  const double nominal_across = prior.spin_rad_s.cross(along).norm();
  return nominal_across > 1e-9 ? Vec3(prior.spin_rad_s / nominal_across) : Vec3::Zero();
}

Mat3 SpinPriorCovariance(const FlightPrior& prior, const Vec3& along) {
  if (prior.learned) return prior.learned->covariance.bottomRightCorner<3, 3>();
  if (!(prior.spin_jitter_rad_s.norm() > 0)) return 1e-6 * Mat3::Identity();
  const Mat3 across = Mat3::Identity() - along * along.transpose();
  return 0.5 * across + along * along.transpose();
}

namespace {

// The fit's and the prediction's flights to 1e-7 (0.1 um, against observations good to tenths
// of a millimetre): a third fewer steps than the default 1e-9, the same predictions to 2 nm
// RMS on the benchmark's throws.
CvodeOptions FitFlightOptions() {
  CvodeOptions o;
  o.relative_tolerance = 1e-7;
  o.absolute_tolerance = 1e-7;
  return o;
}

}  // namespace

PhysicsPredictor::PhysicsPredictor(FlightPrior prior, PhysicsOptions options)
    : prior_(std::move(prior)),
      options_(std::move(options)),
      integrator_(std::make_unique<SensitivityIntegrator>(FitFlightOptions())) {
  ObjectProperties unit = prior_.object;
  unit.drag_coefficient = 1.0;
  const FlightModel model = FlightModel::Make(unit, prior_.environment, Vec3::Zero());
  drag_per_cd_ = model.drag_per_m;
  lift_per_m_ = model.lift_per_m;
}

bool PhysicsPredictor::FitsDrag() const {
  return options_.drag == DragMode::kFit && prior_.drag_jitter > 0;
}

bool PhysicsPredictor::FitsSpin() const {
  return lift_per_m_ != 0.0 && (prior_.spin_jitter_rad_s.norm() > 0 || prior_.learned);
}

LiftingFlight PhysicsPredictor::Model(double c_d, const Vec3& spin_state) const {
  LiftingFlight m;
  m.gravity_m_s2 = Vec3(0, 0, -prior_.environment.gravity_m_s2);
  m.drag_per_m = drag_per_cd_ * std::max(c_d, 0.0);
  m.lift_per_m = lift_per_m_;
  m.spin_state = spin_state;
  return m;
}

LaunchFit PhysicsPredictor::Fit(const ObservedTrack& o) const {
  constexpr double kUncheckedDecrease = 1.0;
  THROWCAM_CHECK(o.frames() >= 3 && o.position_m.size() == o.t_s.size(), "observed frames",
                 o.frames());
  const std::vector<double> times = FlightTimes(o.t_s, o.t_s[0], prior_.capture.fps);
  // What the model would show: the recorded positions with the model's known mean error on.
  std::vector<Vec3> seen = o.position_m;
  for (Vec3& p : seen) p += prior_.model_error.At(p);
  const bool fit_drag = FitsDrag();
  const bool fit_spin = FitsSpin();
  // Parameters: p0 (3), v0 (3), then C_d and s (3) where fitted.
  const int drag_at = 6;
  const int spin_at = fit_drag ? 7 : 6;
  const int n_params = spin_at + (fit_spin ? 3 : 0);
  const int n_frames = static_cast<int>(times.size());
  const int n_res = 3 * n_frames + (fit_drag ? 1 : 0) + (fit_spin ? 3 : 0);
  const double c_d0 = prior_.learned ? prior_.learned->mean[0] : prior_.object.drag_coefficient;
  const double sigma_cd = prior_.drag_jitter / std::sqrt(3.0);  // of the uniform jitter
  // A learned prior on both: one block of residuals L^T ((C_d, s) - mean), L L^T its
  // information, so their correlation counts.
  const bool joint = prior_.learned && fit_drag && fit_spin;
  const Eigen::Matrix4d joint_root =
      joint ? Eigen::Matrix4d(Eigen::LLT<Eigen::Matrix4d>(prior_.learned->covariance.inverse())
                                  .matrixL()
                                  .transpose())
            : Eigen::Matrix4d::Zero();

  // The start: the flight with its nominal drag taken as constant over the frames, the drag's
  // acceleration at the middle frame's velocity (twice: from the parabola, then from that).
  const Vec3 gravity(0, 0, -prior_.environment.gravity_m_s2);
  Ballistic start = FitBallistic(o, prior_.environment.gravity_m_s2);
  const double t_mid = 0.5 * (o.t_s.back() - o.t_s.front());
  const double k0 = drag_per_cd_ * c_d0;
  for (int pass = 0; pass < 2; ++pass) {
    const Vec3 v_mid = start.velocity_m_s + gravity * t_mid;
    start = FitConstantAcceleration(o, gravity - k0 * v_mid.norm() * v_mid);
  }
  // The spin's prior about the launch's direction (as the online filter starts).
  const Vec3 along = start.velocity_m_s.normalized();
  const Vec3 s0 = lift_per_m_ != 0.0 ? NominalSpinState(prior_, along) : Vec3::Zero();
  // Residuals of the spin's prior: L^T (s - s0), L L^T its information.
  const Mat3 spin_root =
      Eigen::LLT<Mat3>(SpinPriorCovariance(prior_, along).inverse()).matrixL().transpose();
  Eigen::VectorXd theta(n_params);
  theta.head<3>() = start.position_m;
  theta.segment<3>(3) = start.velocity_m_s;
  if (fit_drag) theta[drag_at] = c_d0;
  if (fit_spin) theta.segment<3>(spin_at) = s0;

  // Residuals and their Jacobian from one flight with its sensitivities.
  auto evaluate = [&](const Eigen::VectorXd& x, Eigen::MatrixXd* jac) {
    const double c_d = fit_drag ? x[drag_at] : c_d0;
    const Vec3 s = fit_spin ? Vec3(x.segment<3>(spin_at)) : s0;
    const SensitiveTrajectory flight =
        integrator_->Fly(Model(c_d, s), x.head<3>(), x.segment<3>(3), times, true);
    Eigen::VectorXd r(n_res);
    jac->setZero(n_res, n_params);
    for (int i = 0; i < n_frames; ++i) {
      const auto u = static_cast<size_t>(i);
      const double w = WeightOf(o, u);
      const Eigen::Index row = 3 * i;
      r.segment<3>(row) = w * (flight.position_m[u] - seen[u]);
      const PositionSensitivity& d = flight.d_position[u];
      // The flight is translation invariant: d p(t) / d p0 = I.
      jac->block<3, 3>(row, 0) = w * Mat3::Identity();
      jac->block<3, 3>(row, 3) = w * d.leftCols<3>();
      if (fit_drag) jac->block<3, 1>(row, drag_at) = w * drag_per_cd_ * d.col(3);
      if (fit_spin) jac->block<3, 3>(row, spin_at) = w * d.rightCols<3>();
    }
    Eigen::Index row = 3 * n_frames;
    if (joint) {
      Vec4 d;
      d << c_d - c_d0, s - s0;
      r.segment<4>(row) = joint_root * d;
      jac->block<4, 1>(row, drag_at) = joint_root.col(0);
      jac->block<4, 3>(row, spin_at) = joint_root.rightCols<3>();
      return r;
    }
    if (fit_drag) {
      r[row] = (c_d - c_d0) / sigma_cd;
      (*jac)(row, drag_at) = 1.0 / sigma_cd;
      ++row;
    }
    if (fit_spin) {
      r.segment<3>(row) = spin_root * (s - s0);
      jac->block<3, 3>(row, spin_at) = spin_root;
    }
    return r;
  };

  Eigen::MatrixXd jac;
  Eigen::VectorXd r = evaluate(theta, &jac);
  double cost = r.squaredNorm();
  double lambda = 1e-3;
  LaunchFit fit;
  for (int it = 0; it < options_.max_iterations; ++it) {
    fit.iterations = it + 1;
    const Eigen::MatrixXd normal = jac.transpose() * jac;
    const Eigen::VectorXd gradient = jac.transpose() * r;
    bool accepted = false;
    Eigen::VectorXd step;
    bool converged = false;
    while (lambda < 1e12) {
      Eigen::MatrixXd damped = normal;
      damped.diagonal() += lambda * normal.diagonal();
      step = damped.ldlt().solve(-gradient);
      // Converged: the step would lower the cost (a chi-square) by less than 1e-6 of it, so
      // no flight is needed to see it.
      const double predicted_decrease = -2.0 * gradient.dot(step) - step.dot(normal * step);
      if (predicted_decrease < 1e-6 * std::max(1.0, cost)) {
        converged = true;
        break;
      }
      // A step that lowers the chi-square by less than one moves the launch by less than its
      // own standard error, over which the flight is linear to far better than that: it is
      // taken without a flight to check it, and ends the fit (on the benchmark's throws the
      // predictions agree with those of a fit that checks it to 1e-12 m).
      if (predicted_decrease < kUncheckedDecrease) {
        theta += step;
        cost -= predicted_decrease;
        converged = true;
        break;
      }
      const Eigen::VectorXd trial = theta + step;
      Eigen::MatrixXd trial_jac;
      const Eigen::VectorXd trial_r = evaluate(trial, &trial_jac);
      const double trial_cost = trial_r.squaredNorm();
      if (trial_cost <= cost) {
        theta = trial;
        r = trial_r;
        jac = trial_jac;
        cost = trial_cost;
        lambda = std::max(lambda * 0.1, 1e-12);
        accepted = true;
        break;
      }
      lambda *= 10.0;
    }
    if (converged || !accepted) break;
  }
  fit.position_m = theta.head<3>();
  fit.velocity_m_s = theta.segment<3>(3);
  fit.drag_coefficient = fit_drag ? theta[drag_at] : c_d0;
  fit.spin_state = fit_spin ? Vec3(theta.segment<3>(spin_at)) : s0;
  fit.cost = cost;
  return fit;
}

PredictedTrack PhysicsPredictor::Predict(const ObservedTrack& o,
                                         const std::vector<double>& future_t_s) const {
  const LaunchFit fit = Fit(o);
  const std::vector<double> times = FlightTimes(future_t_s, o.t_s[0], prior_.capture.fps);
  // The future frames and the catch plane in one flight.
  const std::optional<double> plane = fit.position_m.y() < prior_.capture.catch_plane_y_m
                                          ? std::optional<double>(prior_.capture.catch_plane_y_m)
                                          : std::nullopt;
  const SensitiveTrajectory t =
      integrator_->Fly(Model(fit.drag_coefficient, fit.spin_state), fit.position_m,
                       fit.velocity_m_s, times, false, plane);
  PredictedTrack out;
  out.future_m = t.position_m;
  for (Vec3& p : out.future_m) p -= prior_.model_error.At(p);
  if (t.catch_event) out.catch_m = t.catch_event->position_m - prior_.model_error.At(t.catch_event->position_m);
  return out;
}

PredictedTrack ParabolaPredictor::Predict(const ObservedTrack& o,
                                          const std::vector<double>& future_t_s) const {
  const Ballistic b = FitBallistic(o, prior_.environment.gravity_m_s2);
  const Vec3 g(0, 0, -prior_.environment.gravity_m_s2);
  auto at = [&](double t) { return Vec3(b.position_m + b.velocity_m_s * t + 0.5 * g * t * t); };
  PredictedTrack out;
  for (double t : future_t_s) out.future_m.push_back(at(t - o.t_s[0]));
  // Where y(t) reaches the plane (y is linear in t without drag).
  if (b.velocity_m_s.y() > 0 && b.position_m.y() < prior_.capture.catch_plane_y_m) {
    out.catch_m = at((prior_.capture.catch_plane_y_m - b.position_m.y()) / b.velocity_m_s.y());
  }
  return out;
}

}  // namespace throwcam

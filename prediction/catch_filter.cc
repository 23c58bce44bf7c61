#include "prediction/catch_filter.h"

#include <Eigen/Dense>
#include <cmath>

#include "core/check.h"
#include "imaging/reconstruction.h"
#include "imaging/sphere_model.h"

namespace throwcam {

namespace {

// Longest flight followed to the catch plane.
constexpr double kMaxFlightS = 10.0;

}  // namespace

CatchFilter::CatchFilter(std::vector<Camera> cameras, const FlightPrior& prior,
                         CatchFilterOptions options)
    : cameras_(std::move(cameras)), prior_(prior), options_(options) {
  THROWCAM_CHECK(options_.rk4_steps_per_frame >= 1 && options_.iterations >= 1 &&
                     options_.catch_step_s > 0 && options_.process_accel_sigma >= 0,
                 "catch filter options");
  const FlightModel model = FlightModel::Make(prior_.object, prior_.environment, Vec3::Zero());
  gravity_ = model.gravity_m_s2;
  drag_prior_ = model.drag_per_m;
  lift_per_m_ = model.lift_per_m;
  // C_d is uniform within +/- its jitter between throws: sd = half-width / sqrt(3). A floor
  // of 0.1 % of the nominal keeps the drag a state; a study whose drag does not vary knows it
  // (2 % made the paper regime's final point 3 times the physics predictor's, which takes it
  // as given).
  const double per_cd =
      prior_.object.drag_coefficient > 0 ? model.drag_per_m / prior_.object.drag_coefficient : 0.0;
  drag_spread_sd_ = per_cd * prior_.drag_jitter / std::sqrt(3.0);
  drag_prior_sd_ = std::max(drag_spread_sd_, 1e-3 * drag_prior_);
}

namespace {

Mat3 Cross(const Vec3& a) {  // [a]x: Cross(a) b = a x b
  Mat3 m;
  m << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return m;
}

}  // namespace

// The lift k_L |v|^2 (w x v) / |w x v| as k_L |v| (s x v), s = w / |w x v^|: linear in s,
// so a spin that may be none (s = 0) is no singularity, and the lift turns with the velocity
// as the spin's fixed axis makes it; only its size drifts, as |s x v^| does, by the cosine of
// the velocity's turn (6 % over the paper's 20 degrees).
StateVec CatchFilter::Derivative(const StateVec& x) const {
  const Vec3 v = x.segment<3>(3);
  const double speed = v.norm();
  StateVec d = StateVec::Zero();
  d.head<3>() = v;
  d.segment<3>(3) = gravity_ - x[6] * speed * v + lift_per_m_ * speed * x.segment<3>(7).cross(v);
  return d;
}

Eigen::Matrix<double, 3, kStateSize> CatchFilter::VelocityJacobian(const StateVec& x) const {
  const Vec3 v = x.segment<3>(3);
  const Vec3 s = x.segment<3>(7);
  const double speed = v.norm();
  Eigen::Matrix<double, 3, kStateSize> a = Eigen::Matrix<double, 3, kStateSize>::Zero();
  if (speed > 0) {
    a.block<3, 3>(0, 3) = -x[6] * (speed * Mat3::Identity() + v * v.transpose() / speed) +
                          lift_per_m_ * (s.cross(v) * v.transpose() / speed + speed * Cross(s));
  }
  a.block<3, 1>(0, 6) = -speed * v;
  a.block<3, 3>(0, 7) = -lift_per_m_ * speed * Cross(v);
  return a;
}

StateVec CatchFilter::Propagate(const StateVec& x0, double dt, StateMat* transition) const {
  if (transition == nullptr) return Fly(x0, dt, nullptr);
  TransitionRows phi = StateMat::Identity().topRows<6>();
  const StateVec x = Fly(x0, dt, &phi);
  *transition = StateMat::Identity();
  transition->topRows<6>() = phi;
  return x;
}

// The transition's rows of position and velocity; those of the drag and the spin stay the
// identity's (their derivatives are zero), so A Phi is [Phi_v; A_v Phi] (A_v the velocity's
// rows of the Jacobian A) and only these six rows are integrated. They are integrated from
// `phi` as given: the transition of the flight before this one comes out multiplied in.
StateVec CatchFilter::Fly(const StateVec& x0, double dt, TransitionRows* phi) const {
  const int steps = std::max(
      1, static_cast<int>(
             std::ceil(std::abs(dt) * prior_.capture.fps * options_.rk4_steps_per_frame - 1e-9)));
  const double h = dt / steps;
  StateVec x = x0;
  auto times = [&](const StateVec& at, const TransitionRows& top) {
    const Eigen::Matrix<double, 3, kStateSize> a = VelocityJacobian(at);
    TransitionRows r;
    r.topRows<3>() = top.bottomRows<3>();
    r.bottomRows<3>() = a.middleCols<3>(3) * top.bottomRows<3>();
    r.bottomRows<3>().rightCols<4>() += a.rightCols<4>();
    return r;
  };
  for (int s = 0; s < steps; ++s) {
    const StateVec k1 = Derivative(x);
    const StateVec x2 = x + 0.5 * h * k1;
    const StateVec k2 = Derivative(x2);
    const StateVec x3 = x + 0.5 * h * k2;
    const StateVec k3 = Derivative(x3);
    const StateVec x4 = x + h * k3;
    const StateVec k4 = Derivative(x4);
    if (phi != nullptr) {
      const TransitionRows p1 = times(x, *phi);
      const TransitionRows p2 = times(x2, *phi + 0.5 * h * p1);
      const TransitionRows p3 = times(x3, *phi + 0.5 * h * p2);
      const TransitionRows p4 = times(x4, *phi + h * p3);
      *phi += h / 6.0 * (p1 + 2.0 * p2 + 2.0 * p3 + p4);
    }
    x += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  return x;
}

Vec3 CatchFilter::NominalSpinState(const Vec3& along) const {
  return throwcam::NominalSpinState(prior_, along);
}

Mat3 CatchFilter::SpinPriorCovariance(const Vec3& along) const {
  return throwcam::SpinPriorCovariance(prior_, along);
}

StateVec CatchFilter::NominalState(const Vec3& position_m, const Vec3& velocity_m_s) const {
  StateVec x = StateVec::Zero();
  x.head<3>() = position_m;
  x.segment<3>(3) = velocity_m_s;
  x[6] = drag_prior_;
  x.segment<3>(7) = NominalSpinState(velocity_m_s.normalized());
  return x;
}

StateMat CatchFilter::PriorInformation(const StateVec& x) const {
  StateMat info = StateMat::Zero();
  info(6, 6) = 1.0 / (drag_prior_sd_ * drag_prior_sd_);
  info.block<3, 3>(7, 7) = SpinPriorCovariance(x.segment<3>(3).normalized()).inverse();
  return info;
}

StateMat CatchFilter::LaunchSpread(const StateVec& x) const {
  StateMat spread = StateMat::Zero();
  spread(6, 6) = drag_spread_sd_ * drag_spread_sd_;
  if (prior_.spin_jitter_rad_s.norm() > 0) {
    spread.block<3, 3>(7, 7) = SpinPriorCovariance(x.segment<3>(3).normalized());
  }
  return spread;
}

CatchFilter::Sensitivity CatchFilter::FlightSensitivity(double t_s, const StateVec& x0,
                                                        const std::vector<double>& times) const {
  Sensitivity out;
  StateVec x = x0;
  StateMat phi = StateMat::Identity();
  double t = t_s;
  for (double time : times) {
    THROWCAM_CHECK(time >= t, "sensitivity times must increase from the start:", time, "after", t);
    StateMat step;
    x = Propagate(x, time - t, &step);
    phi = step * phi;
    t = time;
    out.position.push_back(phi.topRows<3>());
  }
  Crossing crossing;
  if (CrossPlane(x, &crossing)) out.catch_point = crossing.dc_dx * phi;
  return out;
}

bool CatchFilter::Initialise(const Fix& fix) {
  if (!first_) {
    first_ = fix;
    return false;
  }
  const Fix& a = *first_;
  const double dt = fix.t_s - a.t_s;
  if (!(dt > 0)) {
    first_ = fix;  // the same instant again: start over from the later one
    return false;
  }
  // The chord's velocity is the mean velocity between the fixes; the velocity at the second
  // one is half a step of acceleration on (drag at the prior's k).
  const Vec3 chord = (fix.position_m - a.position_m) / dt;
  const double speed = chord.norm();
  const Vec3 dv_dk = -0.5 * dt * speed * chord;
  const Vec3 along = chord.normalized();
  const Vec3 lift_s = NominalSpinState(along);
  const Mat3 var_s = SpinPriorCovariance(along);
  const Mat3 dv_ds = -0.5 * dt * lift_per_m_ * speed * Cross(chord);
  x_.head<3>() = fix.position_m;
  x_.segment<3>(3) = chord + 0.5 * dt *
                                 (gravity_ - drag_prior_ * speed * chord +
                                  lift_per_m_ * speed * lift_s.cross(chord));
  x_[6] = drag_prior_;
  x_.segment<3>(7) = lift_s;
  p_.setZero();
  p_.block<3, 3>(0, 0) = fix.covariance_m2;
  p_.block<3, 3>(0, 3) = fix.covariance_m2 / dt;
  p_.block<3, 3>(3, 0) = fix.covariance_m2 / dt;
  const double var_k = drag_prior_sd_ * drag_prior_sd_;
  p_.block<3, 3>(3, 3) =
      (a.covariance_m2 + fix.covariance_m2) / (dt * dt) + var_k * dv_dk * dv_dk.transpose();
  p_.block<3, 1>(3, 6) = var_k * dv_dk;
  p_.block<1, 3>(6, 3) = var_k * dv_dk.transpose();
  p_(6, 6) = var_k;
  p_.block<3, 3>(3, 3) += dv_ds * var_s * dv_ds.transpose();
  p_.block<3, 3>(3, 7) = dv_ds * var_s;
  p_.block<3, 3>(7, 3) = var_s * dv_ds.transpose();
  p_.block<3, 3>(7, 7) = var_s;
  // What the half-step leaves out (the change of the acceleration over the step), as the
  // process noise of one step.
  const double q = options_.process_accel_sigma * options_.process_accel_sigma;
  p_.block<3, 3>(3, 3) += q * dt * Mat3::Identity();
  t_s_ = fix.t_s;
  initialised_ = true;
  frames_used_ = 2;
  return true;
}

void CatchFilter::Predict(double t_s) {
  const double dt = t_s - t_s_;
  if (dt == 0) return;
  const double speed = x_.segment<3>(3).norm();
  StateMat phi;
  x_ = Propagate(x_, dt, &phi);
  // The lift's model is linear in the spin, the flight's is not (Derivative): a share of the
  // lift's size as white acceleration noise covers the difference.
  const double sigma =
      options_.process_accel_sigma + options_.lift_model_share * lift_per_m_ * speed * speed;
  const double q = sigma * sigma;
  const double a = std::abs(dt);
  StateMat noise = StateMat::Zero();
  noise.block<3, 3>(0, 0) = q * a * a * a / 3.0 * Mat3::Identity();
  noise.block<3, 3>(0, 3) = q * a * a / 2.0 * Mat3::Identity() * (dt > 0 ? 1.0 : -1.0);
  noise.block<3, 3>(3, 0) = noise.block<3, 3>(0, 3);
  noise.block<3, 3>(3, 3) = q * a * Mat3::Identity();
  p_ = phi * p_ * phi.transpose() + noise;
  t_s_ = t_s;
}

bool CatchFilter::Update(double t_s, const std::vector<Measurement>& measurements) {
  struct Seen {
    const Camera* camera;
    Measurement ideal;
    Mat3 r;  // covariance of (u, v, r) in ideal pixels
  };
  std::vector<Seen> seen;
  for (const Measurement& m : measurements) {
    if (!m.visible || m.touches_border || !(m.sigma_center_px > 0) || !(m.sigma_radius_px > 0)) {
      continue;
    }
    THROWCAM_CHECK(m.camera >= 0 && m.camera < static_cast<int>(cameras_.size()),
                   "measurement of camera", m.camera, "of", cameras_.size());
    const Camera& c = cameras_[static_cast<size_t>(m.camera)];
    const Measurement ideal = ToIdealPixels(c, m);
    seen.push_back({&c, ideal, MeasurementWeight(c, ideal).inverse()});
  }
  if (seen.empty()) return false;
  if (!initialised_) {
    const Reconstruction r = ReconstructFused(cameras_, measurements, prior_.object.radius_m);
    if (!r.ok()) return false;
    return Initialise({t_s, r.position_m, r.covariance_m2});
  }
  Predict(t_s);
  const StateVec prior_x = x_;
  const StateMat prior_p = p_;
  // Gate once, at the prediction: a camera whose innovation is a gross error is left out.
  std::vector<const Seen*> used;
  for (const Seen& s : seen) {
    Mat3 j;
    const auto h = PredictSphere(*s.camera, prior_x.head<3>(), prior_.object.radius_m, &j);
    if (!h) continue;
    const Vec3 innovation(s.ideal.center_px.x() - h->center_px.x(),
                          s.ideal.center_px.y() - h->center_px.y(),
                          s.ideal.radius_px - h->radius_px);
    const Mat3 cov = j * prior_p.block<3, 3>(0, 0) * j.transpose() + s.r;
    if (innovation.dot(cov.ldlt().solve(innovation)) > options_.outlier_chi2) continue;
    used.push_back(&s);
  }
  if (used.empty()) return false;
  const auto n = static_cast<Eigen::Index>(3 * used.size());
  Eigen::MatrixXd h_mat(n, kStateSize), r_mat = Eigen::MatrixXd::Zero(n, n), k_gain;
  Eigen::VectorXd residual(n);
  StateVec x = prior_x;
  for (int iter = 0; iter < options_.iterations; ++iter) {
    h_mat.setZero();
    bool ok = true;
    for (size_t i = 0; i < used.size(); ++i) {
      const Seen& s = *used[i];
      Mat3 j;
      const auto h = PredictSphere(*s.camera, x.head<3>(), prior_.object.radius_m, &j);
      if (!h) {
        ok = false;
        break;
      }
      const auto row = static_cast<Eigen::Index>(3 * i);
      h_mat.block<3, 3>(row, 0) = j;
      r_mat.block<3, 3>(row, row) = s.r;
      residual.segment<3>(row) =
          Vec3(s.ideal.center_px.x() - h->center_px.x(), s.ideal.center_px.y() - h->center_px.y(),
               s.ideal.radius_px - h->radius_px);
    }
    if (!ok) break;
    // Iterated EKF: x = x^- + K (z - h(x_i) - H (x^- - x_i)).
    residual -= h_mat * (prior_x - x);
    const Eigen::MatrixXd s_mat = h_mat * prior_p * h_mat.transpose() + r_mat;
    k_gain = prior_p * h_mat.transpose() * s_mat.ldlt().solve(Eigen::MatrixXd::Identity(n, n));
    const StateVec next = prior_x + k_gain * residual;
    const double step = (next - x).head<3>().norm();
    x = next;
    if (step < 1e-9) break;
  }
  if (k_gain.size() == 0) return false;
  // Joseph form: symmetric and positive whatever the gain's rounding.
  const StateMat i_kh = StateMat::Identity() - k_gain * h_mat;
  p_ = i_kh * prior_p * i_kh.transpose() + k_gain * r_mat * k_gain.transpose();
  x_ = x;
  ++frames_used_;
  return true;
}

bool CatchFilter::UpdatePosition(double t_s, const Vec3& position_m, const Mat3& covariance_m2) {
  if (!initialised_) return Initialise({t_s, position_m, covariance_m2});
  Predict(t_s);
  Eigen::Matrix<double, 3, kStateSize> h = Eigen::Matrix<double, 3, kStateSize>::Zero();
  h.leftCols<3>() = Mat3::Identity();
  const Mat3 s = p_.block<3, 3>(0, 0) + covariance_m2;
  const Eigen::Matrix<double, kStateSize, 3> k = p_.leftCols<3>() * s.inverse();
  x_ += k * (position_m - x_.head<3>());
  const StateMat i_kh = StateMat::Identity() - k * h;
  p_ = i_kh * p_ * i_kh.transpose() + k * covariance_m2 * k.transpose();
  ++frames_used_;
  return true;
}

CatchEstimate CatchFilter::Estimate() const {
  THROWCAM_CHECK(initialised_, "the catch filter has no estimate before two frames");
  CatchEstimate e = CatchFrom(t_s_, x_, p_);
  e.frames_used = frames_used_;
  return e;
}

bool CatchFilter::CrossPlane(const StateVec& x0, Crossing* crossing) const {
  const double plane = prior_.capture.catch_plane_y_m;
  if (!(x0[1] < plane)) return false;
  // Fly on, the transition alongside, to the step that crosses the plane; then the crossing
  // inside it by the secant method on the step's length.
  StateVec x = x0;
  TransitionRows phi = StateMat::Identity().topRows<6>();
  double t = 0;
  const double h = options_.catch_step_s;
  while (t < kMaxFlightS) {
    TransitionRows next_phi = phi;
    const StateVec next = Fly(x, h, &next_phi);
    if (next[1] >= plane) {
      double lo = 0, hi = h, f_lo = x[1] - plane, f_hi = next[1] - plane;
      double tau = h;
      for (int iter = 0; iter < 30 && hi - lo > 1e-12; ++iter) {
        tau = lo - f_lo * (hi - lo) / (f_hi - f_lo);
        const double f = Propagate(x, tau, nullptr)[1] - plane;
        if (std::abs(f) < 1e-13) break;
        if (f < 0) {
          lo = tau;
          f_lo = f;
        } else {
          hi = tau;
          f_hi = f;
        }
      }
      crossing->at = Fly(x, tau, &phi);
      crossing->after_s = t + tau;
      // c = p(t*) with p_y(t*) = plane: dc/dx = Phi_p - v (e_y^T Phi_p) / v_y.
      const Vec3 v = crossing->at.segment<3>(3);
      if (!(v.y() > 0)) return false;
      crossing->dt_dx = -phi.row(1) / v.y();
      crossing->dc_dx = phi.topRows<3>() + v * crossing->dt_dx;
      crossing->dc_dx.row(1).setZero();
      crossing->at[1] = plane;
      return true;
    }
    phi = next_phi;
    x = next;
    t += h;
    if (!(x[4] > 0)) return false;  // flying away from the plane
  }
  return false;
}

CatchEstimate CatchFilter::CatchFrom(double t_s, const StateVec& x0, const StateMat& p0) const {
  CatchEstimate e;
  e.t_s = t_s;
  e.state = x0;
  e.covariance = p0;
  Crossing c;
  if (!CrossPlane(x0, &c)) return e;
  e.catch_m = c.at.head<3>();
  e.catch_covariance_m2 = c.dc_dx * p0 * c.dc_dx.transpose();
  e.catch_t_s = t_s + c.after_s;
  e.catch_t_variance_s2 = (c.dt_dx * p0 * c.dt_dx.transpose())(0, 0);
  return e;
}

CatchFilter EkfPredictor::Run(const ObservedTrack& o) const {
  CatchFilter filter({}, prior_, options_);
  for (int k = 0; k < o.frames(); ++k) {
    const auto i = static_cast<size_t>(k);
    // Without a sigma the dataset's noise is unknown: a millimetre, loosely.
    const double sigma = i < o.sigma_m.size() && o.sigma_m[i] > 0 ? o.sigma_m[i] : 1e-3;
    filter.UpdatePosition(o.t_s[i], o.position_m[i], sigma * sigma * Mat3::Identity());
  }
  return filter;
}

PredictedTrack EkfPredictor::Predict(const ObservedTrack& o,
                                     const std::vector<double>& future_t_s) const {
  const CatchFilter filter = Run(o);
  THROWCAM_CHECK(filter.initialised(), "the ekf needs two observed frames, got", o.frames());
  const CatchEstimate e = filter.Estimate();
  PredictedTrack out;
  for (double t : future_t_s)
    out.future_m.push_back(filter.Propagate(e.state, t - e.t_s, nullptr).head<3>());
  out.catch_m = e.catch_m;
  return out;
}

}  // namespace throwcam

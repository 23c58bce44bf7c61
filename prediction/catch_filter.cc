#include "prediction/catch_filter.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "core/check.h"
#include "imaging/error_budget.h"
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

Eigen::RowVector3d CatchFilter::DragSpinCovariance() const {
  if (!prior_.learned || !(prior_.object.drag_coefficient > 0)) return Eigen::RowVector3d::Zero();
  return drag_prior_ / prior_.object.drag_coefficient *
         prior_.learned->covariance.block<1, 3>(0, 1);
}

StateMat CatchFilter::PriorInformation(const StateVec& x) const {
  Eigen::Matrix4d prior = Eigen::Matrix4d::Zero();
  prior(0, 0) = drag_prior_sd_ * drag_prior_sd_;
  prior.block<1, 3>(0, 1) = DragSpinCovariance();
  prior.block<3, 1>(1, 0) = DragSpinCovariance().transpose();
  prior.block<3, 3>(1, 1) = SpinPriorCovariance(x.segment<3>(3).normalized());
  StateMat info = StateMat::Zero();
  info.block<4, 4>(6, 6) = prior.inverse();
  return info;
}

StateMat CatchFilter::LaunchSpread(const StateVec& x) const {
  StateMat spread = StateMat::Zero();
  spread(6, 6) = drag_spread_sd_ * drag_spread_sd_;
  if (prior_.spin_jitter_rad_s.norm() > 0 || prior_.learned) {
    spread.block<3, 3>(7, 7) = SpinPriorCovariance(x.segment<3>(3).normalized());
    spread.block<1, 3>(6, 7) = DragSpinCovariance();
    spread.block<3, 1>(7, 6) = DragSpinCovariance().transpose();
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
  // The state's covariance from the fixes' (independent) errors of covariance ca and cb.
  const auto from_fixes = [&](const Mat3& ca, const Mat3& cb) {
    StateMat p = StateMat::Zero();
    p.block<3, 3>(0, 0) = cb;
    p.block<3, 3>(0, 3) = cb / dt;
    p.block<3, 3>(3, 0) = cb / dt;
    const double var_k = drag_prior_sd_ * drag_prior_sd_;
    p.block<3, 3>(3, 3) = (ca + cb) / (dt * dt) + var_k * dv_dk * dv_dk.transpose();
    p.block<3, 1>(3, 6) = var_k * dv_dk;
    p.block<1, 3>(6, 3) = var_k * dv_dk.transpose();
    p(6, 6) = var_k;
    p.block<3, 3>(3, 3) += dv_ds * var_s * dv_ds.transpose();
    p.block<3, 3>(3, 7) = dv_ds * var_s;
    p.block<3, 3>(7, 3) = var_s * dv_ds.transpose();
    p.block<3, 3>(7, 7) = var_s;
    // A learned prior's correlation of the drag and the spin.
    const Eigen::RowVector3d cov_ks = DragSpinCovariance();
    p.block<1, 3>(6, 7) = cov_ks;
    p.block<3, 1>(7, 6) = cov_ks.transpose();
    const Mat3 cross = dv_dk * cov_ks * dv_ds.transpose();
    p.block<3, 3>(3, 3) += cross + cross.transpose();
    p.block<3, 1>(3, 6) += dv_ds * cov_ks.transpose();
    p.block<1, 3>(6, 3) = p.block<3, 1>(3, 6).transpose();
    p.block<3, 3>(3, 7) += dv_dk * cov_ks;
    p.block<3, 3>(7, 3) = p.block<3, 3>(3, 7).transpose();
    // What the half-step leaves out (the change of the acceleration over the step), as the
    // process noise of one step.
    const double q = options_.process_accel_sigma * options_.process_accel_sigma;
    p.block<3, 3>(3, 3) += q * dt * Mat3::Identity();
    return p;
  };
  p_ = from_fixes(a.covariance_m2, fix.covariance_m2);
  if (rig_) {
    // The position's error is the second fix's, the velocity's their difference over dt: their
    // parts through the consider parameters and through the extra states' errors follow alike
    // (the fixes took those at their priors: a fix errs by -(d fix / d extra) their error).
    RigMode& rig = *rig_;
    const Eigen::Index e = rig.extra.size();
    const Eigen::Index size = rig.size();
    const Eigen::MatrixXd dp = fix.consider;
    const Eigen::MatrixXd dv = (fix.consider - a.consider) / dt;
    const auto with_extra = [&](const StateMat& p10) {
      Eigen::MatrixXd p = Eigen::MatrixXd::Zero(size, size);
      p.topLeftCorner<kStateSize, kStateSize>() = p10;
      Eigen::MatrixXd r = Eigen::MatrixXd::Zero(size, e);
      r.topRows<3>() = -fix.extra;
      r.middleRows<3>(3) = -(fix.extra - a.extra) / dt;
      r.bottomRows(e).setIdentity();
      p += r * rig.extra_prior.asDiagonal() * r.transpose();
      return p;
    };
    rig.own = with_extra(p_);
    StateMat truth = from_fixes(a.random_m2, fix.random_m2);
    const Eigen::VectorXd& sv = rig.consider_variance;
    truth.block<3, 3>(0, 0) += dp * sv.asDiagonal() * dp.transpose();
    truth.block<3, 3>(0, 3) += dp * sv.asDiagonal() * dv.transpose();
    truth.block<3, 3>(3, 0) += dv * sv.asDiagonal() * dp.transpose();
    truth.block<3, 3>(3, 3) += dv * sv.asDiagonal() * dv.transpose();
    rig.truth = with_extra(truth);
    rig.with_consider = Eigen::MatrixXd::Zero(size, sv.size());
    rig.with_consider.topRows<3>() = dp * sv.asDiagonal();
    rig.with_consider.middleRows<3>(3) = dv * sv.asDiagonal();
    rig.extra.setZero();
    p_ = rig.truth.topLeftCorner<kStateSize, kStateSize>();
  }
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
  if (rig_) {
    RigMode& rig = *rig_;
    Eigen::MatrixXd big = Eigen::MatrixXd::Identity(rig.size(), rig.size());
    big.topLeftCorner<kStateSize, kStateSize>() = phi;
    Eigen::MatrixXd process = Eigen::MatrixXd::Zero(rig.size(), rig.size());
    process.topLeftCorner<kStateSize, kStateSize>() = noise;
    rig.own = big * rig.own * big.transpose() + process;
    rig.truth = big * rig.truth * big.transpose() + process;
    rig.with_consider = big * rig.with_consider;
    p_ = rig.truth.topLeftCorner<kStateSize, kStateSize>();
  }
  t_s_ = t_s;
}

bool CatchFilter::Update(double t_s, const std::vector<Measurement>& measurements) {
  if (rig_) return UpdateUnderBudget(t_s, measurements);
  struct InView {
    const Camera* camera;
    Measurement ideal;
    Mat3 r;         // covariance of (u, v, r) in ideal pixels
    double late_s;  // its exposure after t_s: the ball is at p + v late_s
  };
  std::vector<InView> seen;
  for (const Seen& v : Visible(measurements)) {
    const Camera& c = cameras_[static_cast<size_t>(v.camera)];
    seen.push_back({&c, v.ideal, MeasurementWeight(c, v.ideal).inverse(), v.offset_s});
  }
  if (seen.empty()) return false;
  if (!initialised_) {
    Reconstruction r = ReconstructFused(cameras_, measurements, prior_.object.radius_m);
    if (!r.ok()) return false;
    const bool staggered = std::any_of(seen.begin(), seen.end(),
                                       [](const InView& v) { return v.late_s != 0.0; }) ||
                           !first_measurements_.empty();
    if (staggered && first_ && t_s > first_->t_s) {
      // Both fixes again with each camera's exposure brought to its frame's time by the
      // chord's velocity.
      // The chord from the fixes, the fixes from the chord: each pass's chord error is the
      // last's times about the offsets over the frames' spacing.
      Fix first = *first_;
      Fix second(t_s, r.position_m, r.covariance_m2);
      for (int pass = 0; pass < 4; ++pass) {
        const double dt = t_s - first.t_s;
        const Vec3 chord = (second.position_m - first.position_m) / dt;
        // The velocity at each fix: the chord's, half a step of gravity and drag either way.
        const Vec3 half = 0.5 * dt * (gravity_ - drag_prior_ * chord.norm() * chord);
        const std::optional<Fix> a =
            StaggeredFix(first.t_s, first_measurements_, first.position_m, chord - half);
        const std::optional<Fix> b =
            StaggeredFix(t_s, measurements, second.position_m, chord + half);
        if (!a || !b) break;
        first = *a;
        second = *b;
      }
      r.position_m = second.position_m;
      r.covariance_m2 = second.covariance_m2;
      first_ = first;
    }
    if (Initialise(Fix(t_s, r.position_m, r.covariance_m2))) return true;
    // This frame is now the first fix.
    first_measurements_ = staggered ? measurements : std::vector<Measurement>();
    return false;
  }
  Predict(t_s);
  const StateVec prior_x = x_;
  const StateMat prior_p = p_;
  // Gate once, at the prediction: a camera whose innovation is a gross error is left out.
  std::vector<const InView*> used;
  for (const InView& s : seen) {
    Mat3 j;
    const Vec3 at = Ahead(prior_x, s.late_s);
    const auto h = PredictSphere(*s.camera, at, prior_.object.radius_m, &j);
    if (!h) continue;
    Eigen::Matrix<double, 3, 6> jp;  // d h / d (position, velocity)
    jp << j, j * s.late_s;
    const Vec3 innovation(s.ideal.center_px.x() - h->center_px.x(),
                          s.ideal.center_px.y() - h->center_px.y(),
                          s.ideal.radius_px - h->radius_px);
    const Mat3 cov = jp * prior_p.topLeftCorner<6, 6>() * jp.transpose() + s.r;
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
      const InView& s = *used[i];
      Mat3 j;
      const Vec3 at = Ahead(x, s.late_s);
      const auto h = PredictSphere(*s.camera, at, prior_.object.radius_m, &j);
      if (!h) {
        ok = false;
        break;
      }
      const auto row = static_cast<Eigen::Index>(3 * i);
      h_mat.block<3, 3>(row, 0) = j;
      h_mat.block<3, 3>(row, 3) = j * s.late_s;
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

Vec3 CatchFilter::Ahead(const StateVec& x, double late_s) const {
  if (late_s == 0.0) return x.head<3>();
  const Vec3 v = x.segment<3>(3);
  // To second order: a millisecond's gravity and drag is 5 um, more than the exact rig's sigma.
  return x.head<3>() + v * late_s + 0.5 * late_s * late_s * (gravity_ - x[6] * v.norm() * v);
}

std::optional<CatchFilter::Fix> CatchFilter::StaggeredFix(double t_s,
                                                           const std::vector<Measurement>& ms,
                                                           const Vec3& start,
                                                           const Vec3& velocity) const {
  // Gauss-Newton on the ball's position at t_s, each camera seeing it at p + v late.
  Vec3 p = start;
  Mat3 information = Mat3::Zero();
  const std::vector<Seen> seen = Visible(ms);
  for (int iter = 0; iter < 6; ++iter) {
    information.setZero();
    Vec3 gradient = Vec3::Zero();
    int used = 0;
    for (const Seen& s : seen) {
      const Camera& c = cameras_[static_cast<size_t>(s.camera)];
      Mat3 j;
      const Vec3 ahead = p + velocity * s.offset_s +
                         0.5 * s.offset_s * s.offset_s *
                             (gravity_ - drag_prior_ * velocity.norm() * velocity);
      const auto h = PredictSphere(c, ahead, prior_.object.radius_m, &j);
      if (!h) continue;
      const Mat3 w = MeasurementWeight(c, s.ideal);
      const Vec3 residual(s.ideal.center_px.x() - h->center_px.x(),
                          s.ideal.center_px.y() - h->center_px.y(), s.ideal.radius_px - h->radius_px);
      information += j.transpose() * w * j;
      gradient += j.transpose() * w * residual;
      ++used;
    }
    if (used == 0) return std::nullopt;
    const Vec3 step = information.ldlt().solve(gradient);
    if (!step.allFinite()) return std::nullopt;
    p += step;
    if (step.norm() < 1e-10) break;
  }
  return Fix(t_s, p, information.inverse());
}

bool CatchFilter::UpdatePosition(double t_s, const Vec3& position_m, const Mat3& covariance_m2) {
  if (!initialised_) {
    Fix fix(t_s, position_m, covariance_m2);
    fix.random_m2 = covariance_m2;
    if (rig_) {
      fix.consider = Eigen::MatrixXd::Zero(3, rig_->consider_variance.size());
      fix.extra = Eigen::MatrixXd::Zero(3, rig_->extra.size());
    }
    return Initialise(fix);
  }
  Predict(t_s);
  if (rig_) {
    // A position measured to covariance_m2, its errors white: the same update of both.
    RigMode& rig = *rig_;
    Eigen::MatrixXd h = Eigen::MatrixXd::Zero(3, rig.size());
    h.leftCols<3>() = Mat3::Identity();
    const Mat3 s = rig.own.topLeftCorner<3, 3>() + covariance_m2;
    const Eigen::MatrixXd k = rig.own.leftCols<3>() * s.inverse();
    Eigen::VectorXd ext(rig.size());
    ext << x_, rig.extra;
    ext += k * (position_m - x_.head<3>());
    const Eigen::MatrixXd a = Eigen::MatrixXd::Identity(rig.size(), rig.size()) - k * h;
    rig.own = a * rig.own * a.transpose() + k * covariance_m2 * k.transpose();
    rig.truth = a * rig.truth * a.transpose() + k * covariance_m2 * k.transpose();
    rig.with_consider = a * rig.with_consider;
    x_ = ext.head<kStateSize>();
    rig.extra = ext.tail(rig.extra.size());
    p_ = rig.truth.topLeftCorner<kStateSize, kStateSize>();
    ++frames_used_;
    return true;
  }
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

void CatchFilter::SetBudget(const RigBudget& budget) {
  THROWCAM_CHECK(!initialised_ && !first_, "a catch filter's budget is set before its frames");
  if (budget.IsIdeal()) {
    rig_.reset();
    return;
  }
  RigMode rig;
  rig.budget = budget;
  std::vector<double> consider;
  std::vector<double> extra_prior;
  if (budget.radius_sigma_m > 0) {
    rig.radius = 0;
    extra_prior.push_back(budget.radius_sigma_m * budget.radius_sigma_m);
  }
  for (size_t c = 0; c < cameras_.size(); ++c) {
    const CameraTolerance& t = budget.Of(static_cast<int>(c));
    rig.variances.push_back(SystematicVariances(DeviationVariances(t)));
    rig.offset.push_back(static_cast<int>(consider.size()));
    std::vector<int> active;
    for (int p = 0; p < kRigParams; ++p) {
      if (rig.variances.back()[p] <= 0) continue;
      active.push_back(p);
      consider.push_back(rig.variances.back()[p]);
    }
    rig.active.push_back(std::move(active));
    rig.clock.push_back(t.clock_sigma_s > 0 ? static_cast<int>(extra_prior.size()) : -1);
    if (t.clock_sigma_s > 0) extra_prior.push_back(t.clock_sigma_s * t.clock_sigma_s);
  }
  rig.consider_variance = Eigen::Map<const Eigen::VectorXd>(
      consider.data(), static_cast<Eigen::Index>(consider.size()));
  rig.extra_prior = Eigen::Map<const Eigen::VectorXd>(
      extra_prior.data(), static_cast<Eigen::Index>(extra_prior.size()));
  rig.extra = Eigen::VectorXd::Zero(rig.extra_prior.size());
  rig_ = std::move(rig);
}

double CatchFilter::radius_m() const {
  return rig_ ? rig_->RadiusM(prior_.object.radius_m) : prior_.object.radius_m;
}

std::vector<CatchFilter::Seen> CatchFilter::Visible(
    const std::vector<Measurement>& measurements) const {
  std::vector<Seen> seen;
  for (const Measurement& m : measurements) {
    if (!m.visible || m.touches_border || !(m.sigma_center_px > 0) || !(m.sigma_radius_px > 0)) {
      continue;
    }
    THROWCAM_CHECK(m.camera >= 0 && m.camera < static_cast<int>(cameras_.size()),
                   "measurement of camera", m.camera, "of", cameras_.size());
    const Camera& c = cameras_[static_cast<size_t>(m.camera)];
    seen.push_back({m.camera, ToIdealPixels(c, m), m.center_px.y(), m.time_offset_s});
  }
  return seen;
}

bool CatchFilter::RowsOf(const Seen& s, const StateVec& x, const Eigen::VectorXd& extra,
                         Rows* rows) const {
  const RigMode& rig = *rig_;
  const Camera& camera = cameras_[static_cast<size_t>(s.camera)];
  const CameraTolerance& tol = rig.budget.Of(s.camera);
  const Vec3 velocity = x.segment<3>(3);
  const int clock = rig.clock[static_cast<size_t>(s.camera)];
  // Where the ball was when the camera exposed its row: its clock's offset, its row's time.
  const double late = RowTimeS(camera.intrinsics, tol.readout_s, s.row_px) + s.offset_s +
                      (clock >= 0 ? extra[clock] : 0.0);
  const Vec3 at = Ahead(x, late);
  const double radius = rig.radius >= 0 ? prior_.object.radius_m + extra[rig.radius]
                                        : prior_.object.radius_m;
  const RigVector& variances = rig.variances[static_cast<size_t>(s.camera)];
  const std::optional<MeasurementSensitivity> sens =
      SensitivityOf(camera, at, radius, velocity, variances);
  const auto h = PredictSphere(camera, at, radius);
  if (!sens || !h) return false;
  const MeasurementCovariance c =
      BudgetCovariance(*sens, MeasurementWeight(camera, s.ideal).inverse(), tol, variances,
                       rig.budget.out_of_roundness_m, velocity);
  rows->h = Eigen::MatrixXd::Zero(3, rig.size());
  rows->h.leftCols<3>() = sens->position;
  rows->h.middleCols<3>(3) = sens->position * late;
  if (rig.radius >= 0) rows->h.col(kStateSize + rig.radius) = sens->radius;
  if (clock >= 0) rows->h.col(kStateSize + clock) = sens->position * velocity;
  // Its outline as that row's shutter deformed it.
  const Vec2 shape = RollingShutterOutlineOffset(*sens, tol.readout_s, velocity);
  rows->predicted = Vec3(h->center_px.x(), h->center_px.y() + shape.x(), h->radius_px + shape.y());
  rows->total = c.Total();
  rows->random = c.pixel + c.jitter + c.roundness;
  const std::vector<int>& active = rig.active[static_cast<size_t>(s.camera)];
  rows->consider.resize(3, static_cast<Eigen::Index>(active.size()));
  for (size_t j = 0; j < active.size(); ++j) {
    rows->consider.col(static_cast<Eigen::Index>(j)) = sens->rig.col(active[j]);
  }
  return true;
}

bool CatchFilter::BudgetFix(double t_s, const std::vector<Seen>& seen,
                            const std::vector<Measurement>& measurements, const Vec3& velocity,
                            Fix* fix) const {
  const Reconstruction start = ReconstructFused(cameras_, measurements, prior_.object.radius_m);
  if (!start.ok()) return false;
  const RigMode& rig = *rig_;
  // Gauss-Newton under the budget's weights from the pixel-weighted fix, the extra states at
  // their priors (their errors are the state's, kept apart).
  StateVec x = StateVec::Zero();
  x.head<3>() = start.position_m;
  x.segment<3>(3) = velocity;
  const Eigen::VectorXd extra = Eigen::VectorXd::Zero(rig.extra.size());
  const auto consider = static_cast<Eigen::Index>(rig.consider_variance.size());
  Mat3 a = Mat3::Zero();
  for (int iter = 0; iter < 4; ++iter) {
    a.setZero();
    Vec3 score = Vec3::Zero();
    for (const Seen& s : seen) {
      Rows r;
      if (!RowsOf(s, x, extra, &r)) return false;
      const Mat3 w = r.total.inverse();
      const Mat3 j = r.h.leftCols<3>();
      const Vec3 z(s.ideal.center_px.x(), s.ideal.center_px.y(), s.ideal.radius_px);
      a += j.transpose() * w * j;
      score += j.transpose() * w * (z - r.predicted);
    }
    const Vec3 step = a.ldlt().solve(score);
    x.head<3>() += step;
    if (step.norm() < 1e-10) break;
  }
  const Mat3 a_inv = a.inverse();
  Mat3 random = Mat3::Zero();
  Eigen::MatrixXd d_extra = Eigen::MatrixXd::Zero(3, rig.extra.size());
  Eigen::MatrixXd d = Eigen::MatrixXd::Zero(3, consider);
  for (const Seen& s : seen) {
    Rows r;
    if (!RowsOf(s, x, extra, &r)) return false;
    const Mat3 w = r.total.inverse();
    const Mat3 jtw = r.h.leftCols<3>().transpose() * w;
    random += jtw * r.random * jtw.transpose();
    d_extra += jtw * r.h.rightCols(rig.extra.size());
    d.middleCols(rig.offset[static_cast<size_t>(s.camera)], r.consider.cols()) += jtw * r.consider;
  }
  fix->t_s = t_s;
  fix->position_m = x.head<3>();
  fix->covariance_m2 = a_inv;
  fix->random_m2 = a_inv * random * a_inv;
  fix->consider = a_inv * d;
  fix->extra = a_inv * d_extra;
  return true;
}

bool CatchFilter::UpdateUnderBudget(double t_s, const std::vector<Measurement>& measurements) {
  const std::vector<Seen> seen = Visible(measurements);
  if (seen.empty()) return false;
  RigMode& rig = *rig_;
  if (!initialised_) {
    // The first fix, and at the second both again with the chord's velocity (the time terms
    // need the ball's motion).
    Fix fix(t_s, Vec3::Zero(), Mat3::Zero());
    if (!BudgetFix(t_s, seen, measurements, Vec3::Zero(), &fix)) return false;
    if (!first_ || !(t_s > first_->t_s)) {
      rig.first_seen = seen;
      return Initialise(fix);
    }
    const Vec3 chord = (fix.position_m - first_->position_m) / (t_s - first_->t_s);
    std::vector<Measurement> first_measurements;
    for (const Seen& s : rig.first_seen) {
      first_measurements.push_back(FromIdealPixels(cameras_[static_cast<size_t>(s.camera)], s.ideal));
    }
    Fix first(first_->t_s, Vec3::Zero(), Mat3::Zero());
    if (BudgetFix(first_->t_s, rig.first_seen, first_measurements, chord, &first)) first_ = first;
    if (!BudgetFix(t_s, seen, measurements, chord, &fix)) return false;
    return Initialise(fix);
  }
  Predict(t_s);
  const StateVec prior_x = x_;
  Eigen::VectorXd prior_ext(rig.size());
  prior_ext << prior_x, rig.extra;
  const Eigen::MatrixXd& own = rig.own;
  // Gate once, at the prediction, as without a budget.
  std::vector<const Seen*> used;
  for (const Seen& s : seen) {
    Rows r;
    if (!RowsOf(s, prior_x, rig.extra, &r)) continue;
    const Vec3 innovation = Vec3(s.ideal.center_px.x(), s.ideal.center_px.y(), s.ideal.radius_px) -
                            r.predicted;
    const Mat3 cov = r.h * own * r.h.transpose() + r.total;
    if (innovation.dot(cov.ldlt().solve(innovation)) > options_.outlier_chi2) continue;
    used.push_back(&s);
  }
  if (used.empty()) return false;
  const auto n = static_cast<Eigen::Index>(3 * used.size());
  const auto consider = static_cast<Eigen::Index>(rig.consider_variance.size());
  Eigen::MatrixXd h(n, rig.size()), total = Eigen::MatrixXd::Zero(n, n),
      random = Eigen::MatrixXd::Zero(n, n), hc = Eigen::MatrixXd::Zero(n, consider), gain;
  Eigen::VectorXd residual(n);
  Eigen::VectorXd x = prior_ext;
  for (int iter = 0; iter < options_.iterations; ++iter) {
    hc.setZero();
    bool ok = true;
    for (size_t i = 0; i < used.size(); ++i) {
      const Seen& s = *used[i];
      Rows r;
      if (!RowsOf(s, x.head<kStateSize>(), x.tail(rig.extra.size()), &r)) {
        ok = false;
        break;
      }
      const auto row = static_cast<Eigen::Index>(3 * i);
      h.middleRows<3>(row) = r.h;
      total.block<3, 3>(row, row) = r.total;
      random.block<3, 3>(row, row) = r.random;
      hc.block(row, rig.offset[static_cast<size_t>(s.camera)], 3, r.consider.cols()) = r.consider;
      residual.segment<3>(row) =
          Vec3(s.ideal.center_px.x(), s.ideal.center_px.y(), s.ideal.radius_px) - r.predicted;
    }
    if (!ok) break;
    // Iterated EKF, the budget's systematic errors taken as white for the gain.
    residual -= h * (prior_ext - x);
    const Eigen::MatrixXd s_mat = h * own * h.transpose() + total;
    gain = own * h.transpose() * s_mat.ldlt().solve(Eigen::MatrixXd::Identity(n, n));
    const Eigen::VectorXd next = prior_ext + gain * residual;
    const double step = (next - x).head<3>().norm();
    x = next;
    if (step < 1e-9) break;
  }
  if (gain.size() == 0) return false;
  // The error after the update: (I - K H) e + K (H_c c + n). Joseph forms, the true one with
  // the consider parameters' correlation.
  const Eigen::MatrixXd a = Eigen::MatrixXd::Identity(rig.size(), rig.size()) - gain * h;
  const Eigen::MatrixXd khc = gain * hc;
  const Eigen::MatrixXd cross = a * rig.with_consider * khc.transpose();
  rig.own = a * rig.own * a.transpose() + gain * total * gain.transpose();
  rig.truth = a * rig.truth * a.transpose() + gain * random * gain.transpose() +
              khc * rig.consider_variance.asDiagonal() * khc.transpose() + cross +
              cross.transpose();
  rig.with_consider = a * rig.with_consider + khc * rig.consider_variance.asDiagonal();
  x_ = x.head<kStateSize>();
  rig.extra = x.tail(rig.extra.size());
  p_ = rig.truth.topLeftCorner<kStateSize, kStateSize>();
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
    const Vec3 seen = o.position_m[i] + prior_.model_error.At(o.position_m[i]);
    filter.UpdatePosition(o.t_s[i], seen, sigma * sigma * Mat3::Identity());
  }
  return filter;
}

PredictedTrack EkfPredictor::Predict(const ObservedTrack& o,
                                     const std::vector<double>& future_t_s) const {
  const CatchFilter filter = Run(o);
  THROWCAM_CHECK(filter.initialised(), "the ekf needs two observed frames, got", o.frames());
  const CatchEstimate e = filter.Estimate();
  PredictedTrack out;
  for (double t : future_t_s) {
    const Vec3 p = filter.Propagate(e.state, t - e.t_s, nullptr).head<3>();
    out.future_m.push_back(p - prior_.model_error.At(p));
  }
  if (e.catch_m) out.catch_m = *e.catch_m - prior_.model_error.At(*e.catch_m);
  return out;
}

}  // namespace throwcam

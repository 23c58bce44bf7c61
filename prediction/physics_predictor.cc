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

// Weighted least squares of x(t) = p + v t + g t^2 / 2 per axis, t from the first frame.
Ballistic FitBallistic(const ObservedTrack& o, double gravity_m_s2) {
  THROWCAM_CHECK(o.frames() >= 2, "a ballistic fit needs 2 frames, got", o.frames());
  const Vec3 g(0, 0, -gravity_m_s2);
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

}  // namespace

std::vector<int> FrameOffsets(const std::vector<double>& t_s, double t0, double fps) {
  std::vector<int> out;
  for (double t : t_s) {
    const double frames = (t - t0) * fps;
    const double k = std::round(frames);
    THROWCAM_CHECK(std::abs(frames - k) < 1e-4 && k >= 0, "time", t,
                   "s is not on the frame clock (", fps, "fps from", t0, "s)");
    out.push_back(static_cast<int>(k));
  }
  return out;
}

PhysicsPredictor::PhysicsPredictor(FlightPrior prior, PhysicsOptions options)
    : prior_(std::move(prior)),
      options_(std::move(options)),
      integrator_(std::make_unique<CvodeIntegrator>()) {}

bool PhysicsPredictor::FitsDrag() const {
  return options_.drag == DragMode::kFit && prior_.drag_jitter > 0;
}

std::vector<Vec3> PhysicsPredictor::Positions(const Vec3& p, const Vec3& v, double c_d,
                                              const std::vector<int>& offsets) const {
  ObjectProperties object = prior_.object;
  object.drag_coefficient = std::max(c_d, 0.0);
  const FlightModel model = FlightModel::Make(object, prior_.environment, Vec3::Zero());
  CaptureOptions capture = prior_.capture;
  capture.frames = *std::max_element(offsets.begin(), offsets.end()) + 1;
  capture.catch_plane_y_m = p.y() + 1e6;  // the frames, wherever the plane is
  const Trajectory t = integrator_->Fly(model, p, v, capture, /*follow_to_plane=*/false);
  THROWCAM_CHECK(t.frames() == capture.frames, "flight ended after", t.frames(), "frames");
  std::vector<Vec3> out;
  for (int k : offsets) out.push_back(t.position_m[static_cast<size_t>(k)]);
  return out;
}

LaunchFit PhysicsPredictor::Fit(const ObservedTrack& o) const {
  THROWCAM_CHECK(o.frames() >= 3 && o.position_m.size() == o.t_s.size(), "observed frames",
                 o.frames());
  const std::vector<int> offsets = FrameOffsets(o.t_s, o.t_s[0], prior_.capture.fps);
  const bool fit_drag = FitsDrag();
  const int n_params = fit_drag ? 7 : 6;
  const int n_res = 3 * o.frames() + (fit_drag ? 1 : 0);
  const double c_d0 = prior_.object.drag_coefficient;
  const double sigma_cd = prior_.drag_jitter / std::sqrt(3.0);  // of the uniform jitter

  const Ballistic start = FitBallistic(o, prior_.environment.gravity_m_s2);
  Eigen::VectorXd theta(n_params);
  theta << start.position_m, start.velocity_m_s, Eigen::VectorXd::Constant(n_params - 6, c_d0);

  auto residuals = [&](const Eigen::VectorXd& x, std::vector<Vec3>* positions) {
    const double c_d = fit_drag ? x[6] : c_d0;
    *positions = Positions(x.segment<3>(0), x.segment<3>(3), c_d, offsets);
    Eigen::VectorXd r(n_res);
    for (size_t i = 0; i < offsets.size(); ++i) {
      r.segment<3>(static_cast<Eigen::Index>(3 * i)) =
          WeightOf(o, i) * ((*positions)[i] - o.position_m[i]);
    }
    if (fit_drag) r[n_res - 1] = (c_d - c_d0) / sigma_cd;
    return r;
  };

  std::vector<Vec3> positions;
  Eigen::VectorXd r = residuals(theta, &positions);
  double cost = r.squaredNorm();
  double lambda = 1e-3;
  LaunchFit fit;
  for (int it = 0; it < options_.max_iterations; ++it) {
    fit.iterations = it + 1;
    // Jacobian: the flight is translation invariant, so d x_i / d p0 = I exactly; velocity
    // and drag by forward differences.
    Eigen::MatrixXd jac = Eigen::MatrixXd::Zero(n_res, n_params);
    for (size_t i = 0; i < offsets.size(); ++i) {
      jac.block<3, 3>(static_cast<Eigen::Index>(3 * i), 0) =
          WeightOf(o, i) * Eigen::Matrix3d::Identity();
    }
    for (int j = 3; j < n_params; ++j) {
      const double h = j < 6 ? 1e-6 : 1e-5;
      Eigen::VectorXd x = theta;
      x[j] += h;
      std::vector<Vec3> shifted;
      jac.col(j) = (residuals(x, &shifted) - r) / h;
    }
    const Eigen::MatrixXd normal = jac.transpose() * jac;
    const Eigen::VectorXd gradient = jac.transpose() * r;
    bool accepted = false;
    Eigen::VectorXd step;
    while (lambda < 1e12) {
      Eigen::MatrixXd damped = normal;
      damped.diagonal() += lambda * normal.diagonal();
      step = damped.ldlt().solve(-gradient);
      const Eigen::VectorXd trial = theta + step;
      std::vector<Vec3> trial_positions;
      const Eigen::VectorXd trial_r = residuals(trial, &trial_positions);
      const double trial_cost = trial_r.squaredNorm();
      if (trial_cost <= cost) {
        theta = trial;
        r = trial_r;
        cost = trial_cost;
        lambda = std::max(lambda * 0.1, 1e-12);
        accepted = true;
        break;
      }
      lambda *= 10.0;
    }
    if (!accepted || step.cwiseAbs().maxCoeff() < 1e-11) break;
  }
  fit.position_m = theta.segment<3>(0);
  fit.velocity_m_s = theta.segment<3>(3);
  fit.drag_coefficient = fit_drag ? theta[6] : c_d0;
  fit.cost = cost;
  return fit;
}

PredictedTrack PhysicsPredictor::Predict(const ObservedTrack& o,
                                         const std::vector<double>& future_t_s) const {
  const LaunchFit fit = Fit(o);
  const std::vector<int> offsets = FrameOffsets(future_t_s, o.t_s[0], prior_.capture.fps);
  PredictedTrack out;
  out.future_m = Positions(fit.position_m, fit.velocity_m_s, fit.drag_coefficient, offsets);
  if (fit.position_m.y() < prior_.capture.catch_plane_y_m) {
    ObjectProperties object = prior_.object;
    object.drag_coefficient = std::max(fit.drag_coefficient, 0.0);
    const FlightModel model = FlightModel::Make(object, prior_.environment, Vec3::Zero());
    CaptureOptions capture = prior_.capture;
    capture.frames = 1;
    const Trajectory t = integrator_->Fly(model, fit.position_m, fit.velocity_m_s, capture);
    if (t.catch_event) out.catch_m = t.catch_event->position_m;
  }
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

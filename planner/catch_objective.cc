#include "planner/catch_objective.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "core/check.h"
#include "core/types.h"

namespace throwcam {

double ExpectedPlanarErrorNorm(const Mat3& covariance) {
  const Eigen::SelfAdjointEigenSolver<Mat3> eig(0.5 * (covariance + covariance.transpose()),
                                                Eigen::EigenvaluesOnly);
  const double a = std::max(0.0, eig.eigenvalues()[2]), b = std::max(0.0, eig.eigenvalues()[1]);
  if (!(a > 0)) return 0.0;
  // The mean over the circle of sqrt(a cos^2 + b sin^2) is (2 / pi) sqrt(a) E(k), k^2 = 1 - b/a
  // (E: the complete elliptic integral of the second kind).
  const double k = std::sqrt(std::max(0.0, 1.0 - b / a));
  return std::sqrt(M_PI / 2.0) * (2.0 / M_PI) * std::sqrt(a) * std::comp_ellint_2(k);
}

CatchObjective::CatchObjective(std::vector<Trajectory> throws, const FlightPrior& prior,
                               double radius_m, NoiseModel noise, int decision_frame,
                               double penalty_mm, SceneModel scene)
    : throws_(std::move(throws)),
      radius_m_(radius_m),
      noise_(std::move(noise)),
      scene_(std::move(scene)),
      decision_frame_(decision_frame),
      penalty_mm_(penalty_mm) {
  THROWCAM_CHECK(!throws_.empty(), "the objective needs at least one throw");
  THROWCAM_CHECK(decision_frame_ >= 2, "the decision needs two frames at least, not",
                 decision_frame_);
  const CatchFilter flight({}, prior);
  for (const Trajectory& t : throws_) {
    frames_ = std::max(frames_, t.frames());
    THROWCAM_CHECK(t.frames() >= 1, "a throw of no frames");
    const int n = std::min(decision_frame_, t.frames());
    const StateVec x0 = flight.NominalState(t.position_m.front(), t.velocity_m_s.front());
    const std::vector<double> times(t.t_s.begin(), t.t_s.begin() + n);
    CatchFilter::Sensitivity s = flight.FlightSensitivity(t.t_s.front(), x0, times);
    const StateMat prior_information = flight.PriorInformation(x0);
    models_.push_back({std::move(s.position), s.catch_point, prior_information,
                       prior_information * flight.LaunchSpread(x0) * prior_information});
  }
}

std::vector<CatchForecast> CatchObjective::Forecast(const std::vector<Camera>& cameras) const {
  std::vector<CatchForecast> out(throws_.size());
  for (size_t i = 0; i < throws_.size(); ++i) {
    const ThrowModel& m = models_[i];
    CatchForecast& f = out[i];
    StateMat frames_information = StateMat::Zero();
    for (size_t k = 0; k < m.position.size(); ++k) {
      double lost = 1.0;
      const auto information =
          PredictInformation(cameras, throws_[i].position_m[k], radius_m_, noise_, scene_, &lost);
      if (!information) {
        f.lost_frames += 1.0;
        continue;
      }
      f.lost_frames += lost;
      // The information a frame adds, if it is measured (1 - lost of the time).
      frames_information +=
          (1.0 - lost) * m.position[k].transpose() * *information * m.position[k];
    }
    f.error_mm = penalty_mm_;
    if (!m.catch_point) continue;
    const Eigen::LDLT<StateMat> ldlt(frames_information + m.prior_information);
    if (ldlt.info() != Eigen::Success || !(ldlt.vectorD().minCoeff() > 0)) continue;
    const Eigen::Matrix<double, kStateSize, 3> a = ldlt.solve(m.catch_point->transpose());
    const Mat3 c = a.transpose() * (frames_information + m.prior_error_information) * a;
    const double e = 1000.0 * ExpectedPlanarErrorNorm(c);
    if (!std::isfinite(e) || e >= penalty_mm_) continue;
    f.covariance_m2 = c;
    f.error_mm = e;
  }
  return out;
}

ObjectiveValue CatchObjective::Evaluate(const std::vector<Camera>& cameras) const {
  ObjectiveValue v;
  const double n = static_cast<double>(throws_.size());
  for (const CatchForecast& f : Forecast(cameras)) {
    v.total_mm += f.error_mm / n;
    v.lost_frames += f.lost_frames / n;
  }
  // The catch has no sub-trajectories: each is the whole (the grid's best per sub-trajectory
  // is then one placement, the catch's).
  v.sub_mm.fill(v.total_mm);
  v.sub_lost_frames.fill(v.lost_frames);
  return v;
}

}  // namespace throwcam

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

void CatchObjective::SetBudget(RigBudget budget) {
  budget_ = std::move(budget);
  real_ = !budget_.IsIdeal();
}

std::vector<CatchForecast> CatchObjective::BudgetForecast(const std::vector<Camera>& cameras) const {
  using Eigen::MatrixXd;
  // The batch's unknowns: the flight's state, the ball's radius and each camera's clock offset
  // (those with a tolerance; the filter estimates them alike).
  const double sr = budget_.radius_sigma_m;
  std::vector<CameraTolerance> tolerance;
  std::vector<RigVector> variances;
  std::vector<int> clock_of;
  std::vector<double> prior;  // of the nuisances after the state
  std::vector<ErrorSource> prior_source;
  if (sr > 0) {
    prior.push_back(sr * sr);
    prior_source.push_back(ErrorSource::kObject);
  }
  for (const Camera& c : cameras) {
    tolerance.push_back(budget_.Named(c.name));
    variances.push_back(DeviationVariances(tolerance.back()));
    const double sc = tolerance.back().clock_sigma_s;
    clock_of.push_back(sc > 0 ? static_cast<int>(prior.size()) : -1);
    if (sc > 0) {
      prior.push_back(sc * sc);
      prior_source.push_back(ErrorSource::kTime);
    }
  }
  const auto n = static_cast<Eigen::Index>(kStateSize + prior.size());
  std::vector<CatchForecast> out(throws_.size());
  for (size_t i = 0; i < throws_.size(); ++i) {
    const ThrowModel& m = models_[i];
    CatchForecast& f = out[i];
    MatrixXd information = MatrixXd::Zero(n, n);
    std::array<MatrixXd, 3> noise{MatrixXd::Zero(n, n), MatrixXd::Zero(n, n), MatrixXd::Zero(n, n)};
    std::vector<MatrixXd> systematic(cameras.size(), MatrixXd::Zero(n, kRigParams));
    for (size_t k = 0; k < m.position.size(); ++k) {
      double lost = 1.0;
      int seeing = 0;
      Mat3 xx = Mat3::Zero();
      std::vector<BudgetedContribution> views;
      for (size_t c = 0; c < cameras.size(); ++c) {
        views.push_back(BudgetedContributionOf(
            cameras[c], static_cast<int>(c), throws_[i].position_m[k], throws_[i].velocity_m_s[k],
            radius_m_, noise_, scene_, tolerance[c], variances[c], budget_.out_of_roundness_m));
        const BudgetedContribution& b = views.back();
        lost *= 1.0 - b.detect_probability;
        if (!b.measured) continue;
        ++seeing;
        xx += b.view.jacobian.leftCols<3>().transpose() * b.view.weight * b.view.jacobian.leftCols<3>();
      }
      bool seen = seeing > 0;
      if (seen) {
        Eigen::SelfAdjointEigenSolver<Mat3> eig(xx);
        seen = eig.eigenvalues()[0] > 1e-12 * eig.eigenvalues()[2];
      }
      if (!seen) {
        f.lost_frames += 1.0;
        continue;
      }
      f.lost_frames += lost;
      const double p = 1.0 - lost;  // the frame counts when it is measured
      for (size_t c = 0; c < views.size(); ++c) {
        if (!views[c].measured) continue;
        const BudgetedView& v = views[c].view;
        // d z / d (state, nuisances): the position through the flight's sensitivity.
        MatrixXd j = MatrixXd::Zero(3, n);
        j.leftCols<kStateSize>() = v.jacobian.leftCols<3>() * m.position[k];
        if (sr > 0) j.col(kStateSize) = v.jacobian.col(3);
        if (clock_of[c] >= 0) j.col(kStateSize + clock_of[c]) = v.jacobian.col(4);
        const MatrixXd jtw = j.transpose() * v.weight;
        information += p * jtw * j;
        for (size_t r = 0; r < 3; ++r) noise[r] += p * jtw * v.random[r] * jtw.transpose();
        systematic[c] += p * jtw * v.systematic;
      }
    }
    f.error_mm = penalty_mm_;
    if (!m.catch_point) continue;
    // The priors: the launch distribution's on the flight, the tolerances' on the nuisances.
    MatrixXd priors = MatrixXd::Zero(n, n);
    priors.topLeftCorner<kStateSize, kStateSize>() = m.prior_information;
    for (size_t j = 0; j < prior.size(); ++j) {
      const auto at = static_cast<Eigen::Index>(kStateSize + j);
      priors(at, at) = 1.0 / prior[j];
    }
    // The scores' covariance by source (the nuisances' priors: their own errors).
    std::array<MatrixXd, kErrorSources> scores;
    scores.fill(MatrixXd::Zero(n, n));
    const auto at = [&](ErrorSource source) -> MatrixXd& {
      return scores[static_cast<size_t>(source)];
    };
    at(ErrorSource::kPixelNoise) += noise[0];
    at(ErrorSource::kTime) += noise[1];
    at(ErrorSource::kObject) += noise[2];
    for (size_t j = 0; j < prior.size(); ++j) {
      const auto a = static_cast<Eigen::Index>(kStateSize + j);
      at(prior_source[j])(a, a) += 1.0 / prior[j];
    }
    for (size_t c = 0; c < cameras.size(); ++c) {
      for (int par = 0; par < kRigParams; ++par) {
        const double var = variances[c][par];
        if (var <= 0 || par == kRigClock) continue;
        const Eigen::VectorXd col = systematic[c].col(par);
        at(SourceOf(static_cast<RigParam>(par))) += var * col * col.transpose();
      }
    }
    MatrixXd flight_scores = MatrixXd::Zero(n, n);
    flight_scores.topLeftCorner<kStateSize, kStateSize>() = m.prior_error_information;
    const Eigen::LDLT<MatrixXd> ldlt(information + priors);
    if (ldlt.info() != Eigen::Success || !(ldlt.vectorD().minCoeff() > 0)) continue;
    MatrixXd g = MatrixXd::Zero(3, n);
    g.leftCols<kStateSize>() = *m.catch_point;
    const MatrixXd a = ldlt.solve(g.transpose());
    Mat3 c = Mat3::Zero();
    for (size_t src = 0; src < scores.size(); ++src) {
      f.by_source[src] = a.transpose() * scores[src] * a;
      c += f.by_source[src];
    }
    f.flight = a.transpose() * flight_scores * a;
    c += f.flight;
    const double e = 1000.0 * ExpectedPlanarErrorNorm(c);
    if (!std::isfinite(e) || e >= penalty_mm_) continue;
    f.covariance_m2 = c;
    f.error_mm = e;
  }
  return out;
}

std::vector<CatchForecast> CatchObjective::Forecast(const std::vector<Camera>& cameras) const {
  if (real_) return BudgetForecast(cameras);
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
    f.by_source[static_cast<size_t>(ErrorSource::kPixelNoise)] =
        a.transpose() * frames_information * a;
    f.flight = a.transpose() * m.prior_error_information * a;
    const Mat3 c = f.by_source[static_cast<size_t>(ErrorSource::kPixelNoise)] + f.flight;
    const double e = 1000.0 * ExpectedPlanarErrorNorm(c);
    if (!std::isfinite(e) || e >= penalty_mm_) continue;
    f.covariance_m2 = c;
    f.error_mm = e;
  }
  return out;
}

ErrorBreakdown CatchObjective::Breakdown(const std::vector<Camera>& cameras) const {
  ErrorBreakdown out;
  std::array<double, kErrorSources> variance{};
  double flight = 0.0;
  const double n = static_cast<double>(throws_.size());
  for (const CatchForecast& f : Forecast(cameras)) {
    if (!f.covariance_m2) continue;
    for (size_t s = 0; s < static_cast<size_t>(kErrorSources); ++s) {
      out.mm[s] += 1000.0 * ExpectedPlanarErrorNorm(f.by_source[s]) / n;
      variance[s] += f.by_source[s].trace();
    }
    out.flight_mm += 1000.0 * ExpectedPlanarErrorNorm(f.flight) / n;
    flight += f.flight.trace();
  }
  double total = flight;
  for (double v : variance) total += v;
  if (total > 0) {
    for (size_t s = 0; s < static_cast<size_t>(kErrorSources); ++s) out.share[s] = variance[s] / total;
    out.flight_share = flight / total;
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

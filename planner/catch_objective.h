// The catch-point objective (planner.objective: catch): how well a camera set lets the robot
// know where the ball will cross its plane by the frame at which it must commit
// (planner.decision_frame). Per throw, the Fisher information of the launch state (position,
// velocity, drag, spin) is the launch distribution's prior plus, over the frames up to the
// decision, each frame's position information (the analytic error model's inverse covariance,
// weighted by the chance the frame is measured) pulled back through the flight's sensitivity
// d p(t_k) / d x_0. The catch point's covariance is G I^-1 G^T with G = d c / d x_0 (with the
// filter's prior wider than the launch's own spread, as where the drag does not vary, the
// error is G I^-1 (F + L S L) I^-1 G^T: F the frames' information, L the prior's, S the
// spread's; I^-1 when S = L^-1). The
// sensitivities depend on the flight, not on the cameras: computed once per throw, so the
// objective stays analytic and fast. It is the Cramer-Rao bound the online estimator
// (prediction/catch_filter.h) reaches.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "planner/objective.h"
#include "prediction/catch_filter.h"

namespace throwcam {

// One throw's forecast: the catch point's covariance at the decision (empty: the cameras see
// too little of the flight to estimate it, or it does not reach the plane) and the frames up to
// the decision the model expects lost.
struct CatchForecast {
  std::optional<Mat3> covariance_m2;
  double lost_frames = 0.0;
  // E|e| of the catch point's error (the plane's two axes), capped at the penalty.
  double error_mm = 0.0;
  // Its covariance by source (ErrorSource order), and the launch distribution's own part.
  std::array<Mat3, kErrorSources> by_source{Mat3::Zero(), Mat3::Zero(), Mat3::Zero(), Mat3::Zero(),
                                            Mat3::Zero()};
  Mat3 flight = Mat3::Zero();
};

class CatchObjective : public Objective {
 public:
  // `decision_frame`: the frames observed (1-based count, at least 2) before the robot commits.
  // A throw whose catch point cannot be estimated counts `penalty_mm`.
  CatchObjective(std::vector<Trajectory> throws, const FlightPrior& prior, double radius_m,
                 NoiseModel noise, int decision_frame, double penalty_mm, SceneModel scene = {});

  // total_mm (and each sub_mm): the mean over the throws of the catch point's expected error
  // E|e|; lost_frames: those up to the decision.
  ObjectiveValue Evaluate(const std::vector<Camera>& cameras) const override;
  std::vector<CatchForecast> Forecast(const std::vector<Camera>& cameras) const;
  ErrorBreakdown Breakdown(const std::vector<Camera>& cameras) const override;
  // A real rig's budget (rig.h): the frames' measurements weighted under it, the ball's radius
  // a state beside the flight's (prior: its tolerance), and the catch point's covariance with
  // each camera's systematic deviation correlated over the frames it sees (error_budget.h's
  // terms, pulled back through the flight). An ideal budget is the objective without one.
  void SetBudget(RigBudget budget);
  const std::vector<Trajectory>& throws() const override { return throws_; }
  int frames() const override { return frames_; }
  int decision_frame() const { return decision_frame_; }

 private:
  using Sensitivity = Eigen::Matrix<double, 3, kStateSize>;
  struct ThrowModel {
    std::vector<Sensitivity> position;  // frames 0 .. decision - 1
    std::optional<Sensitivity> catch_point;
    StateMat prior_information;
    StateMat prior_error_information;  // L S L
  };
  std::vector<CatchForecast> BudgetForecast(const std::vector<Camera>& cameras) const;

  std::vector<Trajectory> throws_;
  std::vector<ThrowModel> models_;
  RigBudget budget_;
  bool real_ = false;
  double radius_m_;
  NoiseModel noise_;
  SceneModel scene_;
  int decision_frame_;
  double penalty_mm_;
  int frames_ = 0;
};

// E|e| of a Gaussian error in a plane: e ~ N(0, S), S's two non-zero eigenvalues (any third
// direction has none): sqrt(pi / 2) times the mean over the circle of sqrt(u^T S u), in closed
// form through the complete elliptic integral of the second kind.
double ExpectedPlanarErrorNorm(const Mat3& covariance);

}  // namespace throwcam

// The physics predictor: fit the launch state (position and velocity at the first observed
// frame), the drag coefficient where the study varies it and the spin's lift where the study
// has one (the spin state s of dynamics/flight_sensitivity.h, with the launch distribution's
// prior), to the observed positions by weighted least squares through the flight model
// (Levenberg-Marquardt; the Jacobian from CVODES forward sensitivities), then fly the fitted
// state on to the future frames and the catch plane in the same flight.
// And the drag-free baseline the literature uses: the ballistic parabola with known gravity,
// fitted in closed form.
#pragma once

#include <memory>
#include <optional>

#include "dynamics/cvode_integrator.h"
#include "dynamics/flight_sensitivity.h"
#include "dynamics/model_error.h"
#include "dynamics/object.h"
#include "dynamics/trajectory.h"
#include "prediction/prediction_options.h"
#include "prediction/predictor.h"

namespace throwcam {

// What the predictors know about the world: the object (its nominal drag), the air, the frame
// clock and the catch plane.
struct FlightPrior {
  ObjectProperties object;
  Environment environment;
  CaptureOptions capture;
  double drag_jitter = 0.0;               // +/- half-width of the drag coefficient between throws
  Vec3 spin_rad_s = Vec3::Zero();         // the nominal launch's spin
  Vec3 spin_jitter_rad_s = Vec3::Zero();  // +/- per component between throws
  // A prior on the drag coefficient and the lift's spin state learned from recorded flights
  // (the whole-flight fits of `identify`, s_i = L_i / k_L): the mean and covariance of
  // (C_d, s) over them, the two correlated as the flights make them, in place of the uniform
  // jitters' (drag_jitter about object.drag_coefficient, the spin's).
  struct Learned {
    Vec4 mean = Vec4::Zero();                     // C_d, s
    Eigen::Matrix4d covariance = Eigen::Matrix4d::Identity();
  };
  std::optional<Learned> learned;
  // The model's error field learned from recorded flights (identify): physics and ekf add it
  // to what they observe and take it off what they predict. Empty: none.
  FlightModelError model_error;
};

// The lift's spin state s = w / |w x v^| for the launch distribution's nominal spin w along
// `along` (0 when it has none across it), and s's prior covariance: where the spin varies, a
// unit vector each way around the velocity (variance 1/2 across, 1 along, where only the
// velocity's turn sees it); where it does not, nearly none. With a learned prior, its mean and
// covariance.
Vec3 NominalSpinState(const FlightPrior& prior, const Vec3& along);
Mat3 SpinPriorCovariance(const FlightPrior& prior, const Vec3& along);

struct LaunchFit {
  Vec3 position_m = Vec3::Zero();  // at the first observed frame
  Vec3 velocity_m_s = Vec3::Zero();
  double drag_coefficient = 0.0;
  Vec3 spin_state = Vec3::Zero();  // s (0 without lift)
  int iterations = 0;
  // Weighted sum of squared residuals (+ the priors'); after a last step taken unchecked (too
  // small to need a flight), as the linearisation predicts it.
  double cost = 0.0;
};

class PhysicsPredictor : public Predictor {
 public:
  PhysicsPredictor(FlightPrior prior, PhysicsOptions options);
  std::string name() const override { return "physics"; }
  LaunchFit Fit(const ObservedTrack& observed) const;
  PredictedTrack Predict(const ObservedTrack& observed,
                         const std::vector<double>& future_t_s) const override;

 private:
  bool FitsDrag() const;
  bool FitsSpin() const;
  LiftingFlight Model(double c_d, const Vec3& spin_state) const;

  FlightPrior prior_;
  PhysicsOptions options_;
  double drag_per_cd_ = 0.0;  // k per unit of C_d
  double lift_per_m_ = 0.0;   // k_L of the study's C_L
  std::unique_ptr<SensitivityIntegrator> integrator_;
};

class ParabolaPredictor : public Predictor {
 public:
  explicit ParabolaPredictor(FlightPrior prior) : prior_(std::move(prior)) {}
  std::string name() const override { return "parabola"; }
  PredictedTrack Predict(const ObservedTrack& observed,
                         const std::vector<double>& future_t_s) const override;

 private:
  FlightPrior prior_;
};

// The times of `t_s` since `t0` (t0 <= each): when every one lies on the capture's frame clock
// (to 1e-4 of a frame), exactly k / fps, the simulation's frame times; otherwise the stamps
// as they are (a real capture's: jittered, with frames dropped).
std::vector<double> FlightTimes(const std::vector<double>& t_s, double t0, double fps);

}  // namespace throwcam

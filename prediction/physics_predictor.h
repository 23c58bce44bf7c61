// The physics predictor: fit the launch state (position and velocity at the first observed
// frame) and, optionally, the drag coefficient to the observed positions by weighted least
// squares through the CVODE flight model (Levenberg-Marquardt, forward-difference Jacobian),
// then fly the fitted state on to the future frames and the catch plane.
// And the drag-free baseline the literature uses: the ballistic parabola with known gravity,
// fitted in closed form.
#pragma once

#include <memory>

#include "dynamics/cvode_integrator.h"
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
  double drag_jitter = 0.0;  // +/- half-width of the drag coefficient between throws
  Vec3 spin_rad_s = Vec3::Zero();         // the nominal launch's spin
  Vec3 spin_jitter_rad_s = Vec3::Zero();  // +/- per component between throws
};

struct LaunchFit {
  Vec3 position_m = Vec3::Zero();  // at the first observed frame
  Vec3 velocity_m_s = Vec3::Zero();
  double drag_coefficient = 0.0;
  int iterations = 0;
  double cost = 0.0;  // weighted sum of squared residuals (+ the drag prior's)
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
  // Positions at t0 + offsets[i] / fps of the flight from (p, v) at t0 with drag c_d.
  std::vector<Vec3> Positions(const Vec3& p, const Vec3& v, double c_d,
                              const std::vector<int>& offsets) const;

  FlightPrior prior_;
  PhysicsOptions options_;
  std::unique_ptr<CvodeIntegrator> integrator_;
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

// Frame offsets of `t_s` from `t0` on the capture's frame clock; throws Error when a time is
// off the clock.
std::vector<int> FrameOffsets(const std::vector<double>& t_s, double t0, double fps);

}  // namespace throwcam

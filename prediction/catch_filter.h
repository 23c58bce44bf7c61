// The online catch-point estimator: an iterated extended Kalman filter whose state is the
// ball's position, velocity and drag (k = rho C_d A / 2m), updated frame by frame with each
// camera's raw measurement (centre and radius, in the camera's pixels, with the error model's
// sigma) or with a reconstructed position and its covariance. After every frame it gives the
// catch point (where the flight crosses the catch plane), the catch time and their covariance,
// propagated through the flight's sensitivity to the state.
//
// Process model: p' = v, v' = g - k |v| v, k constant, integrated by classical RK4 (the state
// transition matrix alongside, from the variational equations), with white acceleration noise
// for what the model leaves out (spin's lift, air). Iterated update (Gauss-Newton on the
// measurement's nonlinearity). Initialised from the first two frames that reconstruct, with
// the drag's prior from the study's launch distribution (nominal C_d, +/- its jitter).
#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "core/types.h"
#include "dynamics/flight_model.h"
#include "imaging/camera.h"
#include "imaging/measurement.h"
#include "prediction/physics_predictor.h"

namespace throwcam {

using Vec7 = Eigen::Matrix<double, 7, 1>;
using Mat7 = Eigen::Matrix<double, 7, 7>;

struct CatchFilterOptions {
  // White acceleration noise (spectral density q^2: velocity variance q^2 dt per step) for what
  // the drag model leaves out. 0 when it leaves out nothing (still air, no spin): even 2e-4
  // m/s^2 makes the filter's covariance twice the errors after 12 frames of three cameras.
  double process_accel_sigma = 0.0;
  int rk4_steps_per_frame = 4;
  int iterations = 4;              // of the iterated update
  double outlier_chi2 = 50.0;      // a camera's measurement this far off is left out
  double catch_step_s = 1.0 / 120;  // RK4 step when flying on to the catch plane
};

struct CatchEstimate {
  double t_s = 0.0;   // the time of the last frame used
  Vec7 state = Vec7::Zero();  // p (m), v (m/s), k (1/m)
  Mat7 covariance = Mat7::Zero();
  // Where the flight crosses the catch plane, when it does within 10 s; its covariance (the y
  // row and column are 0: the plane fixes it) and the crossing time with its variance.
  std::optional<Vec3> catch_m;
  Mat3 catch_covariance_m2 = Mat3::Zero();
  double catch_t_s = 0.0;
  double catch_t_variance_s2 = 0.0;
  int frames_used = 0;
};

class CatchFilter {
 public:
  CatchFilter(std::vector<Camera> cameras, const FlightPrior& prior, CatchFilterOptions options = {});

  // One frame set: a measurement per camera (any may be missing or invisible). False while the
  // filter waits for its second reconstructable frame, and for a frame nothing measured.
  bool Update(double t_s, const std::vector<Measurement>& measurements);
  // One reconstructed position with its covariance (a track.csv's row), for recordings whose
  // raw measurements are gone.
  bool UpdatePosition(double t_s, const Vec3& position_m, const Mat3& covariance_m2);

  bool initialised() const { return initialised_; }
  // The state at the last frame and the catch point from it. Precondition: initialised().
  CatchEstimate Estimate() const;
  // The same from any state at t_s with covariance p.
  CatchEstimate CatchFrom(double t_s, const Vec7& x, const Mat7& p) const;

  // The flight model's propagation (exposed for tests): the state dt later and the state
  // transition matrix d x(t + dt) / d x(t).
  Vec7 Propagate(const Vec7& x, double dt, Mat7* transition) const;

 private:
  struct Fix {
    double t_s;
    Vec3 position_m;
    Mat3 covariance_m2;
  };
  bool Initialise(const Fix& fix);
  void Predict(double t_s);
  Vec7 Derivative(const Vec7& x) const;
  Mat7 DerivativeJacobian(const Vec7& x) const;

  std::vector<Camera> cameras_;
  FlightPrior prior_;
  CatchFilterOptions options_;
  Vec3 gravity_ = Vec3::Zero();
  double drag_prior_ = 0.0;      // k
  double drag_prior_sd_ = 0.0;
  std::optional<Fix> first_;
  bool initialised_ = false;
  double t_s_ = 0.0;
  Vec7 x_ = Vec7::Zero();
  Mat7 p_ = Mat7::Zero();
  int frames_used_ = 0;
};

// The filter as a predictor of the dataset's kind (observed reconstructed positions, their
// per-axis sigma): fed frame by frame, then flown on to the future frames and the plane.
class EkfPredictor : public Predictor {
 public:
  EkfPredictor(FlightPrior prior, CatchFilterOptions options = {})
      : prior_(std::move(prior)), options_(options) {}
  std::string name() const override { return "ekf"; }
  PredictedTrack Predict(const ObservedTrack& observed,
                         const std::vector<double>& future_t_s) const override;
  // The filter after the observed frames (initialised when two had a position).
  CatchFilter Run(const ObservedTrack& observed) const;

 private:
  FlightPrior prior_;
  CatchFilterOptions options_;
};

}  // namespace throwcam

// The online catch-point estimator: an iterated extended Kalman filter whose state is the
// ball's position, velocity, drag (k = rho C_d A / 2m) and the direction of its Magnus lift
// (where the study's C_L is not 0; the spin's rate does not matter to the lift's size in the
// flight model), updated frame by frame with each
// camera's raw measurement (centre and radius, in the camera's pixels, with the error model's
// sigma) or with a reconstructed position and its covariance. After every frame it gives the
// catch point (where the flight crosses the catch plane), the catch time and their covariance,
// propagated through the flight's sensitivity to the state.
//
// Process model: p' = v, v' = g - k |v| v + k_L |v| (s x v), k and s constant (s: the spin
// scaled so that |s x v^| = 1 at the start), integrated by classical RK4 (the state
// transition matrix alongside, from the variational equations), with white acceleration noise
// for what the model leaves out (spin's lift, air). Iterated update (Gauss-Newton on the
// measurement's nonlinearity). Initialised from the first two frames that reconstruct, with
// the drag's prior from the study's launch distribution (nominal C_d, +/- its jitter).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "core/types.h"
#include "dynamics/flight_model.h"
#include "imaging/camera.h"
#include "imaging/measurement.h"
#include "imaging/rig.h"
#include "prediction/physics_predictor.h"

namespace throwcam {

// p (3), v (3), k (drag per metre), s (3: the spin w scaled to |s x v^| = 1, which sets the
// Magnus lift's direction; its size is the study's C_L's).
constexpr int kStateSize = 10;
using StateVec = Eigen::Matrix<double, kStateSize, 1>;
using StateMat = Eigen::Matrix<double, kStateSize, kStateSize>;

struct CatchFilterOptions {
  // White acceleration noise (spectral density q^2: velocity variance q^2 dt per step) for what
  // the drag model leaves out. 0 when it leaves out nothing (still air, no spin): even 2e-4
  // m/s^2 makes the filter's covariance twice the errors after 12 frames of three cameras.
  double process_accel_sigma = 0.0;
  // With a Magnus lift, this share of its size (k_L |v|^2) is added to that noise: the
  // filter's lift is linear in the spin, the flight model's is not. 0.01 keeps the catch
  // point's NEES within its chi-square bounds on 93-96 % of spinning throws at frames 6 and
  // 12 (median 1.05-1.16 against the chi-square's 1.39); 0.05 makes it twice too cautious.
  double lift_model_share = 0.01;
  int rk4_steps_per_frame = 4;
  int iterations = 4;               // of the iterated update
  double outlier_chi2 = 50.0;       // a camera's measurement this far off is left out
  double catch_step_s = 1.0 / 120;  // RK4 step when flying on to the catch plane
};

struct CatchEstimate {
  double t_s = 0.0;                   // the time of the last frame used
  StateVec state = StateVec::Zero();  // p (m), v (m/s), k (1/m), s
  StateMat covariance = StateMat::Zero();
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
  CatchFilter(std::vector<Camera> cameras, const FlightPrior& prior,
              CatchFilterOptions options = {});

  // One frame set: a measurement per camera (any may be missing or invisible). False while the
  // filter waits for its second reconstructable frame, and for a frame nothing measured.
  bool Update(double t_s, const std::vector<Measurement>& measurements);
  // One reconstructed position with its covariance (a track.csv's row), for recordings whose
  // raw measurements are gone.
  bool UpdatePosition(double t_s, const Vec3& position_m, const Mat3& covariance_m2);

  // A real rig's budget (rig.h), by camera index. Each measurement is then weighted by its
  // covariance under it, the ball's radius is a state beside the flight's (its tolerance its
  // prior), and the error's true covariance is kept with every camera's deviation as a
  // "consider" parameter (Schmidt): its correlation over the frames a camera sees is what a
  // filter that took it for white noise would miss. The gains are those of that filter (the
  // reconstruction's weighting, which the catch objective forecasts); covariance() and the
  // catch point's are the true ones, which hold on a drawn rig. An ideal budget changes
  // nothing. Call before the first Update.
  void SetBudget(const RigBudget& budget);
  // The ball's radius as estimated (the prior's without a budget).
  double radius_m() const;

  bool initialised() const { return initialised_; }
  // The state at the last frame used, its covariance and time (Estimate() without the flight
  // on to the plane).
  const StateVec& state() const { return x_; }
  const StateMat& covariance() const { return p_; }
  double t_s() const { return t_s_; }
  // The state at the last frame and the catch point from it. Precondition: initialised().
  CatchEstimate Estimate() const;
  // The same from any state at t_s with covariance p.
  CatchEstimate CatchFrom(double t_s, const StateVec& x, const StateMat& p) const;

  // The flight model's propagation (exposed for tests): the state dt later and the state
  // transition matrix d x(t + dt) / d x(t).
  StateVec Propagate(const StateVec& x, double dt, StateMat* transition) const;

  // A throw's state at the launch distribution's nominal drag and spin: position and velocity
  // as given (a frame's truth), k the prior's, s the nominal spin's (as the filter starts).
  StateVec NominalState(const Vec3& position_m, const Vec3& velocity_m_s) const;
  // What the launch distribution alone knows of a throw's state: no information on its
  // position and velocity, the drag's and the spin's prior (their inverse covariances).
  StateMat PriorInformation(const StateVec& x) const;
  // The covariance of the drag k with the spin state s under a learned prior (0 without).
  Eigen::RowVector3d DragSpinCovariance() const;
  // The launch distribution's own spread of the drag and the spin (their covariance; 0 where
  // they do not vary, where the filter's prior keeps a floor): what the prior's error really is.
  StateMat LaunchSpread(const StateVec& x) const;
  // The flight from x at t_s: d p(times[i]) / d x for each of `times` (>= t_s, increasing),
  // and d c / d x of the catch point c (empty when the flight does not reach the plane). The
  // catch objective's sensitivities: they depend on the flight, not on the cameras.
  struct Sensitivity {
    std::vector<Eigen::Matrix<double, 3, kStateSize>> position;
    std::optional<Eigen::Matrix<double, 3, kStateSize>> catch_point;  // y row 0
  };
  Sensitivity FlightSensitivity(double t_s, const StateVec& x,
                                const std::vector<double>& times) const;

 private:
  struct Fix {
    Fix(double t, const Vec3& p, const Mat3& c) : t_s(t), position_m(p), covariance_m2(c) {}
    double t_s;
    Vec3 position_m;
    Mat3 covariance_m2;  // as the filter takes it (under a budget: its errors as white)
    // Under a budget: the part of the error that is random, its sensitivity to the consider
    // parameters, and to the extra states' errors (d fix / d extra, the fix having taken them
    // at their priors).
    Mat3 random_m2 = Mat3::Zero();
    Eigen::MatrixXd consider;
    Eigen::MatrixXd extra;
  };
  // A measurement seen, in ideal pixels, with the row it was taken in.
  struct Seen {
    int camera;
    Measurement ideal;
    double row_px;
    double offset_s;  // its exposure after the frame set's time
  };
  // The budget's state: the extra states (the radius where it has a tolerance, each clock's
  // offset where it has one), the consider parameters and the covariances over both.
  struct RigMode {
    RigBudget budget;
    std::vector<RigVector> variances;      // per camera: its systematic deviations' (no clock)
    std::vector<std::vector<int>> active;  // per camera: its deviations with a variance
    std::vector<int> offset;               // per camera: where they start among the consider
    std::vector<int> clock;                // per camera: its clock among the extra (-1: none)
    int radius = -1;                       // the radius among the extra (-1: taken as known)
    Eigen::VectorXd consider_variance;
    Eigen::VectorXd extra;        // the extra states (the radius as its error from the prior's)
    Eigen::VectorXd extra_prior;  // their prior variances
    Eigen::MatrixXd own;          // the filter's own covariance of (state, extra): its gains
    Eigen::MatrixXd truth;        // the error's covariance
    Eigen::MatrixXd with_consider;  // Cov(error, consider)
    std::vector<Seen> first_seen;   // the first fix's measurements (re-fixed at the second)
    Eigen::Index size() const { return kStateSize + extra.size(); }
    double RadiusM(double prior_m) const { return radius >= 0 ? prior_m + extra[radius] : prior_m; }
  };
  std::vector<Seen> Visible(const std::vector<Measurement>& measurements) const;
  // A frame's fix under the budget, the ball moving at `velocity` (its errors' parts); false
  // when it has none.
  bool BudgetFix(double t_s, const std::vector<Seen>& seen,
                 const std::vector<Measurement>& measurements, const Vec3& velocity,
                 Fix* fix) const;
  // One measurement's rows under the budget at state x and the extra states: d h / d (state,
  // extra), the prediction, its total and random covariance, and d h / d consider (its
  // camera's columns).
  struct Rows {
    Eigen::MatrixXd h;
    Vec3 predicted;
    Mat3 total;
    Mat3 random;
    Eigen::MatrixXd consider;  // 3 x its camera's active deviations
  };
  bool RowsOf(const Seen& s, const StateVec& x, const Eigen::VectorXd& extra, Rows* rows) const;
  bool UpdateUnderBudget(double t_s, const std::vector<Measurement>& measurements);
  bool Initialise(const Fix& fix);
  void Predict(double t_s);
  StateVec Derivative(const StateVec& x) const;
  // Flies x on to the catch plane: the crossing state, its time after x, d c / d x (3 x 10,
  // y row 0) and d t / d x; false when the flight does not reach the plane.
  struct Crossing {
    StateVec at;
    double after_s = 0.0;
    Eigen::Matrix<double, 3, kStateSize> dc_dx;
    Eigen::Matrix<double, 1, kStateSize> dt_dx;
  };
  bool CrossPlane(const StateVec& x, Crossing* crossing) const;
  // The spin's state at the start of a flight along `along`, and its prior covariance.
  Vec3 NominalSpinState(const Vec3& along) const;
  Mat3 SpinPriorCovariance(const Vec3& along) const;
  // The rows of the derivative's Jacobian that are not zero: the velocity's (rows 3-5; the
  // position's are [0 I 0 0], the drag's and the spin's none, as they are constant in flight).
  Eigen::Matrix<double, 3, kStateSize> VelocityJacobian(const StateVec& x) const;
  // Rows 0-5 (position, velocity) of a flight's transition; the others are the identity's.
  using TransitionRows = Eigen::Matrix<double, 6, kStateSize>;
  // Propagate with the transition's rows integrated on from *phi (none when null).
  StateVec Fly(const StateVec& x0, double dt, TransitionRows* phi) const;

  std::vector<Camera> cameras_;
  FlightPrior prior_;
  CatchFilterOptions options_;
  Vec3 gravity_ = Vec3::Zero();
  double drag_prior_ = 0.0;  // k
  double lift_per_m_ = 0.0;  // k_L: the study's C_L (0: s has no effect)
  double drag_prior_sd_ = 0.0;
  double drag_spread_sd_ = 0.0;  // the launch distribution's own, without the floor
  std::optional<Fix> first_;
  // The first fix's measurements, where their exposures differ from its time (per-camera
  // stamps): it is fixed again at the second, with the ball's motion between them.
  std::vector<Measurement> first_measurements_;
  // Where the ball of state x is late_s after its time (gravity and drag to second order).
  Vec3 Ahead(const StateVec& x, double late_s) const;
  // The ball's position at t_s from measurements exposed at t_s + their time offsets, the
  // ball moving at `velocity`, from `start` (empty when no camera sees it).
  std::optional<Fix> StaggeredFix(double t_s, const std::vector<Measurement>& measurements,
                                  const Vec3& start, const Vec3& velocity) const;
  bool initialised_ = false;
  double t_s_ = 0.0;
  StateVec x_ = StateVec::Zero();
  StateMat p_ = StateMat::Zero();
  int frames_used_ = 0;
  std::optional<RigMode> rig_;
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

// The analytic error model: how well a set of cameras reconstructs the ball at X, without
// rendering a frame. Each camera that sees the ball contributes the Fisher information
// J_i^T W_i J_i of its (u, v, r) measurement (J_i from sphere_model.h, W_i from the measurement
// noise sigma(r_px) calibrated from the image pipeline); the covariance of the fused estimate
// is (sum_i J_i^T W_i J_i)^-1 (docs/architecture.md, physics).
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "core/params.h"
#include "core/random.h"
#include "core/types.h"
#include "imaging/camera.h"
#include "imaging/error_budget.h"
#include "imaging/measurement.h"
#include "imaging/rig.h"
#include "world/world.h"

namespace throwcam {

// Measurement noise of the image pipeline by apparent radius: per-axis sigma of the centre
// and sigma of the radius, interpolated log-log between the table's rows and held constant
// beyond them, at a reference sensor noise and contrast over the plant. Defaults: the refined
// detector in the plant study, `throwcam calibrate-noise studies/plant/cell.yaml --samples
// 20000` (sigma matched to the mean absolute error; see workflows/calibrate_noise.h).
struct NoiseModel {
  std::vector<double> radius_px = {5.805,  7.020,  9.907,  13.962, 19.535,
                                   27.654, 38.931, 55.152, 77.538, 102.766};
  std::vector<double> sigma_center_px = {0.00816, 0.00700, 0.00573, 0.00490, 0.00417,
                                         0.00354, 0.00306, 0.00260, 0.00253, 0.00294};
  std::vector<double> sigma_radius_px = {0.00569, 0.00555, 0.00454, 0.00381, 0.00312,
                                         0.00267, 0.00223, 0.00192, 0.00179, 0.00200};
  // The detector's mean radius error, removed from every image-pipeline measurement.
  std::vector<double> bias_radius_px = {0.00013,  0.00003, 0.00007, -0.00001, -0.00001,
                                        -0.00006, 0.00001, 0.00002, 0.00017,  0.00066};
  double min_radius_px = 1.5;  // smaller balls are not detected
  // Larger ones are not either: the detector searches radii up to its max_radius_px, which the
  // study loader copies here (not a field of its own).
  double max_radius_px = 200.0;
  double border_margin_px = 1.5;  // outlines closer to the border are taken as cut by it
  // The table holds at this sensor noise and this contrast of the ball over the plant behind
  // its outline (the calibration's median); sigma scales with the noise (8-bit rounding
  // included) and inversely with the contrast. A contrast of 0: no contrast scaling.
  double reference_noise_dn = 2.0;
  double reference_contrast_dn = 65.4;
  // The share of the outline that stands out from the plant behind it against the probability
  // that the detector measures the ball (calibrated); empty: measured when half of it does.
  // Where ball and plant are parallel in RGB (a white ball over grey walls) the detector places
  // the outline by brightness alone, the ball's shading estimated: its error is then mostly
  // that estimate's, about the same at any size. An outline that is all brightness adds these
  // sigmas (a share of them for a share of the outline; calibrated with a white ball).
  double brightness_sigma_center_px = 0.037;
  double brightness_sigma_radius_px = 0.129;
  std::vector<double> detection_share = {0.000, 0.125, 0.375, 0.500, 0.625, 0.750, 0.875, 1.000};
  std::vector<double> detection_probability = {0.000, 0.000, 0.000, 0.394,
                                               0.967, 1.000, 1.000, 1.000};
  // Far off the optical axis (a fisheye's edge) the detector measures worse than the table,
  // which holds on and near the axis: sigma is multiplied by the factor at the ball's angle
  // off the axis (linear between rows, the last row's beyond it; empty: 1 everywhere), and
  // beyond max_off_axis_deg neither the detector's measurement nor the model's is used.
  // calibrate-noise measures both; a pinhole's field never needs them.
  std::vector<double> off_axis_deg;
  std::vector<double> off_axis_factor;
  double max_off_axis_deg = 90.0;
  // Planning only (not a field: the planner copies planner.pose_tolerance here): a view counts
  // only if it keeps the margins and the radius limits with the camera mounted anywhere within
  // this tolerance (its centre within mount_position_m along each world axis, its orientation
  // within mount_angle_rad about each of its axes), to first order in the pinhole's projection.
  double mount_position_m = 0.0;
  double mount_angle_rad = 0.0;

  double SigmaCenterPx(double r_px) const;
  // The factor on sigma at an angle off the optical axis (1 without a calibrated row there).
  double OffAxisFactor(double off_axis_deg) const;
  double SigmaRadiusPx(double r_px) const;
  double BiasRadiusPx(double r_px) const;
  // The factor on sigma for a sensor noise and a contrast (contrast_dn <= 0: none).
  double SigmaScale(double noise_dn, double contrast_dn) const;
  double DetectionProbability(double distinct_share) const;
  // Throws naming the problem (lengths differ, not increasing, not positive).
  void Validate() const;

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("radius_px", radius_px, Spec().Positive(), "apparent radii of the table's rows");
    a.Field("sigma_center_px", sigma_center_px, Spec().Positive(), "per-axis centre sigma");
    a.Field("sigma_radius_px", sigma_radius_px, Spec().Positive(), "radius sigma");
    a.Field("bias_radius_px", bias_radius_px, Spec(),
            "detector's mean radius error, subtracted from image measurements");
    a.Field("min_radius_px", min_radius_px, Spec().Positive(),
            "smallest apparent radius that is detected");
    a.Field("border_margin_px", border_margin_px, Spec().NonNegative(),
            "an outline closer than this to the image border counts as cut by it");
    a.Field("reference_noise_dn", reference_noise_dn, Spec().NonNegative().AtMost(255),
            "sensor noise the table was calibrated at; sigma scales with a sensor's own");
    a.Field("reference_contrast_dn", reference_contrast_dn, Spec().NonNegative().AtMost(500),
            "contrast over the plant the table was calibrated at (0: sigma ignores contrast)");
    a.Field("brightness_sigma_center_px", brightness_sigma_center_px, Spec().NonNegative(),
            "centre sigma added where the outline stands out by brightness alone");
    a.Field("brightness_sigma_radius_px", brightness_sigma_radius_px, Spec().NonNegative(),
            "radius sigma added where the outline stands out by brightness alone");
    a.Field("detection_share", detection_share, Spec().InRange(0, 1),
            "share of the outline that stands out from the plant, increasing");
    a.Field("detection_probability", detection_probability, Spec().InRange(0, 1),
            "probability that the detector measures the ball at each share");
    a.Field("off_axis_deg", off_axis_deg, Spec().InRange(0, 180),
            "angles off the optical axis of the off-axis rows, increasing (calibrate-noise)");
    a.Field("off_axis_factor", off_axis_factor, Spec().Positive(),
            "sigma's factor at each off-axis angle (empty: 1)");
    a.Field("max_off_axis_deg", max_off_axis_deg, Spec().Positive().AtMost(180),
            "a ball farther off the optical axis is not measured (a fisheye's edge)");
  }
};

// What the analytic model knows of the scene around the ball: the plant (what hides the ball,
// what lies behind its outline), the light and the ball's colour, and each camera's sensor
// noise. Without a world nothing hides the ball and its contrast is the calibration's.
struct SceneModel {
  std::shared_ptr<const World> world;
  Vec3 light_direction = Vec3(0.3, -0.4, 1.0);
  double ambient = 0.6;
  Vec3 ball_rgb = Vec3(206, 222, 60);
  double change_threshold_dn = 30.0;    // the detector's change mask (its blob)
  double noise_sigma_dn = 2.0;          // every camera's, unless given per camera:
  std::vector<double> camera_noise_dn;  // by camera index
  double NoiseOf(int camera_index) const;
};

// How one camera sees the ball at X, as the model predicts the image pipeline would.
struct ViewAssessment {
  bool in_view = false;           // wholly in the image, clear of its border, large enough
  bool hidden = false;            // the plant hides the ball, or part of its outline
  double contrast_dn = 0.0;       // effective contrast over the plant behind the outline
  double distinct_share = 1.0;    // of the outline that can be told from the plant behind it
  double brightness_share = 0.0;  // of that, by brightness alone (ball and plant parallel)
  bool changes = true;            // the plant behind its centre differs enough to make a blob
  double detect_probability = 0.0;
  std::optional<Measurement> measurement;  // with sigma; when detect_probability >= 0.5
};

// Rays from the camera to 8 points just outside the outline and to the centre find what hides
// the ball; beyond the outline, the plant's lit colour gives the contrast the detector works
// with. sigma = table(r) x SigmaScale(noise, contrast).
ViewAssessment AssessView(const Camera& camera, int camera_index, const Vec3& center_in_world,
                          double radius_m, const NoiseModel& noise, const SceneModel& scene);

// What one camera sees of the ball, as the analytic sensor models it: visible only when the
// whole outline is on the sensor, border_margin_px clear of its edge, and large enough to
// detect (the image pipeline drops detections cut by the border too). With a mounting
// tolerance in `noise`, the margins and radius limits hold for every mounting within it.
std::optional<Measurement> AnalyticMeasurement(const Camera& camera, int camera_index,
                                               const Vec3& center_in_world, double radius_m,
                                               const NoiseModel& noise);

// How far the ball's image can move (centre, per image axis) and grow or shrink (radius), in
// ideal pixels, with the camera mounted anywhere within a tolerance (its centre within
// position_m along each world axis, turned within angle_rad about each of its axes): the
// linear worst case over that box, from the sphere model's Jacobian at the nominal pose, with
// an allowance for second order.
struct MountShift {
  double u_px = 0.0;
  double v_px = 0.0;
  double radius_px = 0.0;
};
MountShift MountingShift(const Camera& camera, const Vec3& center_in_world, double radius_m,
                         double position_m, double angle_rad);

// Covariance (m^2) of the fused reconstruction at X; empty when fewer cameras see the ball
// than make it observable. `cameras_seeing` receives how many saw it.
std::optional<Mat3> PredictCovariance(const std::vector<Camera>& cameras,
                                      const Vec3& center_in_world, double radius_m,
                                      const NoiseModel& noise, int* cameras_seeing = nullptr);
// The same in a scene: cameras whose view the model expects the detector to measure; and the
// probability that none does (every camera's failures independent).
std::optional<Mat3> PredictCovariance(const std::vector<Camera>& cameras,
                                      const Vec3& center_in_world, double radius_m,
                                      const NoiseModel& noise, const SceneModel& scene,
                                      double* lost_probability, int* cameras_seeing = nullptr);
// What one camera adds to the fused information at a point: its Fisher information (zero
// where the model expects no measurement) and the chance it detects the ball. The cameras'
// contributions are independent of each other, so a search that keeps some cameras fixed can
// keep theirs.
struct CameraContribution {
  Mat3 information = Mat3::Zero();
  double detect_probability = 0.0;
  bool measured = false;  // the model expects a measurement (information is set)
};
CameraContribution ContributionOf(const Camera& camera, int camera_index,
                                  const Vec3& center_in_world, double radius_m,
                                  const NoiseModel& noise, const SceneModel& scene);
// The fused information of contributions added in the cameras' order, the chance that none
// detects, and how many measure: PredictInformation's answer.
class FusedInformation {
 public:
  void Add(const CameraContribution& c) {
    lost_ *= 1.0 - c.detect_probability;
    if (!c.measured) return;
    information_ += c.information;
    ++seeing_;
  }
  std::optional<Mat3> Result(double* lost_probability, int* cameras_seeing = nullptr) const;

 private:
  Mat3 information_ = Mat3::Zero();
  int seeing_ = 0;
  double lost_ = 1.0;
};
// What one camera contributes to a throw under a real rig's budget (error_budget.h): the view
// ContributionOf assesses (the same detection chance and sigma), as a BudgetedView of the ball
// moving at `velocity_m_s`. `variances`: DeviationVariances(tolerance).
struct BudgetedContribution {
  double detect_probability = 0.0;
  bool measured = false;
  BudgetedView view;
};
BudgetedContribution BudgetedContributionOf(const Camera& camera, int camera_index,
                                            const Vec3& center_in_world, const Vec3& velocity_m_s,
                                            double radius_m, const NoiseModel& noise,
                                            const SceneModel& scene,
                                            const CameraTolerance& tolerance,
                                            const RigVector& variances, double out_of_roundness_m);
// Each frame of one flight as the model predicts it under the budget: its error's covariance
// by source (empty where it cannot be reconstructed) and the chance it is lost.
struct FrameBudgetForecast {
  std::optional<FrameErrorBudget> budget;
  double lost_probability = 1.0;
};
std::vector<FrameBudgetForecast> PredictFlightBudget(const std::vector<Camera>& cameras,
                                                     const std::vector<Vec3>& positions_m,
                                                     const std::vector<Vec3>& velocities_m_s,
                                                     double radius_m, const NoiseModel& noise,
                                                     const SceneModel& scene,
                                                     const RigBudget& budget);
// The frames' views fused (the objective keeps the views; this is the fusion alone): per frame
// the views of the cameras in order; each camera's clock sigma (its offset estimated where it
// is not 0) and the radius's.
std::vector<FrameBudgetForecast> FuseFlightBudget(
    const std::vector<std::vector<const BudgetedContribution*>>& frames,
    const std::vector<double>& clock_sigma_s, double radius_sigma_m);

// Its inverse, the fused Fisher information (1/m^2) of those cameras: empty where the
// covariance is.
std::optional<Mat3> PredictInformation(const std::vector<Camera>& cameras,
                                       const Vec3& center_in_world, double radius_m,
                                       const NoiseModel& noise, const SceneModel& scene,
                                       double* lost_probability, int* cameras_seeing = nullptr);

// E|e| for e ~ N(0, covariance): e = L z with z = rho u, rho ~ chi(3) independent of the
// direction u, so E|e| = E[rho] E_u|L u| = sqrt(8 / pi) E_u sqrt(u^T S u), the direction mean
// taken over a fixed 64-point spherical design.
double ExpectedErrorNorm(const Mat3& covariance);

// The analytic sensor: the true outline plus Gaussian noise of the calibrated sigma, in the
// same Measurement type the image pipeline yields.
// In a scene it loses the ball as often as the model predicts the detector does.
class AnalyticSensor {
 public:
  AnalyticSensor(std::vector<Camera> cameras, NoiseModel noise, SceneModel scene = {})
      : cameras_(std::move(cameras)), noise_(std::move(noise)), scene_(std::move(scene)) {}
  // A measurement with visible = false when the camera does not see the ball.
  Measurement Measure(int camera_index, const Vec3& center_in_world, double radius_m,
                      Rng& rng) const;
  // The ball at `center_in_world` at the frame's time, moving, seen through a rolling shutter
  // of `readout_s` (0: global): where its own row saw it (the fixed point of the row time),
  // its outline deformed as RollingShutterOutlineOffset says, and what the detector's circle
  // leaves of it drawn as RowShapeResidualPx says.
  Measurement MeasureMoving(int camera_index, const Vec3& center_in_world,
                            const Vec3& velocity_m_s, const Vec3& acceleration_m_s2,
                            double readout_s, double radius_m, Rng& rng) const;
  const std::vector<Camera>& cameras() const { return cameras_; }

 private:
  std::vector<Camera> cameras_;
  NoiseModel noise_;
  SceneModel scene_;
};

}  // namespace throwcam

// Self-calibration from throws (`throwcam calibrate-rig`): a bundle adjustment on Ceres whose
// target is the thrown ball itself. A few recorded throws, seen by every camera at once, are
// fitted jointly:
//   - each throw's flight: its state (position, velocity) at a reference time before its first
//     frame, its drag (fit_drag), its lift's spin state where the study's ball has lift and the
//     launch jitters its spin (or fit_lift); flown by CVODES with forward sensitivities
//     (flight_sensitivity.h), the flight ODE as the motion model;
//   - each camera's clock offset (its exposures late by it), centre, orientation and, on
//     request, its focal length, principal point and first distortion terms (k1, p1, p2);
//   - the ball's radius.
// The observations are the detections' centre and radius in each camera's own pixels
// (sphere_model.h's exact outline, the lens applied), weighted by their covariance: the
// detector's noise, the ball's out-of-roundness, each frame's time-stamp jitter along the
// ball's motion. Centre-only detections give their centre alone. A Huber loss on each
// detection. The believed rig (the study's) is the start and, through its declared
// tolerances (study.rig), the prior.
//
// The gauge: the flight fixes the scale (gravity in metres per second squared, the clocks in
// seconds) and the vertical, so the throws cannot say where the rig stands or which way it
// faces about the vertical, nor when the clocks started. The anchor camera (the first, or a
// named one) fixes them: its centre, its turn about the world's vertical and its clock stay the
// believed ones, and, where intrinsics are refined, its principal point (whose move is to first
// order a turn of the camera, which the images cannot tell apart from one). Every other value is relative to it, and its prior is the declared tolerance
// as seen from the anchor (its own error and the anchor's, the anchor's turn about the vertical
// carried to the camera by their distance).
//
// What the throws do not determine (a single throw in one plane; two cameras in a line with
// the flight) is found from the problem's covariance: a value whose posterior sigma is not
// below `determined_ratio` of its prior's is reported as not determined and left at the
// believed value. A camera moved further than its declared tolerance allows (chi-square of
// its extrinsics' move under the prior beyond the 99.9 % point) is reported too.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "imaging/camera.h"
#include "imaging/error_model.h"
#include "imaging/measurement.h"
#include "imaging/rig.h"
#include "studies/detections_file.h"
#include "studies/study.h"
#include "workflows/observe.h"
#include "workflows/observed_camera.h"
#include "workflows/planning.h"
#include "workflows/progress.h"
#include "workflows/track.h"

namespace throwcam {

// One recorded throw: per frame set, each camera's measurement (in the cameras' order; not
// visible where it has none) and its stamp (the time its frame was taken on the recording's
// time base, as the camera reports it: the clock offset being estimated is on top of it).
struct CalibrationThrow {
  std::string source;  // where it came from (a folder, a file), for the report
  std::vector<std::vector<Measurement>> frames;
  std::vector<std::vector<double>> stamps_s;  // per frame set, per camera
};

// The measurements of a track run (track.h) and of a detections.csv, in the study's noise model.
CalibrationThrow CalibrationThrowFrom(const Study& study, const TrackResult& track,
                                      const std::vector<Camera>& cameras, std::string source);
CalibrationThrow CalibrationThrowFrom(const Study& study, const DetectionsFile& detections,
                                      const std::vector<Camera>& cameras, std::string source);
// Simulated throws as recorded: each frame's measurements, stamped at the frame's time for all
// `cameras` (a true rig's clocks are what the calibration finds); source "throw N".
std::vector<CalibrationThrow> CalibrationThrowsOf(const std::vector<ThrowObservation>& observed,
                                                 size_t cameras);

// The throws of `images` (folders in track's layout, each tracked) and `detections` (track's
// detections.csv files), in that order, and the study cameras they are seen by (`cameras`, in
// the order of the first recording). InputError naming the recording whose cameras differ
// from the first's, or come in another order; the track and detections readers' own.
std::vector<CalibrationThrow> LoadCalibrationThrows(const Study& study,
                                                    const std::vector<std::string>& images,
                                                    const std::vector<std::string>& detections,
                                                    int threads, const ProgressFn& progress,
                                                    std::vector<ObservedCamera>& cameras);

// A measured distance between two cameras' centres (a tape, a laser tracker, a drawing): it
// fixes the rig's scale, which the flights alone set only through gravity.
struct CameraBaseline {
  std::string first, second;  // camera names
  double distance_m = 0.0;
  double sigma_m = 0.0;  // the measurement's
};

struct CalibrateRigOptions {
  // Also refine focal length, principal point and distortion (k1, p1, p2).
  bool intrinsics = false;
  // Each throw's drag: with the study's jitter as its prior, or where the study has none a broad
  // one (sigma half the study's C_d, at least 0.1): a real ball's drag is seldom the study's.
  // false: the study's C_d (or its jitter's prior) only.
  bool fit_drag = true;
  // Each throw's Magnus lift where the study's ball has none (C_L 0): a spin state per throw
  // with a prior of sigma 0.3 in C_L per axis, for balls that spin in a recording.
  bool fit_lift = false;
  std::string anchor;  // the camera fixing the gauge; empty: the first
  std::vector<CameraBaseline> baselines;
  // The detector's noise from the residuals: a second pass with each size class's measured
  // scatter in place of the noise model's.
  bool measure_noise = true;
  double huber_sigma = 3.0;         // the loss turns linear beyond this many sigma
  // Each camera's clock rate, where the throws' stamps span more than `drift_after_s` (one time
  // base over a session): its prior sigma (default 20 ppm, a crystal oscillator's tolerance;
  // industrial cameras' clocks are specified to 20-50 ppm). 0: none.
  double clock_drift_ppm = 20.0;
  double drift_after_s = 10.0;
  // The sigma of each camera's detector bias (px): a constant offset of every centre and size
  // it measures (the ball's shading, the edge model), estimated beside the rig and marginalised:
  // it widens what it could be confused with, the principal point above all. Default 0.01 px:
  // about twice the noise model's centre sigma at 20 px, which is what throwcam's own renderer
  // and detector need for the covariance to hold (calibrate-rig --check-rigs on
  // studies/calibration/self-calibration.yaml: the NEES within its 95 % band on 15 of 20 rigs
  // without it, 19 with it). 0: none.
  double detector_bias_px = 0.01;
  double determined_ratio = 0.9;    // posterior / prior sigma below which a value is determined
  int max_iterations = 200;
  int threads = 2;  // for tracking the recordings; the adjustment itself runs on one
  ProgressFn progress;
};

// The 14 values of a camera's refinement (CameraParam order), in the anchor's gauge: its centre
// moved along the world's axes, its body turned about the world's axes (world_from_cam' =
// exp(w) world_from_cam), fx and fy scaled by 1 + df, the principal point moved, k1, p1, p2
// added to, and its clock: late by clock + rate (t - the session's middle).
enum CameraParam : int {
  kCalPosition = 0,  // 3 (m)
  kCalAngle = 3,     // 3 (rad)
  kCalFocal = 6,     // 1
  kCalPrincipal = 7, // 2 (px)
  kCalK1 = 9,        // 1
  kCalP1 = 10,       // 2: p1, p2
  kCalClock = 12,    // 1 (s)
  kCalRate = 13,     // 1: the clock's rate error (s/s), where the throws span a long session
  kCalParams = 14,
};
using CameraVector = Eigen::Matrix<double, kCalParams, 1>;
const char* CameraParamName(int index);  // "position_x_m", ..., "clock_s", "clock_rate"

// The camera `believed` refined by `delta`.
Camera RefinedCamera(const Camera& believed, const CameraVector& delta);
// The refinement that takes `believed` to `truth` (the inverse of RefinedCamera; clock 0).
CameraVector RefinementBetween(const Camera& believed, const Camera& truth);

// A principal point's move as the turn of the camera's body it equals to first order (the
// image shifts alike), about the world's axes: d w / d (cx, cy). The anchor's principal point is
// held with its pose (the gauge), its orientation carrying both.
Eigen::Matrix<double, 3, 2> AnchorPrincipalTurn(const Camera& camera);

struct CalibratedCamera {
  std::string name;
  Camera believed;
  Camera refined;             // believed with `delta` applied where determined
  CameraVector delta = CameraVector::Zero();       // as estimated (all values)
  CameraVector sigma = CameraVector::Zero();       // posterior (0: held fixed)
  CameraVector prior_sigma = CameraVector::Zero(); // the declared tolerance in the gauge
  std::array<bool, kCalParams> estimated{};        // free in the problem
  std::array<bool, kCalParams> determined{};       // estimated, and the throws determined it
  int detections = 0;
  double rms_before_px = 0.0;  // centre residual RMS with the believed rig and its flights
  double rms_after_px = 0.0;
  double radius_rms_before_px = 0.0;
  double radius_rms_after_px = 0.0;
  double move_chi2 = 0.0;       // of its extrinsics' move under the prior
  bool outside_tolerance = false;
};

struct CalibratedThrow {
  std::string source;
  int detections = 0;
  int frames_left_out = 0;  // frame sets outside its free flight (at rest, in a hand)
  double rms_before_px = 0.0, rms_after_px = 0.0;  // centres
  double drag_coefficient = 0.0;
  // The reconstructed frames against the fitted flight, each frame alone with the refined rig
  // (per-frame 3-D RMS, mm), and with the believed rig against its own fit.
  double flight_rms_before_mm = 0.0, flight_rms_after_mm = 0.0;
};

// The detector's scatter on the recordings by apparent size, from the residuals: what the
// noise model's table says and what was measured (after the rig's other per-view sources).
struct NoiseClass {
  double radius_px = 0.0;  // median apparent radius of the class
  int detections = 0;
  double model_sigma_center_px = 0.0, model_sigma_radius_px = 0.0;
  double sigma_center_px = 0.0, sigma_radius_px = 0.0;  // measured
};

// The per-frame reprojection residual of one detection (for residuals.csv).
struct DetectionResidual {
  int throw_index = 0, frame = 0, camera = 0;
  double radius_px = 0.0;
  Vec3 before = Vec3::Zero();  // (du, dv, dr) px; dr NaN for centre-only
  Vec3 after = Vec3::Zero();
  double weight = 1.0;  // the robust loss's at the solution
};

// The covariance after n of the throws (the first n, n = 1 .. throws): how many suffice.
struct ThrowCurvePoint {
  int throws = 0;
  double median_position_sigma_mm = 0.0;  // of the non-anchor cameras' centres, per axis
  double median_angle_sigma_deg = 0.0;
  double median_clock_sigma_us = 0.0;
  double radius_sigma_mm = 0.0;
};

struct RigCalibration {
  std::vector<CalibratedCamera> cameras;
  int anchor = 0;
  double believed_radius_m = 0.0;
  double radius_m = 0.0, radius_sigma_m = 0.0, radius_prior_sigma_m = 0.0;
  bool radius_determined = false;
  std::vector<CalibratedThrow> throws;
  std::vector<NoiseClass> noise;
  std::vector<DetectionResidual> residuals;
  std::vector<ThrowCurvePoint> curve;
  // The covariance of every estimated value, in `labels`' order ("C2.position_x_m",
  // "radius_m", ...): the cameras' then the radius.
  std::vector<std::string> labels;
  Eigen::MatrixXd covariance;
  Eigen::VectorXd estimate;  // of the same values
  double cost_before = 0.0, cost_after = 0.0;  // Ceres' (robust, halved) at start and end
  // The residuals' reduced chi-square at the solution; the covariance is widened by it where
  // it exceeds 1.
  double variance_factor = 1.0;
  int iterations = 0;
  double seconds = 0.0;
  std::string termination;  // Ceres' brief report
  std::vector<std::string> warnings;  // undetermined values, cameras moved too far, ...
};

// InputError: fewer than one throw, a camera with no detections, an anchor the cameras do not
// have, throws that determine nothing. `cameras`: the believed rig, as the throws index it.
RigCalibration CalibrateRig(const Study& study, const std::vector<ObservedCamera>& cameras,
                            const std::vector<CalibrationThrow>& throws,
                            const CalibrateRigOptions& options);

// The refined rig as a study fragment (YAML): the cameras' poses, intrinsics and clock offsets
// and the ball's radius, each with its sigma in a comment, where determined; the remaining
// tolerances (the posterior sigmas) as the fragment's rig section.
std::string CalibrationFragment(const Study& study, const RigCalibration& calibration);

// --- How many calibration throws a plan needs (`plan --calibration-throws F`) ----------------

struct CalibrationNeedPoint {
  int throws = 0;            // calibration throws (0: the rig as declared)
  double budget_mm = 0.0;    // the plan's error budget under the rig they leave (its sources in variance)
  // The tolerances they leave (medians over the cameras but the anchor): centre per axis,
  // orientation, clock.
  double position_sigma_mm = 0.0, angle_sigma_deg = 0.0, clock_sigma_us = 0.0;
  double radius_sigma_mm = 0.0;
};
struct CalibrationNeed {
  double fraction = 0.0;
  std::vector<CalibrationNeedPoint> curve;  // 0, 1, 2, 3, 5, 8, 13, 20 throws
  std::optional<int> throws;  // the fewest that bring the budget to `fraction` of it at 0
};
// The cameras' (a plan's) error budget (the objective's breakdown by source, added in variance)
// after 1 .. 20 calibration throws: throws of the study's
// launch (beyond the objective's and the validation's: from throw 1000000) seen by the
// analytic sensor through a true rig drawn within the tolerances, refined by CalibrateRig
// (intrinsics too), the posterior sigmas then the rig's tolerances (the anchor, the first
// camera, defines the world). With the study's rig ideal there is nothing to calibrate: the
// curve is its one point.
CalibrationNeed CalibrationThrowsNeeded(const Study& study, const std::vector<CameraSpec>& cameras,
                                        double fraction);

// --- The check against simulated truth (`calibrate-rig --check-rigs N`) -----------------------

struct SelfCalibrationCheckOptions {
  int rigs = 20;           // true rigs drawn within the study's tolerances
  int throws = 5;          // rendered throws per rig
  // Camera pairs whose distance is measured, to this sigma (m): each rig's true distance with
  // a draw of that error (the options' own baselines' distances are not used).
  std::vector<CameraBaseline> measured_baselines;
  bool analytic = false;   // the analytic sensor in place of rendered frames
  CalibrateRigOptions calibrate;
  int threads = 2;
  ProgressFn progress;
};

// One drawn rig: the errors left, relative to the anchor (the truth seen in its gauge).
struct SelfCalibrationTrial {
  int rig = 0;
  double max_clock_error_us = 0.0, max_clock_error_before_us = 0.0;
  double radius_error_mm = 0.0, radius_error_before_mm = 0.0;
  double max_centre_error_mm = 0.0, max_centre_error_before_mm = 0.0;
  double max_angle_error_deg = 0.0;
  double max_centre_sigma_mm = 0.0;  // the largest non-anchor centre's posterior sigma (3-D)
  // Per-frame 3-D error (mean over the throws' reconstructed frames, each frame alone by the
  // fused reconstruction): with the true rig (the ideal), the believed and the refined one.
  double frame_error_ideal_mm = 0.0, frame_error_before_mm = 0.0, frame_error_after_mm = 0.0;
  double variance_factor = 1.0;  // the calibration's a-posteriori factor
  double nees = 0.0;  // of every estimated value against the truth, under the covariance
  int dof = 0;
  bool nees_in_band = false;  // within the chi-square 95 % band of dof
  double seconds = 0.0;
  int warnings = 0;
  // Each estimated value (RigCalibration::labels): as estimated, the truth in the anchor's
  // gauge, its sigma.
  std::vector<std::string> labels;
  std::vector<double> estimate, truth, sigma;
};

std::vector<SelfCalibrationTrial> CheckSelfCalibration(const Study& study,
                                                       const std::vector<ObservedCamera>& cameras,
                                                       const SelfCalibrationCheckOptions& options);

// The check over its rigs: each figure's median and range.
struct CheckSpread {
  double median = 0.0, min = 0.0, max = 0.0;
};
struct SelfCalibrationSummary {
  int rigs = 0;
  int nees_in_band = 0;
  CheckSpread clock_us, clock_before_us, radius_mm, radius_before_mm, centre_mm,
      centre_before_mm, centre_sigma_mm, frame_ideal_mm, frame_before_mm, frame_after_mm,
      after_over_ideal, before_over_ideal, seconds;
};
SelfCalibrationSummary SummariseSelfCalibration(const std::vector<SelfCalibrationTrial>& trials);
// check.csv (a row per rig) and check_values.csv (a row per rig and estimated value).
std::string SelfCalibrationCheckCsv(const std::vector<SelfCalibrationTrial>& trials);
std::string SelfCalibrationValuesCsv(const std::vector<SelfCalibrationTrial>& trials);

}  // namespace throwcam

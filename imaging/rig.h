// A real rig: the *believed* rig is the study's (its cameras as calibrated, its clocks, its ball
// as labelled), what reconstruction uses; a *true* rig is one draw within the rig's tolerances,
// what the cameras really are and what rendering uses. The tolerances (the study's `rig`
// section) are a camera's extrinsics (centre and orientation), intrinsics (focal length,
// principal point, distortion), time (trigger sync, time-stamp jitter, rolling-shutter readout)
// and the object's (radius, out-of-roundness). Each default names its source
// (docs/parameters.md, `throwcam params`).
//
// A camera's deviation from its believed self is 19 numbers (RigParam): its centre moved along
// the world's axes, its body turned about its own axes (cam_true_from_world = exp(-w) R), its
// focal length scaled by (1 + df), its principal point moved, its distortion coefficients added
// to, and its clock offset. MeasurementSensitivity gives d(u, v, r) / d deviation in the
// believed camera's ideal pixels: the systematic parts of the error model's budget.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/enum_names.h"
#include "core/params.h"
#include "core/types.h"
#include "imaging/camera.h"

namespace throwcam {

// How a camera's exposures are started: by an electrical trigger shared by the rig, by a
// software command per frame, or by the camera's own clock.
enum class Trigger { kHardware, kSoftware, kFreeRunning };
template <>
struct EnumNames<Trigger> {
  static constexpr std::array<std::pair<Trigger, std::string_view>, 3> kNames = {
      {{Trigger::kHardware, "hardware"},
       {Trigger::kSoftware, "software"},
       {Trigger::kFreeRunning, "free-running"}}};
};

// Default clock sigma of a trigger (s), and its time-stamp jitter (s), at a frame rate:
//   hardware: 1 us (an opto-isolated trigger input starts the exposure a fixed 1-25 us after
//     the edge, by the datasheets of industrial cameras, with sub-microsecond jitter);
//   software: 0.5 ms (one USB or GigE command per frame: the host's scheduling and the bus's
//     frame of 0.125-1 ms), jitter 0.1 ms;
//   free-running: a frame period / sqrt(12) (each camera's phase within a frame is unknown
//     without a sync: uniform over one period), jitter 0.1 ms (the host's arrival stamps).
double DefaultSyncSigmaS(Trigger trigger, double fps);
double DefaultJitterSigmaS(Trigger trigger);

// The extrinsics' tolerance: each camera's centre and orientation as calibrated against the
// truth. Defaults: a good target-board calibration of a multi-camera rig (Kalibr, OpenCV's
// stereoCalibrate): centres to about 1 mm, orientations to about 0.05 degrees per axis (Kalibr
// reports baselines to 0.1-1 mm and 0.01-0.05 degrees; a mounted camera settles by as much).
struct ExtrinsicTolerance {
  double position_sigma_m = 1.0e-3;
  double angle_sigma_deg = 0.05;

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("position_sigma_m", position_sigma_m, Spec().NonNegative().AtMost(1.0),
            "sigma of each camera centre per world axis (default 1 mm: a good target-board "
            "calibration of a rig, Kalibr or OpenCV stereoCalibrate)");
    a.Field("angle_sigma_deg", angle_sigma_deg, Spec().NonNegative().AtMost(10.0),
            "sigma of each camera's orientation about each of its axes (default 0.05 deg: the "
            "same calibration)");
  }
};

// The intrinsics' tolerance, unless the camera's calibration file reports its own (OpenCV's
// cameraMatrix_std_dev / dist_coeffs_std_dev, Kalibr's results-cam "+-" figures). Defaults: a
// good 20-40-view board calibration of a 6 mm lens, as OpenCV's stdDeviationsIntrinsics and
// Kalibr report them (0.3-1 % in focal length, 1-5 px in the principal point, k1 to 0.005-0.01):
// 0.3 %, 1 px, k1 0.005, p1 and p2 0.0005 (k2, k3 and the rational terms follow k1 closely in
// a calibration and are left at 0).
struct IntrinsicTolerance {
  double focal_sigma = 0.003;  // fraction of the focal length, fx and fy together
  double principal_point_sigma_px = 1.0;
  std::vector<double> distortion_sigma = {0.005, 0.0, 0.0005, 0.0005, 0.0};

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("focal_sigma", focal_sigma, Spec().NonNegative().AtMost(0.5),
            "sigma of the focal length as a fraction (default 0.003: what OpenCV's "
            "stdDeviationsIntrinsics and Kalibr report for a good 20-40-view calibration)");
    a.Field("principal_point_sigma_px", principal_point_sigma_px, Spec().NonNegative().AtMost(1000),
            "sigma of the principal point per axis (default 1 px: the same)");
    a.Field("distortion_sigma", distortion_sigma, Spec().NonNegative().AtMost(10),
            "sigma of each distortion coefficient in OpenCV's order k1, k2, p1, p2, k3, k4, k5, "
            "k6 (fisheye: k1-k4); at most 8 (default k1 0.005, p1 and p2 0.0005: the same; "
            "a calibration file's own figures replace these)");
  }
};

// The time tolerance. The frame's time stamp is its exposure's middle (a global shutter's) or
// its middle row's (a rolling shutter's, whose rows are exposed readout_s / rows apart, top
// first).
struct TimeTolerance {
  Trigger trigger = Trigger::kHardware;
  std::optional<double> sync_sigma_s;        // empty: DefaultSyncSigmaS(trigger)
  std::optional<double> timestamp_jitter_s;  // empty: DefaultJitterSigmaS(trigger)
  double readout_s = 0.0;                    // 0: a global shutter

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("trigger", trigger, Spec(),
            "hardware: one trigger input for all (clock sigma 1 us, industrial cameras' "
            "datasheets), software: a command per frame (0.5 ms, one USB or GigE host frame), "
            "or free-running: each camera's own clock (a frame period / sqrt 12)");
    a.Field("sync_sigma_s", sync_sigma_s, Spec().NonNegative().AtMost(1.0),
            "sigma of each camera's clock offset, fixed over a run (default: the trigger's)");
    a.Field("timestamp_jitter_s", timestamp_jitter_s, Spec().NonNegative().AtMost(1.0),
            "sigma of each frame's own time error (default: hardware 0, else 0.1 ms)");
    a.Field("readout_s", readout_s, Spec().NonNegative().AtMost(1.0),
            "rolling-shutter readout, first row to last (0: global shutter)");
  }
};

// The object's tolerance. Defaults: a tennis ball, whose diameter the ITF's rules (Appendix I)
// allow anywhere in 6.541-6.858 cm: a radius uniform over 1.59 mm, sigma 1.59 / sqrt(12) =
// 0.46 mm; and its apparent radius varying by 0.1 mm between views (felt and seams; the rules'
// ring gauges bound it by the same range). Give your part's own.
struct ObjectTolerance {
  double radius_sigma_m = 0.46e-3;
  double out_of_roundness_m = 0.1e-3;

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("radius_sigma_m", radius_sigma_m, Spec().NonNegative().AtMost(0.1),
            "sigma of the true radius about object.radius_m (default 0.46 mm: the ITF's tennis "
            "ball, 6.541-6.858 cm in diameter, as a uniform spread; give your part's own)");
    a.Field("out_of_roundness_m", out_of_roundness_m, Spec().NonNegative().AtMost(0.1),
            "sigma of the apparent radius between views of one ball (default 0.1 mm: felt and "
            "seams, within the ITF's ring gauges)");
  }
};

// One camera's own tolerances, where they differ from the rig's (each field optional).
struct CameraToleranceOverride {
  std::string name;
  std::optional<double> position_sigma_m;
  std::optional<double> angle_sigma_deg;
  std::optional<double> focal_sigma;
  std::optional<double> principal_point_sigma_px;
  std::optional<std::vector<double>> distortion_sigma;
  std::optional<Trigger> trigger;
  std::optional<double> sync_sigma_s;
  std::optional<double> timestamp_jitter_s;
  std::optional<double> readout_s;

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("name", name, Spec().Required(), "the study camera these tolerances are for");
    a.Field("position_sigma_m", position_sigma_m, Spec().NonNegative().AtMost(1.0),
            "its centre's sigma per world axis");
    a.Field("angle_sigma_deg", angle_sigma_deg, Spec().NonNegative().AtMost(10.0),
            "its orientation's sigma per axis");
    a.Field("focal_sigma", focal_sigma, Spec().NonNegative().AtMost(0.5),
            "its focal length's sigma (fraction)");
    a.Field("principal_point_sigma_px", principal_point_sigma_px,
            Spec().NonNegative().AtMost(1000), "its principal point's sigma per axis");
    a.Field("distortion_sigma", distortion_sigma, Spec().NonNegative().AtMost(10),
            "its distortion coefficients' sigmas (OpenCV's order)");
    a.Field("trigger", trigger, Spec(), "its trigger");
    a.Field("sync_sigma_s", sync_sigma_s, Spec().NonNegative().AtMost(1.0),
            "its clock offset's sigma");
    a.Field("timestamp_jitter_s", timestamp_jitter_s, Spec().NonNegative().AtMost(1.0),
            "its frames' time-stamp jitter");
    a.Field("readout_s", readout_s, Spec().NonNegative().AtMost(1.0),
            "its rolling-shutter readout (0: global shutter)");
  }
};

// The study's `rig` section. `rig: ideal` is the rig throwcam assumed before it had one: every
// tolerance 0, the true rig the believed one.
struct RigOptions {
  ExtrinsicTolerance extrinsics;
  IntrinsicTolerance intrinsics;
  TimeTolerance time;
  ObjectTolerance object;
  std::vector<CameraToleranceOverride> cameras;
  int draws = 20;  // true rigs drawn by the commands that simulate one (--rigs)

  // Every tolerance 0 (the rig of `rig: ideal`).
  static RigOptions Ideal();
  bool IsIdeal() const;
  // The scalar forms of the section: "ideal".
  static std::optional<RigOptions> FromPreset(std::string_view name);
  std::optional<std::string> PresetName() const;
  static std::vector<std::string> PresetNames() { return {"ideal"}; }

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("extrinsics", extrinsics, Spec(), "cameras' centres and orientations");
    a.Field("intrinsics", intrinsics, Spec(), "focal lengths, principal points, distortion");
    a.Field("time", time, Spec(), "trigger, clock sync, time-stamp jitter, rolling shutter");
    a.Field("object", object, Spec(), "the ball's radius and roundness");
    a.Field("cameras", cameras, Spec(), "per-camera tolerances that differ from the rig's");
    a.Field("draws", draws, Spec().InRange(1, 100000),
            "true rigs drawn where a command simulates the real rig (observe, validation, "
            "check-model, dataset; --rigs)");
  }
};

// A camera's tolerances as one camera of the rig (a study camera's overrides and its
// calibration file's own figures applied).
struct CameraTolerance {
  double position_sigma_m = 0.0;
  double angle_sigma_rad = 0.0;
  double focal_sigma = 0.0;
  Vec2 principal_point_sigma_px = Vec2::Zero();
  std::array<double, 8> distortion_sigma{};
  double clock_sigma_s = 0.0;   // fixed over a trial
  double jitter_sigma_s = 0.0;  // per frame
  double readout_s = 0.0;       // rolling shutter, first row to last
};

// The rig's tolerances as the model and the reconstruction use them, by camera index.
struct RigBudget {
  std::vector<CameraTolerance> cameras;
  std::vector<std::string> names;  // of `cameras` (may be empty)
  double radius_sigma_m = 0.0;
  double out_of_roundness_m = 0.0;
  CameraTolerance fallback;  // the rig's own: of a camera the list does not hold

  bool IsIdeal() const;
  // The tolerance of camera `index`, or of the camera called `name`; the fallback's for one
  // the list does not hold (planned cameras, which the study does not name).
  const CameraTolerance& Of(int index) const;
  const CameraTolerance& Named(const std::string& name) const;
};

// What a calibration reports of its own intrinsics' uncertainty (one sigma): OpenCV's
// cameraMatrix_std_dev and dist_coeffs_std_dev, Kalibr's "projection ... +- ..." and
// "distortion ... +- ...".
struct ReportedIntrinsicSigma {
  Vec2 focal_px = Vec2::Zero();            // fx, fy
  Vec2 principal_point_px = Vec2::Zero();  // cx, cy
  std::optional<std::vector<double>> distortion;  // in the calibration's own order
};

// A camera's tolerances: the rig's, then what its calibration reports of itself (`reported`,
// may be null; the focal length's as a fraction of `believed`'s), then the rig's overrides for
// its name; the time's at `fps`.
CameraTolerance ToleranceOf(const RigOptions& rig, const std::string& camera_name, double fps,
                            const ReportedIntrinsicSigma* reported = nullptr,
                            const Intrinsics* believed = nullptr);

// The 18 numbers of a camera's deviation from its believed self.
enum RigParam : int {
  kRigPosition = 0,     // 3: its centre along world X, Y, Z (m)
  kRigAngle = 3,        // 3: its body turned about its own x, y, z (rad)
  kRigFocal = 6,        // 1: fx and fy scaled by 1 + this
  kRigPrincipal = 7,    // 2: cx, cy (px)
  kRigDistortion = 9,   // 8: added to each distortion coefficient
  kRigClock = 17,       // 1: its exposures late by this (s)
  kRigParams = 18,
};
using RigVector = Eigen::Matrix<double, kRigParams, 1>;
using RigJacobian = Eigen::Matrix<double, 3, kRigParams>;

// The variances of a camera's 18 deviations under its tolerance (diagonal).
RigVector DeviationVariances(const CameraTolerance& tolerance);
// The believed camera as deviated: the true camera.
Camera DeviatedCamera(const Camera& believed, const RigVector& deviation);

// d(u, v, r) / d deviation of the ball at X (moving at `velocity`) in the believed camera's
// ideal pixels (sphere_model.h), and d(u, v, r) / d R; only the columns whose variance in
// `variances` is not zero are worked out (the rest are 0). Empty when the camera does not see
// the sphere in front of it.
struct MeasurementSensitivity {
  Mat3 position = Mat3::Zero();      // d(u, v, r) / dX
  Vec3 radius = Vec3::Zero();        // d(u, v, r) / dR
  RigJacobian rig = RigJacobian::Zero();
  double radius_px = 0.0;            // the outline's radius (ideal pixels)
  int rows = 0;                      // the believed camera's image height
};
// A rolling shutter draws a moving ball as the circle through x' = x + u' t(y), y' = y + v' t(y)
// with the rows read at rho = rows / readout: sheared by s = u' / rho, stretched by
// k = 1 / (1 - v' / rho), its size changing by r' / rho per row. The row-time correction puts
// the centre back; what it leaves (to first order) is the centre's row, off by r r' / rho (an
// egg, larger at the rows read first when it approaches), and the outline's mean radius, off
// by r (sqrt((1 + k)^2 + s^2) / 2 - 1): (centre row offset, radius offset) in pixels. The
// believed rig knows the readout: the reconstruction and the online filter predict each
// measurement with it, the analytic sensor draws it.
Vec2 RollingShutterOutlineOffset(const MeasurementSensitivity& s, double readout_s,
                                 const Vec3& velocity_m_s);
// What the first-order outline leaves of the detector's circle fitted to the deformed ball,
// as a random error of each frame: sigma of (u, v, r) in pixels (RowShapeResidual in rig.cc,
// measured with the renderer and the detector in the detector's tests). 0 for a global
// shutter.
Vec3 RowShapeResidualPx(const MeasurementSensitivity& s, double readout_s,
                        const Vec3& velocity_m_s);
// The chance that the detector still finds the deformed ball: sheared or stretched by more
// than about 2.5 px over its outline (r sqrt(s^2 + (k - 1)^2)), it is no circle to the
// detector's outline check and is reported occluded (an egg of the same size is found). A
// logistic measured on the renderer (Detector tests); 1 for a global shutter.
double RowShapeDetectProbability(const MeasurementSensitivity& s, double readout_s,
                                 const Vec3& velocity_m_s);
std::optional<MeasurementSensitivity> SensitivityOf(const Camera& believed, const Vec3& x,
                                                    double radius_m, const Vec3& velocity_m_s,
                                                    const RigVector& variances);

// The time a rolling shutter exposes the row through `v_px`, after the middle row's (the
// frame's time stamp): readout (v - (H - 1) / 2) / H.
double RowTimeS(const Intrinsics& intrinsics, double readout_s, double v_px);

// One true rig: each camera as it really is, its clock's offset and readout, and the ball's
// true radius. Drawn once per trial (the same for all its throws and frames: these errors are
// systematic); a frame's own jitter and a view's out-of-roundness are drawn with the frame.
struct TrueRig {
  std::vector<Camera> cameras;
  std::vector<double> clock_offset_s;
  std::vector<double> jitter_sigma_s;
  std::vector<double> readout_s;
  double radius_m = 0.0;
  double out_of_roundness_m = 0.0;
};
// Draw `draw` of the true rig: camera i from its own stream `streams[i]` (its place in the
// study: a camera is drawn the same whichever others take part) and the radius from the draw's;
// the same whatever the thread count or which draws a run makes. An ideal budget gives the
// believed rig itself.
TrueRig DrawTrueRig(const std::vector<Camera>& believed, const std::vector<int>& streams,
                    const RigBudget& budget, double radius_m, std::uint64_t seed, int draw);
// The rig that is exactly the believed one.
TrueRig BelievedRig(const std::vector<Camera>& believed, double radius_m);

// Which of `draws` true rigs throw `index` of `throws` is observed with (blocks of throws).
int RigOfThrow(int index, int throws, int draws);

}  // namespace throwcam

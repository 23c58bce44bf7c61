#include "imaging/rig.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "core/check.h"
#include "core/random.h"
#include "imaging/sphere_model.h"

namespace throwcam {
namespace {

constexpr std::uint64_t kTrueRigTag = 0x74727565726967ULL;  // "truerig"
// The detector's circle on a rolling shutter's deformed ball, after the first-order outline
// (RollingShutterOutlineOffset) is taken off: sigma of u, v and r as a share of the radius
// times the deformation per row (shear, stretch and growth together). Measured on the
// renderer (Detector.WhatTheRollingShuttersOutlineLeavesAndLosesIsTheModels).
constexpr double kRowShapeResidualCentre = 0.035;
constexpr double kRowShapeResidualRadius = 0.028;
// Where the detector's outline check stops finding a sheared or stretched ball: the logistic's
// midpoint and width in pixels of r sqrt(s^2 + (k - 1)^2) (2.6 px with 2 DN of sensor noise).
constexpr double kRowShapeLostPx = 2.55;
constexpr double kRowShapeLostWidthPx = 0.15;

Mat3 Cross(const Vec3& a) {  // [a]x b = a x b
  Mat3 m;
  m << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return m;
}


}  // namespace

double DefaultSyncSigmaS(Trigger trigger, double fps) {
  switch (trigger) {
    case Trigger::kHardware:
      return 1.0e-6;
    case Trigger::kSoftware:
      return 0.5e-3;
    case Trigger::kFreeRunning:
      return 1.0 / (fps * std::sqrt(12.0));
  }
  return 0.0;
}

double DefaultJitterSigmaS(Trigger trigger) {
  return trigger == Trigger::kHardware ? 0.0 : 0.1e-3;
}

RigOptions RigOptions::Ideal() {
  RigOptions rig;
  rig.extrinsics = {0.0, 0.0};
  rig.intrinsics.focal_sigma = 0.0;
  rig.intrinsics.principal_point_sigma_px = 0.0;
  rig.intrinsics.distortion_sigma.clear();
  rig.time.sync_sigma_s = 0.0;
  rig.time.timestamp_jitter_s = 0.0;
  rig.time.readout_s = 0.0;
  rig.object = {0.0, 0.0};
  return rig;
}

bool RigOptions::IsIdeal() const {
  const auto zero = [](const std::optional<double>& v) { return v && *v == 0.0; };
  const auto all_zero = [](const std::vector<double>& v) {
    return std::all_of(v.begin(), v.end(), [](double x) { return x == 0.0; });
  };
  if (extrinsics.position_sigma_m != 0 || extrinsics.angle_sigma_deg != 0 ||
      intrinsics.focal_sigma != 0 || intrinsics.principal_point_sigma_px != 0 ||
      !all_zero(intrinsics.distortion_sigma) || !zero(time.sync_sigma_s) ||
      !zero(time.timestamp_jitter_s) || time.readout_s != 0 || object.radius_sigma_m != 0 ||
      object.out_of_roundness_m != 0) {
    return false;
  }
  for (const CameraToleranceOverride& c : cameras) {
    for (const std::optional<double>* v :
         {&c.position_sigma_m, &c.angle_sigma_deg, &c.focal_sigma, &c.principal_point_sigma_px,
          &c.sync_sigma_s, &c.timestamp_jitter_s, &c.readout_s}) {
      if (v->value_or(0.0) != 0.0) return false;
    }
    if (c.distortion_sigma && !all_zero(*c.distortion_sigma)) return false;
    // A trigger of its own brings that trigger's default sync unless it is given as 0.
    if (c.trigger && (!c.sync_sigma_s || !c.timestamp_jitter_s)) return false;
  }
  return true;
}

std::optional<RigOptions> RigOptions::FromPreset(std::string_view name) {
  if (name == "ideal") return Ideal();
  return std::nullopt;
}

std::optional<std::string> RigOptions::PresetName() const {
  if (IsIdeal() && cameras.empty() && draws == RigOptions{}.draws &&
      time.trigger == Trigger::kHardware) {
    return "ideal";
  }
  return std::nullopt;
}

bool RigBudget::IsIdeal() const {
  const auto ideal = [](const CameraTolerance& t) {
    return t.position_sigma_m == 0 && t.angle_sigma_rad == 0 && t.focal_sigma == 0 &&
           t.principal_point_sigma_px.isZero() &&
           std::all_of(t.distortion_sigma.begin(), t.distortion_sigma.end(),
                       [](double x) { return x == 0; }) &&
           t.clock_sigma_s == 0 && t.jitter_sigma_s == 0 && t.readout_s == 0;
  };
  return radius_sigma_m == 0 && out_of_roundness_m == 0 && ideal(fallback) &&
         std::all_of(cameras.begin(), cameras.end(), ideal);
}

const CameraTolerance& RigBudget::Of(int index) const {
  return index >= 0 && static_cast<size_t>(index) < cameras.size()
             ? cameras[static_cast<size_t>(index)]
             : fallback;
}

const CameraTolerance& RigBudget::Named(const std::string& name) const {
  for (size_t i = 0; i < names.size() && i < cameras.size(); ++i) {
    if (names[i] == name) return cameras[i];
  }
  return fallback;
}

CameraTolerance ToleranceOf(const RigOptions& rig, const std::string& camera_name, double fps,
                            const ReportedIntrinsicSigma* reported, const Intrinsics* believed) {
  double position = rig.extrinsics.position_sigma_m;
  double angle_deg = rig.extrinsics.angle_sigma_deg;
  double focal = rig.intrinsics.focal_sigma;
  Vec2 principal = Vec2::Constant(rig.intrinsics.principal_point_sigma_px);
  std::vector<double> distortion = rig.intrinsics.distortion_sigma;
  if (reported != nullptr && believed != nullptr && !rig.IsIdeal()) {
    // fx's and fy's sigmas (one of them 0 where the calibration fixed the aspect ratio): the
    // focal length's is the larger share.
    focal = std::max(reported->focal_px.x() / believed->fx_px, reported->focal_px.y() / believed->fy_px);
    principal = reported->principal_point_px;
    if (reported->distortion) distortion = *reported->distortion;
  }
  Trigger trigger = rig.time.trigger;
  std::optional<double> sync = rig.time.sync_sigma_s;
  std::optional<double> jitter = rig.time.timestamp_jitter_s;
  double readout = rig.time.readout_s;
  for (const CameraToleranceOverride& c : rig.cameras) {
    if (c.name != camera_name) continue;
    position = c.position_sigma_m.value_or(position);
    angle_deg = c.angle_sigma_deg.value_or(angle_deg);
    focal = c.focal_sigma.value_or(focal);
    if (c.principal_point_sigma_px) principal = Vec2::Constant(*c.principal_point_sigma_px);
    if (c.distortion_sigma) distortion = *c.distortion_sigma;
    if (c.trigger) {
      // Its own trigger: that trigger's defaults, unless it gives its own figures.
      trigger = *c.trigger;
      sync = c.sync_sigma_s;
      jitter = c.timestamp_jitter_s;
    } else {
      if (c.sync_sigma_s) sync = c.sync_sigma_s;
      if (c.timestamp_jitter_s) jitter = c.timestamp_jitter_s;
    }
    readout = c.readout_s.value_or(readout);
  }
  CameraTolerance t;
  t.position_sigma_m = position;
  t.angle_sigma_rad = DegToRad(angle_deg);
  t.focal_sigma = focal;
  t.principal_point_sigma_px = principal;
  for (size_t i = 0; i < std::min<size_t>(8, distortion.size()); ++i) {
    t.distortion_sigma[i] = distortion[i];
  }
  t.clock_sigma_s = sync.value_or(DefaultSyncSigmaS(trigger, fps));
  t.jitter_sigma_s = jitter.value_or(DefaultJitterSigmaS(trigger));
  t.readout_s = readout;
  return t;
}

RigVector DeviationVariances(const CameraTolerance& t) {
  RigVector v = RigVector::Zero();
  v.segment<3>(kRigPosition).setConstant(t.position_sigma_m * t.position_sigma_m);
  v.segment<3>(kRigAngle).setConstant(t.angle_sigma_rad * t.angle_sigma_rad);
  v[kRigFocal] = t.focal_sigma * t.focal_sigma;
  v.segment<2>(kRigPrincipal) = t.principal_point_sigma_px.cwiseProduct(t.principal_point_sigma_px);
  for (int j = 0; j < 8; ++j) {
    v[kRigDistortion + j] = t.distortion_sigma[static_cast<size_t>(j)] *
                            t.distortion_sigma[static_cast<size_t>(j)];
  }
  v[kRigClock] = t.clock_sigma_s * t.clock_sigma_s;
  return v;
}

Camera DeviatedCamera(const Camera& believed, const RigVector& d) {
  Camera out = believed;
  const Vec3 centre = believed.pose.Center() + d.segment<3>(kRigPosition);
  const Vec3 w = d.segment<3>(kRigAngle);
  Mat3 turn = Mat3::Identity();
  if (w.norm() > 0) turn = Eigen::AngleAxisd(-w.norm(), w.normalized()).toRotationMatrix();
  out.pose.rotation = turn * believed.pose.rotation;
  out.pose.translation = -out.pose.rotation * centre;
  Intrinsics& in = out.intrinsics;
  in.fx_px *= 1.0 + d[kRigFocal];
  in.fy_px *= 1.0 + d[kRigFocal];
  in.cx_px += d[kRigPrincipal];
  in.cy_px += d[kRigPrincipal + 1];
  for (int j = 0; j < 8; ++j) in.distortion[static_cast<size_t>(j)] += d[kRigDistortion + j];
  return out;
}

Vec2 RollingShutterOutlineOffset(const MeasurementSensitivity& s, double readout_s,
                                 const Vec3& velocity_m_s) {
  if (readout_s <= 0 || s.rows <= 0) return Vec2::Zero();
  const Vec3 moving = s.position * velocity_m_s;  // dz / dt
  const double rho = s.rows / readout_s;
  const double k = 1.0 / std::max(0.2, 1.0 - moving.y() / rho);
  const double shear = moving.x() / rho;
  const double r = s.radius_px;
  return Vec2(r * moving.z() / rho, r * (std::sqrt((1 + k) * (1 + k) + shear * shear) / 2 - 1));
}

Vec3 RowShapeResidualPx(const MeasurementSensitivity& s, double readout_s,
                        const Vec3& velocity_m_s) {
  if (readout_s <= 0 || s.rows <= 0) return Vec3::Zero();
  const Vec3 moving = s.position * velocity_m_s;
  const double rho = s.rows / readout_s;
  const double shear = moving.x() / rho;
  const double stretch = moving.y() / rho;
  const double growth = moving.z() / rho;
  const double deformation = std::sqrt(shear * shear + stretch * stretch + growth * growth);
  const double scale = s.radius_px * deformation;
  return Vec3(kRowShapeResidualCentre * scale, kRowShapeResidualCentre * scale,
              kRowShapeResidualRadius * scale);
}

double RowShapeDetectProbability(const MeasurementSensitivity& s, double readout_s,
                                 const Vec3& velocity_m_s) {
  if (readout_s <= 0 || s.rows <= 0) return 1.0;
  const Vec3 moving = s.position * velocity_m_s;
  const double rho = s.rows / readout_s;
  const double skew = s.radius_px * std::hypot(moving.x(), moving.y()) / rho;
  return 1.0 / (1.0 + std::exp(std::min(50.0, (skew - kRowShapeLostPx) / kRowShapeLostWidthPx)));
}

std::optional<MeasurementSensitivity> SensitivityOf(const Camera& believed, const Vec3& x,
                                                    double radius_m, const Vec3& velocity_m_s,
                                                    const RigVector& variances) {
  MeasurementSensitivity out;
  const auto predicted = PredictSphere(believed, x, radius_m, &out.position, &out.radius);
  if (!predicted) return std::nullopt;
  out.radius_px = predicted->radius_px;
  out.rows = believed.intrinsics.height_px;
  const Mat3& j = out.position;
  // The camera moved by +p: the ball, as it sees it, by -p.
  if (variances.segment<3>(kRigPosition).any()) out.rig.middleCols<3>(kRigPosition) = -j;
  if (variances.segment<3>(kRigAngle).any()) {
    // Turned by w about its own axes: C moves by -w x C = [C]x w.
    const Vec3 c = believed.pose.CamFromWorld(x);
    out.rig.middleCols<3>(kRigAngle) = j * believed.pose.rotation.transpose() * Cross(c);
  }
  if (variances[kRigClock] > 0) out.rig.col(kRigClock) = j * velocity_m_s;
  const bool focal = variances[kRigFocal] > 0;
  const bool principal = variances.segment<2>(kRigPrincipal).any();
  const bool distortion = variances.segment<8>(kRigDistortion).any();
  if (!focal && !principal && !distortion) return out;
  const Intrinsics& in = believed.intrinsics;
  const Vec2 uv = predicted->center_px;
  const double r = predicted->radius_px;
  if (!in.HasDistortion() && !distortion) {
    // The ideal pixels are the camera's: u = fx x + cx, r = sqrt(fx fy) rho.
    if (focal) out.rig.col(kRigFocal) << uv.x() - in.cx_px, uv.y() - in.cy_px, r;
    if (principal) {
      out.rig(0, kRigPrincipal) = 1.0;
      out.rig(1, kRigPrincipal + 1) = 1.0;
    }
    return out;
  }
  // The true camera's pixel p_d = K' D'(xy) is taken back to ideal pixels through the believed
  // K and D: d ideal / d p_d = diag(f) (dD/dxy)^-1 diag(1 / f). The radius scales with the
  // focal length and with the lens's local scale sqrt(det dD/dxy).
  const Vec2 xy((uv.x() - in.cx_px) / in.fx_px, (uv.y() - in.cy_px) / in.fy_px);
  const Vec2 xd = in.Distort(xy);
  Mat2 back = in.DistortJacobian(xy).inverse();
  back(0, 1) *= in.fx_px / in.fy_px;
  back(1, 0) *= in.fy_px / in.fx_px;
  if (focal) {
    out.rig.block<2, 1>(0, kRigFocal) = back * Vec2(in.fx_px * xd.x(), in.fy_px * xd.y());
    out.rig(2, kRigFocal) = r;
  }
  if (principal) out.rig.block<2, 2>(0, kRigPrincipal) = back;
  // The believed lens undistorts the moved centre at another point, where its local scale
  // differs: the radius taken back to ideal pixels changes by -r grad(log scale) . dx.
  Vec2 grad = Vec2::Zero();
  if (in.HasDistortion()) {
    constexpr double kStep = 1e-6;
    for (int a = 0; a < 2; ++a) {
      Vec2 plus = xy;
      Vec2 minus = xy;
      plus[a] += kStep;
      minus[a] -= kStep;
      grad[a] = std::log(in.LocalScale(plus) / in.LocalScale(minus)) / (2 * kStep);
    }
  }
  const auto through_scale = [&](int col) {
    const Vec2 dx(out.rig(0, col) / in.fx_px, out.rig(1, col) / in.fy_px);
    out.rig(2, col) -= r * grad.dot(dx);
  };
  if (focal) through_scale(kRigFocal);
  if (principal) {
    through_scale(kRigPrincipal);
    through_scale(kRigPrincipal + 1);
  }
  if (distortion) {
    const double scale = in.LocalScale(xy);
    for (int k = 0; k < 8; ++k) {
      if (variances[kRigDistortion + k] <= 0) continue;
      constexpr double kStep = 1e-6;
      Intrinsics plus = in;
      Intrinsics minus = in;
      plus.distortion[static_cast<size_t>(k)] += kStep;
      minus.distortion[static_cast<size_t>(k)] -= kStep;
      const Vec2 dxd = (plus.Distort(xy) - minus.Distort(xy)) / (2 * kStep);
      out.rig.block<2, 1>(0, kRigDistortion + k) = back * Vec2(in.fx_px * dxd.x(), in.fy_px * dxd.y());
      out.rig(2, kRigDistortion + k) =
          r * (plus.LocalScale(xy) - minus.LocalScale(xy)) / (2 * kStep * scale);
      through_scale(kRigDistortion + k);
    }
  }
  return out;
}

double RowTimeS(const Intrinsics& intrinsics, double readout_s, double v_px) {
  if (readout_s == 0.0) return 0.0;
  return readout_s * (v_px - 0.5 * (intrinsics.height_px - 1)) / intrinsics.height_px;
}

TrueRig BelievedRig(const std::vector<Camera>& believed, double radius_m) {
  TrueRig rig;
  rig.cameras = believed;
  rig.clock_offset_s.assign(believed.size(), 0.0);
  rig.jitter_sigma_s.assign(believed.size(), 0.0);
  rig.readout_s.assign(believed.size(), 0.0);
  rig.radius_m = radius_m;
  return rig;
}

TrueRig DrawTrueRig(const std::vector<Camera>& believed, const std::vector<int>& streams,
                    const RigBudget& budget, double radius_m, std::uint64_t seed, int draw) {
  THROWCAM_CHECK(streams.size() == believed.size(), "streams", streams.size(), "cameras",
                 believed.size());
  TrueRig rig = BelievedRig(believed, radius_m);
  if (budget.IsIdeal()) return rig;
  constexpr std::uint64_t kStreams = 1 << 12;  // per draw: the cameras', then the radius's
  const auto stream = [&](std::uint64_t i) {
    return static_cast<std::uint64_t>(draw) * kStreams + i;
  };
  Rng radius_rng(seed ^ kTrueRigTag, stream(kStreams - 1));
  // (A draw more than half the radius off, a 1-in-10^5 event at the loader's largest sigma, is
  // held at half of it.)
  rig.radius_m = std::max(0.5 * radius_m, radius_m + budget.radius_sigma_m * radius_rng.Normal());
  rig.out_of_roundness_m = budget.out_of_roundness_m;
  for (size_t c = 0; c < believed.size(); ++c) {
    const CameraTolerance& t = budget.Of(static_cast<int>(c));
    const RigVector sd = DeviationVariances(t).cwiseSqrt();
    THROWCAM_CHECK(streams[c] >= 0 && static_cast<std::uint64_t>(streams[c]) < kStreams - 1,
                   "camera stream", streams[c]);
    Rng rng(seed ^ kTrueRigTag, stream(static_cast<std::uint64_t>(streams[c])));
    RigVector d;
    for (int j = 0; j < kRigParams; ++j) d[j] = sd[j] * rng.Normal();  // every draw, any sigma
    rig.cameras[c] = DeviatedCamera(believed[c], d);
    rig.clock_offset_s[c] = d[kRigClock];
    rig.jitter_sigma_s[c] = t.jitter_sigma_s;
    rig.readout_s[c] = t.readout_s;
  }
  return rig;
}

int RigOfThrow(int index, int throws, int draws) {
  const int n = std::max(1, std::min(draws, throws));
  return static_cast<int>(static_cast<long long>(index) * n / std::max(1, throws));
}

}  // namespace throwcam

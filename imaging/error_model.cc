#include "imaging/error_model.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>

#include "core/check.h"
#include "imaging/colour_contrast.h"
#include "imaging/sphere_model.h"
#include "imaging/sphere_projection.h"

namespace throwcam {
namespace {

double LogLogInterpolate(const std::vector<double>& x, const std::vector<double>& y, double at) {
  if (at <= x.front()) return y.front();
  if (at >= x.back()) return y.back();
  const auto hi = std::upper_bound(x.begin(), x.end(), at);
  const size_t i = static_cast<size_t>(hi - x.begin());
  const double t = std::log(at / x[i - 1]) / std::log(x[i] / x[i - 1]);
  return std::exp((1 - t) * std::log(y[i - 1]) + t * std::log(y[i]));
}

// Directions of a Fibonacci lattice on the upper half sphere (sqrt(u^T S u) is even in u).
std::array<Vec3, 64> MakeDesign() {
  std::array<Vec3, 64> design;
  const double golden = kPi * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < 64; ++i) {
    const double z = (i + 0.5) / 64.0;
    const double rho = std::sqrt(1.0 - z * z);
    design[static_cast<size_t>(i)] =
        Vec3(rho * std::cos(golden * i), rho * std::sin(golden * i), z);
  }
  return design;
}

}  // namespace

double NoiseModel::SigmaCenterPx(double r_px) const {
  return LogLogInterpolate(radius_px, sigma_center_px, r_px);
}

double NoiseModel::SigmaRadiusPx(double r_px) const {
  return LogLogInterpolate(radius_px, sigma_radius_px, r_px);
}

double NoiseModel::BiasRadiusPx(double r_px) const {
  if (bias_radius_px.empty()) return 0.0;
  if (r_px <= radius_px.front()) return bias_radius_px.front();
  if (r_px >= radius_px.back()) return bias_radius_px.back();
  const auto hi = std::upper_bound(radius_px.begin(), radius_px.end(), r_px);
  const size_t i = static_cast<size_t>(hi - radius_px.begin());
  const double t = std::log(r_px / radius_px[i - 1]) / std::log(radius_px[i] / radius_px[i - 1]);
  return (1 - t) * bias_radius_px[i - 1] + t * bias_radius_px[i];
}

double NoiseModel::OffAxisFactor(double deg) const {
  if (off_axis_deg.empty()) return 1.0;
  if (deg <= off_axis_deg.front()) return off_axis_factor.front();
  if (deg >= off_axis_deg.back()) return off_axis_factor.back();
  const auto hi = std::upper_bound(off_axis_deg.begin(), off_axis_deg.end(), deg);
  const size_t i = static_cast<size_t>(hi - off_axis_deg.begin());
  const double t = (deg - off_axis_deg[i - 1]) / (off_axis_deg[i] - off_axis_deg[i - 1]);
  return (1 - t) * off_axis_factor[i - 1] + t * off_axis_factor[i];
}

double NoiseModel::SigmaScale(double noise_dn, double contrast_dn) const {
  // 8-bit rounding adds 1/12 DN^2 of noise to every pixel.
  constexpr double kRounding = 1.0 / 12.0;
  double s = std::sqrt((noise_dn * noise_dn + kRounding) /
                       (reference_noise_dn * reference_noise_dn + kRounding));
  if (reference_contrast_dn > 0 && contrast_dn > 0) {
    s *= reference_contrast_dn / std::max(contrast_dn, 0.05 * reference_contrast_dn);
  }
  return s;
}

double NoiseModel::DetectionProbability(double share) const {
  // Without a calibrated row there, the detector's own rule: it places the outline from half
  // of its edge.
  if (detection_share.empty()) return share >= 0.5 ? 1.0 : 0.0;
  if (share < detection_share.front()) return share >= 0.5 ? detection_probability.front() : 0.0;
  if (share == detection_share.front()) return detection_probability.front();
  if (share >= detection_share.back()) return detection_probability.back();
  const auto hi = std::upper_bound(detection_share.begin(), detection_share.end(), share);
  const size_t i = static_cast<size_t>(hi - detection_share.begin());
  const double t = (share - detection_share[i - 1]) / (detection_share[i] - detection_share[i - 1]);
  return (1 - t) * detection_probability[i - 1] + t * detection_probability[i];
}

double SceneModel::NoiseOf(int camera_index) const {
  const auto i = static_cast<size_t>(camera_index);
  return i < camera_noise_dn.size() ? camera_noise_dn[i] : noise_sigma_dn;
}

void NoiseModel::Validate() const {
  THROWCAM_CHECK(!radius_px.empty() && radius_px.size() == sigma_center_px.size() &&
                     radius_px.size() == sigma_radius_px.size(),
                 "noise model rows: radius_px", radius_px.size(), "sigma_center_px",
                 sigma_center_px.size(), "sigma_radius_px", sigma_radius_px.size());
  THROWCAM_CHECK(bias_radius_px.empty() || bias_radius_px.size() == radius_px.size(),
                 "noise model bias_radius_px rows:", bias_radius_px.size());
  for (size_t i = 0; i < radius_px.size(); ++i) {
    THROWCAM_CHECK(radius_px[i] > 0 && sigma_center_px[i] > 0 && sigma_radius_px[i] > 0,
                   "noise model row", i, "must be positive");
    THROWCAM_CHECK(i == 0 || radius_px[i] > radius_px[i - 1],
                   "noise model radius_px must increase, row", i);
  }
  THROWCAM_CHECK(off_axis_deg.size() == off_axis_factor.size(), "noise model off-axis rows: angle",
                 off_axis_deg.size(), "factor", off_axis_factor.size());
  for (size_t i = 1; i < off_axis_deg.size(); ++i) {
    THROWCAM_CHECK(off_axis_deg[i] > off_axis_deg[i - 1],
                   "noise model off_axis_deg must increase, row", i);
  }
  THROWCAM_CHECK(detection_share.size() == detection_probability.size(),
                 "noise model detection rows: share", detection_share.size(), "probability",
                 detection_probability.size());
  for (size_t i = 1; i < detection_share.size(); ++i) {
    THROWCAM_CHECK(detection_share[i] > detection_share[i - 1],
                   "noise model detection_share must increase, row", i);
  }
}

std::optional<Measurement> AnalyticMeasurement(const Camera& camera, int camera_index,
                                               const Vec3& center_in_world, double radius_m,
                                               const NoiseModel& noise) {
  const SphereImage image = ProjectSphere(camera, center_in_world, radius_m);
  if (image.visibility != Visibility::kInImage) return std::nullopt;
  // The detector sees a ball whose outline comes within a pixel of the border as touching it
  // (its anti-aliased edge reaches the last pixel) and drops it: so does the model.
  MountShift shift;  // none unless the planner holds the views within a mounting tolerance
  if (noise.mount_position_m > 0 || noise.mount_angle_rad > 0) {
    shift = MountingShift(camera, center_in_world, radius_m, noise.mount_position_m,
                          noise.mount_angle_rad);
  }
  const Vec4& b = image.bounds_px;
  const double margin_u = noise.border_margin_px + shift.u_px + shift.radius_px;
  const double margin_v = noise.border_margin_px + shift.v_px + shift.radius_px;
  if (b[0] < margin_u || b[1] < margin_v || b[2] > camera.intrinsics.width_px - 1 - margin_u ||
      b[3] > camera.intrinsics.height_px - 1 - margin_v) {
    return std::nullopt;
  }
  const auto predicted = PredictSphere(camera, center_in_world, radius_m);
  if (!predicted) return std::nullopt;
  Measurement ideal;
  ideal.camera = camera_index;
  ideal.visible = true;
  ideal.center_px = predicted->center_px;
  ideal.radius_px = predicted->radius_px;
  // The detector sees, and its noise table is indexed by, the radius in the image: through a
  // fisheye 55 degrees off its axis that is less than half the ideal pinhole's.
  Measurement m = FromIdealPixels(camera, ideal);
  // The radius limits with the mounting's growth, in the same proportion through the lens.
  const double grow = 1.0 + shift.radius_px / predicted->radius_px;
  const double shrink = std::max(0.0, 1.0 - shift.radius_px / predicted->radius_px);
  if (m.radius_px * shrink < noise.min_radius_px || m.radius_px * grow > noise.max_radius_px) {
    return std::nullopt;
  }
  const double off_axis = OffAxisDeg(camera, center_in_world);
  if (off_axis > noise.max_off_axis_deg) return std::nullopt;
  const double factor = noise.OffAxisFactor(off_axis);
  m.sigma_center_px = factor * noise.SigmaCenterPx(m.radius_px);
  m.sigma_radius_px = factor * noise.SigmaRadiusPx(m.radius_px);
  return m;
}

MountShift MountingShift(const Camera& camera, const Vec3& center_in_world, double radius_m,
                         double position_m, double angle_rad) {
  MountShift out;
  Mat3 jacobian;  // d(u, v, r) / d(X in world) = d(u, v, r) / dC R
  if (!PredictSphere(camera, center_in_world, radius_m, &jacobian)) return out;
  const Vec3 c = camera.pose.CamFromWorld(center_in_world);
  const auto add = [&](const Vec3& dh) {
    out.u_px += std::abs(dh.x());
    out.v_px += std::abs(dh.y());
    out.radius_px += std::abs(dh.z());
  };
  const Mat3 d_dc = jacobian * camera.pose.rotation.transpose();
  for (int k = 0; k < 3; ++k) {
    // The centre moved by p along world axis k: C moves by -p R e_k, as the ball by +p e_k.
    if (position_m > 0) add(position_m * jacobian.col(k));
    // Turned by a about its own axis k (cam' = turn^T cam, turn ~ I + [w]x): dC = -w x C.
    if (angle_rad > 0) add(d_dc * (-angle_rad * Vec3::Unit(k).cross(c)));
  }
  // Second order, and the outline's extent growing a little faster than its equivalent radius
  // off the axis: measured within 7 % at 0.2 m (error_model_test), held at 10 %.
  constexpr double kSlack = 1.1;
  out.u_px *= kSlack;
  out.v_px *= kSlack;
  out.radius_px *= kSlack;
  return out;
}


ViewAssessment AssessView(const Camera& camera, int camera_index, const Vec3& x, double radius_m,
                          const NoiseModel& noise, const SceneModel& scene) {
  ViewAssessment a;
  std::optional<Measurement> m = AnalyticMeasurement(camera, camera_index, x, radius_m, noise);
  if (!m) return a;
  a.in_view = true;
  double scale = noise.SigmaScale(scene.NoiseOf(camera_index), 0.0);
  if (scene.world) {
    const World& world = *scene.world;
    const Vec3 origin = camera.pose.Center();
    const double d = (x - origin).norm();
    const Vec3 u = (x - origin) / d;
    // The centre ray: a surface before the ball hides it; the first one beyond is what the
    // ball's blob is seen against.
    const std::optional<WorldHit> behind = world.Intersect(origin, u);
    if (behind && behind->t_m < d - radius_m) {
      a.hidden = true;
      return a;
    }
    const Vec3 e1 = u.unitOrthogonal();
    const Vec3 e2 = u.cross(e1);
    const Vec3 light = scene.light_direction.normalized();
    // The ball's colour as the detector measures it: its lit side facing the camera.
    const Vec3 ball =
        (scene.ambient + (1.0 - scene.ambient) * std::max(0.0, -u.dot(light))) * scene.ball_rgb;
    const double ff = ball.squaredNorm();
    // Rays on the outline (a twentieth of a pixel inside): a surface nearer than the ball along
    // one hides part of it. The detector sees the cut, and refuses the ball, where that surface
    // is distinct from the ball; one of the ball's own colour looks to it like the ball over
    // a background of its hue, which carries no information and no bias, so that part of the
    // outline only counts as not distinct. Rays 1.5 px outside the outline: the plant it is
    // seen against.
    const double limb = std::asin(std::min(1.0, radius_m / d));
    const double inner = std::max(0.0, limb - 0.05 / camera.intrinsics.fx_px);
    const double beta = limb + 1.5 / camera.intrinsics.fx_px;
    constexpr int kRim = 8;
    // kRim directions at `angle` from the centre ray, around it.
    auto ring = [&](double angle) {
      std::array<Vec3, kRim> dirs;
      for (int j = 0; j < kRim; ++j) {
        const double phi = 2.0 * kPi * j / kRim;
        dirs[static_cast<size_t>(j)] =
            std::cos(angle) * u + std::sin(angle) * (std::cos(phi) * e1 + std::sin(phi) * e2);
      }
      return dirs;
    };
    const std::array<Vec3, kRim> rim_dirs = ring(inner);
    // Where the rim rays meet the ball's near side.
    const double along = d * std::cos(inner);
    const double across = d * std::sin(inner);
    std::array<double, kRim> t_ball;
    t_ball.fill(along - std::sqrt(std::max(0.0, radius_m * radius_m - across * across)));
    std::array<bool, kRim> cut{};
    world.OccludedMany(origin, rim_dirs, t_ball, cut);
    std::array<std::optional<Vec3>, kRim> covered;  // the colour of a nearer surface on the rim
    for (size_t j = 0; j < kRim; ++j) {
      if (!cut[j]) continue;
      if (const std::optional<WorldHit> near = world.Intersect(origin, rim_dirs[j], t_ball[j])) {
        const Vec3 colour = world.Shade(*near, light, scene.ambient);
        if (ColoursDistinct(ball, colour)) {
          a.hidden = true;
          return a;
        }
        covered[j] = colour;
      }
    }
    std::array<std::optional<WorldHit>, kRim> outside;
    world.IntersectMany(origin, ring(beta), outside);
    double information = 0.0;
    int distinct = 0;
    int brightness = 0;
    for (size_t j = 0; j < kRim; ++j) {
      const std::optional<WorldHit>& hit = outside[j];
      const Vec3 bg =
          covered[j].value_or(hit ? world.Shade(*hit, light, scene.ambient) : Vec3::Zero());
      const double bb = bg.squaredNorm();
      const double fb = ball.dot(bg);
      const double det = ff * bb - fb * fb;
      // The detector's per-pixel coverage precision (det / |F|^2, detector.cc).
      if (det > 0.05 * ff * bb) {
        information += det / ff;
      } else if (BrightnessDistinct(ball, bg)) {
        ++brightness;
      }
      distinct += ColoursDistinct(ball, bg) ? 1 : 0;
    }
    a.contrast_dn = std::sqrt(information / kRim);
    a.distinct_share = static_cast<double>(distinct) / kRim;
    a.brightness_share = distinct > 0 ? static_cast<double>(brightness) / distinct : 0.0;
    a.detect_probability = noise.DetectionProbability(a.distinct_share);
    // The detector finds the ball as a blob of pixels that changed: behind its centre the
    // plant must differ from it.
    const Vec3 bg = behind ? world.Shade(*behind, light, scene.ambient) : Vec3::Zero();
    a.changes = (ball - bg).cwiseAbs().maxCoeff() >= scene.change_threshold_dn;
    if (!a.changes) a.detect_probability = 0.0;
    scale = noise.SigmaScale(scene.NoiseOf(camera_index), a.contrast_dn);
  } else {
    a.detect_probability = 1.0;
  }
  if (a.detect_probability < 0.5) return a;
  const double fb = a.brightness_share;
  m->sigma_center_px =
      std::hypot(scale * m->sigma_center_px, fb * noise.brightness_sigma_center_px);
  m->sigma_radius_px =
      std::hypot(scale * m->sigma_radius_px, fb * noise.brightness_sigma_radius_px);
  a.measurement = m;
  return a;
}

std::optional<Mat3> PredictCovariance(const std::vector<Camera>& cameras,
                                      const Vec3& center_in_world, double radius_m,
                                      const NoiseModel& noise, int* cameras_seeing) {
  double lost = 0.0;
  return PredictCovariance(cameras, center_in_world, radius_m, noise, SceneModel{}, &lost,
                           cameras_seeing);
}

CameraContribution ContributionOf(const Camera& camera, int camera_index,
                                  const Vec3& center_in_world, double radius_m,
                                  const NoiseModel& noise, const SceneModel& scene) {
  CameraContribution out;
  const ViewAssessment view =
      AssessView(camera, camera_index, center_in_world, radius_m, noise, scene);
  out.detect_probability = view.detect_probability;
  const std::optional<Measurement>& m = view.measurement;
  if (!m) return out;
  const Measurement ideal = ToIdealPixels(camera, *m);
  Mat3 j;
  PredictSphere(camera, center_in_world, radius_m, &j);
  out.information = j.transpose() * MeasurementWeight(camera, ideal) * j;
  out.measured = true;
  return out;
}

BudgetedContribution BudgetedContributionOf(const Camera& camera, int camera_index,
                                            const Vec3& center_in_world, const Vec3& velocity_m_s,
                                            double radius_m, const NoiseModel& noise,
                                            const SceneModel& scene,
                                            const CameraTolerance& tolerance,
                                            const RigVector& variances, double out_of_roundness_m) {
  BudgetedContribution out;
  const ViewAssessment view =
      AssessView(camera, camera_index, center_in_world, radius_m, noise, scene);
  out.detect_probability = view.detect_probability;
  const std::optional<Measurement>& m = view.measurement;
  if (!m) return out;
  const std::optional<MeasurementSensitivity> sens =
      SensitivityOf(camera, center_in_world, radius_m, velocity_m_s, variances);
  if (!sens) return out;
  // A rolling shutter's ball sheared past a circle is lost as the detector loses it.
  // (AssessView's rule: a view the detector more likely loses than finds brings nothing.)
  out.detect_probability *= RowShapeDetectProbability(*sens, tolerance.readout_s, velocity_m_s);
  if (out.detect_probability < 0.5) return out;
  const Measurement ideal = ToIdealPixels(camera, *m);
  const MeasurementCovariance c =
      BudgetCovariance(*sens, MeasurementWeight(camera, ideal).inverse(), tolerance, variances,
                       out_of_roundness_m, velocity_m_s);
  out.view = MakeBudgetedView(*sens, velocity_m_s, c, variances);
  out.measured = true;
  return out;
}

std::vector<FrameBudgetForecast> FuseFlightBudget(
    const std::vector<std::vector<const BudgetedContribution*>>& frames,
    const std::vector<double>& clock_sigma_s, double radius_sigma_m) {
  ErrorFusion fusion(static_cast<int>(frames.size()), radius_sigma_m, clock_sigma_s);
  std::vector<FrameBudgetForecast> out(frames.size());
  for (size_t k = 0; k < frames.size(); ++k) {
    double lost = 1.0;
    int seeing = 0;
    for (size_t c = 0; c < frames[k].size(); ++c) {
      const BudgetedContribution* b = frames[k][c];
      lost *= 1.0 - b->detect_probability;
      if (!b->measured) continue;
      fusion.Add(static_cast<int>(k), static_cast<int>(c), &b->view);
      ++seeing;
    }
    out[k].lost_probability = seeing == 0 ? 1.0 : lost;
  }
  const std::vector<std::optional<FrameErrorBudget>> solved = fusion.Solve();
  for (size_t k = 0; k < frames.size(); ++k) out[k].budget = solved[k];
  return out;
}

std::vector<FrameBudgetForecast> PredictFlightBudget(const std::vector<Camera>& cameras,
                                                     const std::vector<Vec3>& positions_m,
                                                     const std::vector<Vec3>& velocities_m_s,
                                                     double radius_m, const NoiseModel& noise,
                                                     const SceneModel& scene,
                                                     const RigBudget& budget) {
  THROWCAM_CHECK(positions_m.size() == velocities_m_s.size(), "positions", positions_m.size(),
                 "velocities", velocities_m_s.size());
  std::vector<RigVector> variances;
  std::vector<double> clocks;
  for (size_t c = 0; c < cameras.size(); ++c) {
    variances.push_back(DeviationVariances(budget.Of(static_cast<int>(c))));
    clocks.push_back(budget.Of(static_cast<int>(c)).clock_sigma_s);
  }
  std::vector<std::vector<BudgetedContribution>> views(positions_m.size());
  std::vector<std::vector<const BudgetedContribution*>> frames(positions_m.size());
  for (size_t k = 0; k < positions_m.size(); ++k) {
    for (size_t c = 0; c < cameras.size(); ++c) {
      views[k].push_back(BudgetedContributionOf(
          cameras[c], static_cast<int>(c), positions_m[k], velocities_m_s[k], radius_m, noise,
          scene, budget.Of(static_cast<int>(c)), variances[c], budget.out_of_roundness_m));
    }
    for (const BudgetedContribution& b : views[k]) frames[k].push_back(&b);
  }
  return FuseFlightBudget(frames, clocks, budget.radius_sigma_m);
}

std::optional<Mat3> FusedInformation::Result(double* lost_probability, int* cameras_seeing) const {
  if (cameras_seeing) *cameras_seeing = seeing_;
  if (lost_probability) *lost_probability = seeing_ == 0 ? 1.0 : lost_;
  if (seeing_ == 0) return std::nullopt;
  Eigen::SelfAdjointEigenSolver<Mat3> eig(information_);
  if (eig.eigenvalues()[0] <= 1e-12 * eig.eigenvalues()[2]) return std::nullopt;
  return information_;
}

std::optional<Mat3> PredictInformation(const std::vector<Camera>& cameras,
                                       const Vec3& center_in_world, double radius_m,
                                       const NoiseModel& noise, const SceneModel& scene,
                                       double* lost_probability, int* cameras_seeing) {
  FusedInformation fused;
  for (size_t i = 0; i < cameras.size(); ++i) {
    fused.Add(
        ContributionOf(cameras[i], static_cast<int>(i), center_in_world, radius_m, noise, scene));
  }
  return fused.Result(lost_probability, cameras_seeing);
}

std::optional<Mat3> PredictCovariance(const std::vector<Camera>& cameras,
                                      const Vec3& center_in_world, double radius_m,
                                      const NoiseModel& noise, const SceneModel& scene,
                                      double* lost_probability, int* cameras_seeing) {
  const std::optional<Mat3> information = PredictInformation(
      cameras, center_in_world, radius_m, noise, scene, lost_probability, cameras_seeing);
  if (!information) return std::nullopt;
  return information->inverse();
}

double ExpectedErrorNorm(const Mat3& covariance) {
  static const std::array<Vec3, 64> kDesign = MakeDesign();
  double sum = 0.0;
  for (const Vec3& u : kDesign) sum += std::sqrt(std::max(0.0, u.dot(covariance * u)));
  return std::sqrt(8.0 / kPi) * sum / 64.0;
}

Measurement AnalyticSensor::MeasureMoving(int camera_index, const Vec3& center_in_world,
                                          const Vec3& velocity_m_s,
                                          const Vec3& acceleration_m_s2, double readout_s,
                                          double radius_m, Rng& rng) const {
  if (readout_s <= 0) return Measure(camera_index, center_in_world, radius_m, rng);
  const Camera& camera = cameras_[static_cast<size_t>(camera_index)];
  Vec3 at = center_in_world;
  for (int step = 0; step < 4; ++step) {
    const auto seen = PredictSphere(camera, at, radius_m);
    if (!seen) break;
    Measurement ideal;
    ideal.visible = true;
    ideal.center_px = seen->center_px;
    const double tau =
        RowTimeS(camera.intrinsics, readout_s, FromIdealPixels(camera, ideal).center_px.y());
    at = center_in_world + velocity_m_s * tau + 0.5 * tau * tau * acceleration_m_s2;
  }
  Measurement m = Measure(camera_index, at, radius_m, rng);
  // Drawn either way, as Measure's are.
  const Vec3 shape_noise(rng.Normal(), rng.Normal(), rng.Normal());
  const double kept = rng.Uniform(0, 1);
  if (!m.visible) return m;
  if (const auto sens = SensitivityOf(camera, at, radius_m, velocity_m_s, RigVector::Zero())) {
    if (kept >= RowShapeDetectProbability(*sens, readout_s, velocity_m_s)) {
      Measurement none;
      none.camera = camera_index;
      return none;
    }
    const Vec2 off = RollingShutterOutlineOffset(*sens, readout_s, velocity_m_s);
    const Vec3 residual =
        RowShapeResidualPx(*sens, readout_s, velocity_m_s).cwiseProduct(shape_noise);
    m.center_px += Vec2(residual.x(), off.x() + residual.y());
    m.radius_px += off.y() + residual.z();
  }
  return m;
}

Measurement AnalyticSensor::Measure(int camera_index, const Vec3& center_in_world, double radius_m,
                                    Rng& rng) const {
  const Camera& camera = cameras_[static_cast<size_t>(camera_index)];
  const ViewAssessment view =
      AssessView(camera, camera_index, center_in_world, radius_m, noise_, scene_);
  // Draw the noise and the detection either way, so a camera's draws do not depend on what it
  // saw before.
  const double nu = rng.Normal();
  const double nv = rng.Normal();
  const double nr = rng.Normal();
  const double detected = rng.Uniform(0, 1);
  const std::optional<Measurement>& m = view.measurement;
  if (!m || detected >= view.detect_probability) {
    Measurement none;
    none.camera = camera_index;
    return none;
  }
  Measurement out = *m;
  out.center_px += Vec2(nu, nv) * out.sigma_center_px;
  out.radius_px += nr * out.sigma_radius_px;
  return out;
}

}  // namespace throwcam

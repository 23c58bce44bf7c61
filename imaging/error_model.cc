#include "imaging/error_model.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>

#include "core/check.h"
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
}

std::optional<Measurement> AnalyticMeasurement(const Camera& camera, int camera_index,
                                               const Vec3& center_in_world, double radius_m,
                                               const NoiseModel& noise) {
  const SphereImage image = ProjectSphere(camera, center_in_world, radius_m);
  if (image.visibility != Visibility::kInImage) return std::nullopt;
  // The detector sees a ball whose outline comes within a pixel of the border as touching it
  // (its anti-aliased edge reaches the last pixel) and drops it: so does the model.
  const Vec4& b = image.bounds_px;
  const double margin = noise.border_margin_px;
  if (b[0] < margin || b[1] < margin || b[2] > camera.intrinsics.width_px - 1 - margin ||
      b[3] > camera.intrinsics.height_px - 1 - margin) {
    return std::nullopt;
  }
  const auto predicted = PredictSphere(camera, center_in_world, radius_m);
  if (!predicted || predicted->radius_px < noise.min_radius_px) return std::nullopt;
  Measurement m;
  m.camera = camera_index;
  m.visible = true;
  m.center_px = predicted->center_px;
  m.radius_px = predicted->radius_px;
  m.sigma_center_px = noise.SigmaCenterPx(m.radius_px);
  m.sigma_radius_px = noise.SigmaRadiusPx(m.radius_px);
  return FromIdealPixels(camera, m);
}

std::optional<Mat3> PredictCovariance(const std::vector<Camera>& cameras,
                                      const Vec3& center_in_world, double radius_m,
                                      const NoiseModel& noise, int* cameras_seeing) {
  Mat3 information = Mat3::Zero();
  int seeing = 0;
  for (size_t i = 0; i < cameras.size(); ++i) {
    const auto m =
        AnalyticMeasurement(cameras[i], static_cast<int>(i), center_in_world, radius_m, noise);
    if (!m) continue;
    const Measurement ideal = ToIdealPixels(cameras[i], *m);
    Mat3 j;
    PredictSphere(cameras[i], center_in_world, radius_m, &j);
    const double wc = 1.0 / (ideal.sigma_center_px * ideal.sigma_center_px);
    const Vec3 w(wc, wc, 1.0 / (ideal.sigma_radius_px * ideal.sigma_radius_px));
    information += j.transpose() * w.asDiagonal() * j;
    ++seeing;
  }
  if (cameras_seeing) *cameras_seeing = seeing;
  if (seeing == 0) return std::nullopt;
  Eigen::SelfAdjointEigenSolver<Mat3> eig(information);
  if (eig.eigenvalues()[0] <= 1e-12 * eig.eigenvalues()[2]) return std::nullopt;
  return information.inverse();
}

double ExpectedErrorNorm(const Mat3& covariance) {
  static const std::array<Vec3, 64> kDesign = MakeDesign();
  double sum = 0.0;
  for (const Vec3& u : kDesign) sum += std::sqrt(std::max(0.0, u.dot(covariance * u)));
  return std::sqrt(8.0 / kPi) * sum / 64.0;
}

Measurement AnalyticSensor::Measure(int camera_index, const Vec3& center_in_world, double radius_m,
                                    Rng& rng) const {
  const Camera& camera = cameras_[static_cast<size_t>(camera_index)];
  const auto m = AnalyticMeasurement(camera, camera_index, center_in_world, radius_m, noise_);
  // Draw the noise either way, so a camera's draws do not depend on what it saw before.
  const double nu = rng.Normal();
  const double nv = rng.Normal();
  const double nr = rng.Normal();
  if (!m) {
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

#include "imaging/sensor.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/check.h"

namespace throwcam {

Intrinsics Intrinsics::Ideal(const SensorOptions& sensor) {
  THROWCAM_CHECK(sensor.pixel_pitch_m > 0 && sensor.focal_length_m > 0,
                 "pixel_pitch_m =", sensor.pixel_pitch_m,
                 "focal_length_m =", sensor.focal_length_m);
  THROWCAM_CHECK(sensor.resolution_px[0] > 0 && sensor.resolution_px[1] > 0,
                 "resolution_px =", sensor.resolution_px[0], sensor.resolution_px[1]);
  Intrinsics k;
  k.width_px = sensor.resolution_px[0];
  k.height_px = sensor.resolution_px[1];
  k.fx_px = k.fy_px = sensor.focal_length_m / sensor.pixel_pitch_m;
  k.cx_px = (k.width_px - 1) / 2.0;
  k.cy_px = (k.height_px - 1) / 2.0;
  k.model = sensor.lens.value_or(LensModel::kRadialTangential);
  return k;
}

Mat3 Intrinsics::K() const {
  Mat3 k;
  k << fx_px, 0, cx_px, 0, fy_px, cy_px, 0, 0, 1;
  return k;
}

bool Intrinsics::HasDistortion() const {
  if (model == LensModel::kEquidistant) return true;  // even an ideal fisheye is no pinhole
  for (double d : distortion) {
    if (d != 0.0) return true;
  }
  return false;
}

double Intrinsics::HorizontalFovRad() const { return 2.0 * std::atan(width_px / (2.0 * fx_px)); }

namespace {

// The rational model's radial factor N(r2) / D(r2) and its derivative in r2.
void RationalRadial(const std::array<double, 8>& d, double r2, double* radial, double* d_r2) {
  const auto& [k1, k2, p1, p2, k3, k4, k5, k6] = d;
  const double n = 1.0 + r2 * (k1 + r2 * (k2 + r2 * k3));
  const double dn = k1 + r2 * (2.0 * k2 + 3.0 * r2 * k3);
  const double den = 1.0 + r2 * (k4 + r2 * (k5 + r2 * k6));
  const double dden = k4 + r2 * (2.0 * k5 + 3.0 * r2 * k6);
  *radial = n / den;
  *d_r2 = (dn * den - n * dden) / (den * den);
}

// theta_d(theta) = theta (1 + k1 theta^2 + k2 theta^4 + k3 theta^6 + k4 theta^8), and its
// derivative.
double ThetaD(const std::array<double, 8>& d, double theta, double* derivative) {
  const double t2 = theta * theta;
  const double poly = 1.0 + t2 * (d[0] + t2 * (d[1] + t2 * (d[2] + t2 * d[3])));
  if (derivative) {
    *derivative = 1.0 + t2 * (3.0 * d[0] + t2 * (5.0 * d[1] + t2 * (7.0 * d[2] + t2 * 9.0 * d[3])));
  }
  return theta * poly;
}

}  // namespace

Vec2 Intrinsics::Distort(const Vec2& xy) const {
  const double x = xy.x();
  const double y = xy.y();
  const double r2 = x * x + y * y;
  if (model == LensModel::kEquidistant) {
    const double r = std::sqrt(r2);
    if (r < 1e-12) return xy;  // theta_d / r -> 1
    return (ThetaD(distortion, std::atan(r), nullptr) / r) * xy;
  }
  const double p1 = distortion[2], p2 = distortion[3];
  double radial = 0.0, unused = 0.0;
  RationalRadial(distortion, r2, &radial, &unused);
  return {x * radial + 2.0 * p1 * x * y + p2 * (r2 + 2.0 * x * x),
          y * radial + p1 * (r2 + 2.0 * y * y) + 2.0 * p2 * x * y};
}

double Intrinsics::LocalScale(const Vec2& xy) const {
  if (!HasDistortion()) return 1.0;
  return std::sqrt(std::abs(DistortJacobian(xy).determinant()));
}

Mat2 Intrinsics::DistortJacobian(const Vec2& xy) const {
  const double x = xy.x();
  const double y = xy.y();
  const double r2 = x * x + y * y;
  if (model == LensModel::kEquidistant) {
    const double r = std::sqrt(r2);
    if (r < 1e-12) return Mat2::Identity();
    // D = s(r) xy with s = theta_d / r: dD = s I + xy (ds/dr) (xy / r)^T.
    double dtheta_d = 0.0;
    const double theta = std::atan(r);
    const double s = ThetaD(distortion, theta, &dtheta_d) / r;
    const double ds_dr = (dtheta_d / (1.0 + r2) - s) / r;
    return s * Mat2::Identity() + (ds_dr / r) * xy * xy.transpose();
  }
  const double p1 = distortion[2], p2 = distortion[3];
  double radial = 0.0, d_radial_d_r2 = 0.0;
  RationalRadial(distortion, r2, &radial, &d_radial_d_r2);
  Mat2 j;
  j(0, 0) = radial + 2.0 * x * x * d_radial_d_r2 + 2.0 * p1 * y + 6.0 * p2 * x;
  j(0, 1) = 2.0 * x * y * d_radial_d_r2 + 2.0 * p1 * x + 2.0 * p2 * y;
  j(1, 0) = 2.0 * x * y * d_radial_d_r2 + 2.0 * p1 * x + 2.0 * p2 * y;
  j(1, 1) = radial + 2.0 * y * y * d_radial_d_r2 + 6.0 * p1 * y + 2.0 * p2 * x;
  return j;
}

Vec2 Intrinsics::Undistort(const Vec2& xy_distorted) const {
  if (!HasDistortion()) return xy_distorted;
  if (model == LensModel::kEquidistant) {
    // Radial: theta from theta_d by Newton's method, then r = tan theta along the direction.
    const double theta_d = xy_distorted.norm();
    if (theta_d < 1e-12) return xy_distorted;
    constexpr double kLast = 1.5707963267948966 - 1e-9;  // just short of 90 degrees
    // Newton converges in a handful of steps; once rounding keeps the residual from shrinking
    // (it need not fall below 1e-15 near 90 degrees), more steps only cost time.
    double theta = std::min(theta_d, kLast);
    double last = std::numeric_limits<double>::infinity();
    for (int iter = 0; iter < 50; ++iter) {
      double slope = 0.0;
      const double residual = ThetaD(distortion, theta, &slope) - theta_d;
      if (std::abs(residual) < 1e-15 || !(std::abs(residual) < last)) break;
      last = std::abs(residual);
      if (!(slope > 0.0)) break;  // past the lens's monotone range
      theta = std::clamp(theta - residual / slope, 0.0, kLast);
    }
    return (std::tan(theta) / theta_d) * xy_distorted;
  }
  return Undistort(xy_distorted, xy_distorted);
}

Vec2 Intrinsics::Undistort(const Vec2& xy_distorted, const Vec2& start, double* residual) const {
  if (residual) *residual = 0.0;
  if (!HasDistortion()) return xy_distorted;
  if (model == LensModel::kEquidistant) {
    const Vec2 xy = Undistort(xy_distorted);
    if (residual) *residual = (Distort(xy) - xy_distorted).norm();
    return xy;
  }
  // Newton's method on Distort(xy) = xy_distorted: converges to machine precision within the
  // lens's valid field, unlike the plain fixed-point iteration.
  Vec2 xy = start;
  double last = std::numeric_limits<double>::infinity();
  double at = std::numeric_limits<double>::quiet_NaN();  // the residual at xy, once known
  for (int iter = 0; iter < 30; ++iter) {
    const Vec2 r = Distort(xy) - xy_distorted;
    at = r.norm();
    if (at < 1e-15 || !(at < last)) break;
    last = at;
    xy -= DistortJacobian(xy).lu().solve(r);
    at = std::numeric_limits<double>::quiet_NaN();
  }
  if (residual) *residual = std::isnan(at) ? (Distort(xy) - xy_distorted).norm() : at;
  return xy;
}

std::vector<Vec2> Intrinsics::NormalizedGrid() const {
  std::vector<Vec2> out(static_cast<size_t>(width_px) * static_cast<size_t>(height_px));
  const auto distorted = [&](int u, int v) {
    return Vec2((u - cx_px) / fx_px, (v - cy_px) / fy_px);
  };
  const bool newton = HasDistortion() && model == LensModel::kRadialTangential;
  for (int v = 0; v < height_px; ++v) {
    Vec2* row = &out[static_cast<size_t>(v) * static_cast<size_t>(width_px)];
    const Vec2* above = v > 0 ? row - width_px : nullptr;
    const Vec2* above2 = v > 1 ? row - 2 * width_px : nullptr;
    for (int u = 0; u < width_px; ++u) {
      const Vec2 d = distorted(u, v);
      if (!newton) {
        row[u] = HasDistortion() ? Undistort(d) : d;
        continue;
      }
      // Linear extrapolation from the two pixels to the left (or above, at a row's start).
      Vec2 start = d;
      if (u > 1) {
        start = 2.0 * row[u - 1] - row[u - 2];
      } else if (above2) {
        start = 2.0 * above[u] - above2[u];
      } else if (u > 0) {
        start = row[u - 1];
      } else if (above) {
        start = above[u];
      }
      double residual = 0.0;
      row[u] = Undistort(d, start, &residual);
      if (!(residual < 1e-12)) {  // a neighbour off the lens's field, or the start too far
        double cold = 0.0;
        const Vec2 xy = Undistort(d, d, &cold);
        if (cold < residual || std::isnan(residual)) row[u] = xy;
      }
    }
  }
  return out;
}

Vec2 Intrinsics::PixelFromNormalized(const Vec2& xy) const {
  const Vec2 d = HasDistortion() ? Distort(xy) : xy;
  return {fx_px * d.x() + cx_px, fy_px * d.y() + cy_px};
}

Vec2 Intrinsics::NormalizedFromPixel(const Vec2& uv) const {
  const Vec2 d((uv.x() - cx_px) / fx_px, (uv.y() - cy_px) / fy_px);
  return Undistort(d);
}

}  // namespace throwcam

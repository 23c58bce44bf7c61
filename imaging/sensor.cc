#include "imaging/sensor.h"

#include <cmath>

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
  return k;
}

Mat3 Intrinsics::K() const {
  Mat3 k;
  k << fx_px, 0, cx_px, 0, fy_px, cy_px, 0, 0, 1;
  return k;
}

bool Intrinsics::HasDistortion() const {
  for (double d : distortion) {
    if (d != 0.0) return true;
  }
  return false;
}

double Intrinsics::HorizontalFovRad() const { return 2.0 * std::atan(width_px / (2.0 * fx_px)); }

Vec2 Intrinsics::Distort(const Vec2& xy) const {
  const auto& [k1, k2, p1, p2, k3] = distortion;
  const double x = xy.x();
  const double y = xy.y();
  const double r2 = x * x + y * y;
  const double radial = 1.0 + r2 * (k1 + r2 * (k2 + r2 * k3));
  return {x * radial + 2.0 * p1 * x * y + p2 * (r2 + 2.0 * x * x),
          y * radial + p1 * (r2 + 2.0 * y * y) + 2.0 * p2 * x * y};
}

Mat2 Intrinsics::DistortJacobian(const Vec2& xy) const {
  const auto& [k1, k2, p1, p2, k3] = distortion;
  const double x = xy.x();
  const double y = xy.y();
  const double r2 = x * x + y * y;
  const double radial = 1.0 + r2 * (k1 + r2 * (k2 + r2 * k3));
  const double d_radial_d_r2 = k1 + r2 * (2.0 * k2 + 3.0 * r2 * k3);
  Mat2 j;
  j(0, 0) = radial + 2.0 * x * x * d_radial_d_r2 + 2.0 * p1 * y + 6.0 * p2 * x;
  j(0, 1) = 2.0 * x * y * d_radial_d_r2 + 2.0 * p1 * x + 2.0 * p2 * y;
  j(1, 0) = 2.0 * x * y * d_radial_d_r2 + 2.0 * p1 * x + 2.0 * p2 * y;
  j(1, 1) = radial + 2.0 * y * y * d_radial_d_r2 + 6.0 * p1 * y + 2.0 * p2 * x;
  return j;
}

Vec2 Intrinsics::Undistort(const Vec2& xy_distorted) const {
  if (!HasDistortion()) return xy_distorted;
  // Newton's method on Distort(xy) = xy_distorted: converges to machine precision within the
  // lens's valid field, unlike the plain fixed-point iteration.
  Vec2 xy = xy_distorted;
  for (int iter = 0; iter < 30; ++iter) {
    const Vec2 residual = Distort(xy) - xy_distorted;
    if (residual.norm() < 1e-15) break;
    xy -= DistortJacobian(xy).lu().solve(residual);
  }
  return xy;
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

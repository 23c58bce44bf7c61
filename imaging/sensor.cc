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

Vec2 Intrinsics::Undistort(const Vec2& xy_distorted) const {
  if (!HasDistortion()) return xy_distorted;
  // Newton iterations on Distort(xy) = xy_distorted with a numerical 2x2 Jacobian; converges
  // to machine precision within the lens's valid field, unlike plain fixed-point iteration.
  Vec2 xy = xy_distorted;
  for (int iter = 0; iter < 50; ++iter) {
    const Vec2 residual = Distort(xy) - xy_distorted;
    if (residual.norm() < 1e-15) break;
    constexpr double h = 1e-7;
    Mat2 jacobian;
    jacobian.col(0) = (Distort(xy + Vec2(h, 0)) - Distort(xy - Vec2(h, 0))) / (2 * h);
    jacobian.col(1) = (Distort(xy + Vec2(0, h)) - Distort(xy - Vec2(0, h))) / (2 * h);
    xy -= jacobian.lu().solve(residual);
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

#include "imaging/sphere_model.h"

#include <cmath>

namespace throwcam {

std::optional<SphereObservation> PredictSphere(const Camera& camera, const Vec3& center_in_world,
                                               double radius_m, Mat3* jacobian, Vec3* d_radius) {
  const Vec3 c = camera.pose.CamFromWorld(center_in_world);
  const double r2 = radius_m * radius_m;
  const double s = c.z() * c.z() - r2;
  if (!(c.z() > radius_m)) return std::nullopt;
  const double k = c.squaredNorm() - r2;
  const Intrinsics& in = camera.intrinsics;
  const double scale = std::sqrt(in.fx_px * in.fy_px);
  const double rn = radius_m * std::pow(k, 0.25) * std::pow(s, -0.75);
  SphereObservation out;
  out.center_px =
      Vec2(in.fx_px * c.x() * c.z() / s + in.cx_px, in.fy_px * c.y() * c.z() / s + in.cy_px);
  out.radius_px = scale * rn;
  if (jacobian) {
    Mat3 d_dc;  // d(u, v, r) / dC
    const double s2 = s * s;
    const double dz = -(c.z() * c.z() + r2) / s2;  // d(C_z / s) / dC_z
    d_dc.row(0) << in.fx_px * c.z() / s, 0.0, in.fx_px * c.x() * dz;
    d_dc.row(1) << 0.0, in.fy_px * c.z() / s, in.fy_px * c.y() * dz;
    Vec3 dr = c / (2.0 * k);
    dr.z() -= 1.5 * c.z() / s;
    d_dc.row(2) = (scale * rn * dr).transpose();
    *jacobian = d_dc * camera.pose.rotation;
  }
  if (d_radius) {
    // ds/dR = dk/dR = -2R: the centre's C_z / s grows, and sqrt(a b) = R k^1/4 s^-3/4 with it.
    const double dzs = 2.0 * radius_m * c.z() / (s * s);
    *d_radius = Vec3(in.fx_px * c.x() * dzs, in.fy_px * c.y() * dzs,
                     scale * rn * (1.0 / radius_m - radius_m / (2.0 * k) + 1.5 * radius_m / s));
  }
  return out;
}

Measurement ToIdealPixels(const Camera& camera, const Measurement& m) {
  const Intrinsics& in = camera.intrinsics;
  if (!in.HasDistortion() || !m.visible) return m;
  Measurement out = m;
  const Vec2 xy = in.NormalizedFromPixel(m.center_px);
  const double scale = in.LocalScale(xy);
  out.center_px = Vec2(in.fx_px * xy.x() + in.cx_px, in.fy_px * xy.y() + in.cy_px);
  out.radius_px = m.radius_px / scale;
  out.sigma_center_px = m.sigma_center_px / scale;
  out.sigma_radius_px = m.sigma_radius_px / scale;
  return out;
}

Measurement FromIdealPixels(const Camera& camera, const Measurement& ideal) {
  const Intrinsics& in = camera.intrinsics;
  if (!in.HasDistortion() || !ideal.visible) return ideal;
  Measurement out = ideal;
  const Vec2 xy((ideal.center_px.x() - in.cx_px) / in.fx_px,
                (ideal.center_px.y() - in.cy_px) / in.fy_px);
  const double scale = in.LocalScale(xy);
  out.center_px = in.PixelFromNormalized(xy);
  out.radius_px = ideal.radius_px * scale;
  out.sigma_center_px = ideal.sigma_center_px * scale;
  out.sigma_radius_px = ideal.sigma_radius_px * scale;
  return out;
}

Mat3 MeasurementWeight(const Camera& camera, const Measurement& ideal) {
  Mat3 w = Mat3::Zero();
  w(2, 2) = ideal.sigma_radius_px > 0 ? 1.0 / (ideal.sigma_radius_px * ideal.sigma_radius_px) : 0.0;
  const Intrinsics& in = camera.intrinsics;
  if (!in.HasDistortion()) {
    w(0, 0) = w(1, 1) = 1.0 / (ideal.sigma_center_px * ideal.sigma_center_px);
    return w;
  }
  const Vec2 xy((ideal.center_px.x() - in.cx_px) / in.fx_px,
                (ideal.center_px.y() - in.cy_px) / in.fy_px);
  const Mat2 d = in.DistortJacobian(xy);  // normalised -> normalised
  const double scale = std::sqrt(std::abs(d.determinant()));
  // In pixels: diag(fx, fy) D diag(1 / fx, 1 / fy).
  Mat2 j = d;
  j(0, 1) *= in.fx_px / in.fy_px;
  j(1, 0) *= in.fy_px / in.fx_px;
  const double sigma = ideal.sigma_center_px * scale;  // the camera's own
  w.topLeftCorner<2, 2>() = j.transpose() * j / (sigma * sigma);
  return w;
}

double OffAxisDeg(const Camera& camera, const Vec3& point_in_world) {
  const Vec3 c = camera.pose.CamFromWorld(point_in_world);
  return RadToDeg(std::atan2(c.head<2>().norm(), c.z()));
}

double OffAxisDegOfPixel(const Intrinsics& intrinsics, const Vec2& pixel) {
  return RadToDeg(std::atan(intrinsics.NormalizedFromPixel(pixel).norm()));
}

}  // namespace throwcam

#include "imaging/sphere_projection.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "core/check.h"

namespace throwcam {

Vec2 Ellipse::PointAt(double phase_rad) const {
  const Vec2 major(std::cos(angle_rad), std::sin(angle_rad));
  const Vec2 minor(-major.y(), major.x());
  return center + semi_major * std::cos(phase_rad) * major +
         semi_minor * std::sin(phase_rad) * minor;
}

SphereImage ProjectSphere(const Camera& camera, const Vec3& center_in_world, double radius_m) {
  THROWCAM_CHECK(radius_m > 0, "radius_m =", radius_m);
  const Vec3 c = camera.pose.CamFromWorld(center_in_world);
  SphereImage out;
  out.distance_m = c.norm();
  if (out.distance_m <= radius_m) {
    out.visibility = Visibility::kCameraInsideSphere;
    return out;
  }
  out.half_angle_rad = std::asin(radius_m / out.distance_m);
  // The cone lies wholly in front of the camera plane iff C_z > R; otherwise its trace on the
  // image plane is a parabola or hyperbola, not a closed outline.
  if (!(c.z() > radius_m)) {
    out.visibility = Visibility::kBehindCamera;
    return out;
  }
  const Intrinsics& k = camera.intrinsics;
  out.center_px = k.PixelFromNormalized(Vec2(c.x() / c.z(), c.y() / c.z()));

  const Mat3 q = c * c.transpose() - (c.squaredNorm() - radius_m * radius_m) * Mat3::Identity();
  const Mat3 k_inv = k.K().inverse();
  const Mat3 q_px = k_inv.transpose() * q * k_inv;
  const Mat2 m22 = q_px.topLeftCorner<2, 2>();
  const Vec2 m = q_px.topRightCorner<2, 1>();
  const Vec2 center = -m22.ldlt().solve(m);
  const double f0 = q_px(2, 2) + m.dot(center);  // > 0: the centre is inside the cone
  const Mat2 a = -m22 / f0;                      // (x - c)^T A (x - c) = 1
  Eigen::SelfAdjointEigenSolver<Mat2> eig(a);
  const Vec2 lambda = eig.eigenvalues();  // ascending: the smallest is the major axis
  Ellipse& e = out.outline_ideal_px;
  e.center = center;
  e.semi_major = 1.0 / std::sqrt(lambda[0]);
  e.semi_minor = 1.0 / std::sqrt(lambda[1]);
  const Vec2 major_dir = eig.eigenvectors().col(0);
  e.angle_rad = std::atan2(major_dir.y(), major_dir.x());

  if (k.HasDistortion()) {
    const std::vector<Vec2> outline = SphereOutlinePx(camera, out, 64);
    Vec4 b(outline[0].x(), outline[0].y(), outline[0].x(), outline[0].y());
    for (const Vec2& p : outline) {
      b[0] = std::min(b[0], p.x());
      b[1] = std::min(b[1], p.y());
      b[2] = std::max(b[2], p.x());
      b[3] = std::max(b[3], p.y());
    }
    out.bounds_px = b;
  } else {
    const double ca = std::cos(e.angle_rad);
    const double sa = std::sin(e.angle_rad);
    const double half_u = std::hypot(e.semi_major * ca, e.semi_minor * sa);
    const double half_v = std::hypot(e.semi_major * sa, e.semi_minor * ca);
    out.bounds_px =
        Vec4(center.x() - half_u, center.y() - half_v, center.x() + half_u, center.y() + half_v);
  }
  const double u_lo = -0.5;
  const double v_lo = -0.5;
  const double u_hi = k.width_px - 0.5;
  const double v_hi = k.height_px - 0.5;
  const Vec4& b = out.bounds_px;
  if (b[0] >= u_lo && b[1] >= v_lo && b[2] <= u_hi && b[3] <= v_hi) {
    out.visibility = Visibility::kInImage;
  } else if (b[2] < u_lo || b[3] < v_lo || b[0] > u_hi || b[1] > v_hi) {
    out.visibility = Visibility::kOutsideImage;
  } else {
    out.visibility = Visibility::kPartlyInImage;
  }
  return out;
}

std::vector<Vec2> SphereOutlinePx(const Camera& camera, const SphereImage& image, int n) {
  THROWCAM_CHECK(n > 0, "n =", n);
  const Intrinsics& k = camera.intrinsics;
  std::vector<Vec2> points;
  points.reserve(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    const Vec2 ideal = image.outline_ideal_px.PointAt(2.0 * kPi * i / n);
    const Vec2 xy((ideal.x() - k.cx_px) / k.fx_px, (ideal.y() - k.cy_px) / k.fy_px);
    points.push_back(k.PixelFromNormalized(xy));
  }
  return points;
}

}  // namespace throwcam

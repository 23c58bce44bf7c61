// The image of a sphere: the tangent cone from the camera centre cuts the image plane in an
// ellipse (a circle only on the optical axis). For a sphere of radius R centred at C (camera
// frame), the cone is X^T Q X = 0 with Q = C C^T - (|C|^2 - R^2) I over homogeneous normalised
// coordinates X = (x, y, 1); in pixels Q_px = K^-T Q K^-1.
#pragma once

#include <vector>

#include "core/types.h"
#include "imaging/camera.h"

namespace throwcam {

struct Ellipse {
  Vec2 center = Vec2::Zero();
  double semi_major = 0.0;
  double semi_minor = 0.0;
  double angle_rad = 0.0;  // direction of the major axis, from +u toward +v

  Vec2 PointAt(double phase_rad) const;
};

struct SphereImage {
  Visibility visibility = Visibility::kBehindCamera;
  // The outline in ideal (undistorted) pixel coordinates; exact when the lens has no
  // distortion. Valid for kInImage, kPartlyInImage and kOutsideImage.
  Ellipse outline_ideal_px;
  Vec2 center_px = Vec2::Zero();  // image of the sphere's centre (distortion applied)
  double distance_m = 0.0;        // camera centre to sphere centre
  double half_angle_rad = 0.0;    // of the tangent cone: sin = R / distance
  // Bounding box of the (distorted) outline in pixels: min u, min v, max u, max v.
  Vec4 bounds_px = Vec4::Zero();

  bool Visible() const {
    return visibility == Visibility::kInImage || visibility == Visibility::kPartlyInImage;
  }
};

SphereImage ProjectSphere(const Camera& camera, const Vec3& center_in_world, double radius_m);

// n points on the outline as the sensor sees it (distortion applied).
std::vector<Vec2> SphereOutlinePx(const Camera& camera, const SphereImage& image, int n);

}  // namespace throwcam

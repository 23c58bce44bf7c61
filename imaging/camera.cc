#include "imaging/camera.h"

namespace throwcam {

const char* ToString(Visibility v) {
  switch (v) {
    case Visibility::kInImage:
      return "in_image";
    case Visibility::kPartlyInImage:
      return "partly_in_image";
    case Visibility::kOutsideImage:
      return "outside_image";
    case Visibility::kBehindCamera:
      return "behind_camera";
    case Visibility::kCameraInsideSphere:
      return "camera_inside_sphere";
  }
  return "unknown";
}

PointProjection ProjectPoint(const Camera& camera, const Vec3& point_in_world) {
  const Vec3 p = camera.pose.CamFromWorld(point_in_world);
  PointProjection out;
  if (!(p.z() > 0.0)) return out;
  out.pixel = camera.intrinsics.PixelFromNormalized(Vec2(p.x() / p.z(), p.y() / p.z()));
  out.visibility =
      camera.intrinsics.Contains(out.pixel) ? Visibility::kInImage : Visibility::kOutsideImage;
  return out;
}

}  // namespace throwcam

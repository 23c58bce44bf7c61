// A calibrated camera: name, intrinsics and pose, and the projection of points.
#pragma once

#include <string>

#include "core/types.h"
#include "imaging/camera_pose.h"
#include "imaging/sensor.h"

namespace throwcam {

struct Camera {
  std::string name;
  Intrinsics intrinsics;
  CameraPose pose;
};

enum class Visibility {
  kInImage,        // wholly inside the sensor
  kPartlyInImage,  // cut by the sensor's border (spheres only)
  kOutsideImage,   // in front of the camera, but off the sensor
  kBehindCamera,   // not (wholly) in front of the camera plane
  kCameraInsideSphere,
};
const char* ToString(Visibility v);

struct PointProjection {
  Visibility visibility = Visibility::kBehindCamera;
  Vec2 pixel = Vec2::Zero();  // valid unless kBehindCamera
};

// Pinhole projection with lens distortion, as cv::projectPoints. A point with z <= 0 in the
// camera frame is kBehindCamera.
PointProjection ProjectPoint(const Camera& camera, const Vec3& point_in_world);

}  // namespace throwcam

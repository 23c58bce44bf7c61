// Rigid pose of a camera: cam_from_world maps world points into OpenCV's camera frame
// (x right, y down, z forward).
#pragma once

#include "core/types.h"

namespace throwcam {

struct CameraPose {
  Mat3 rotation = Mat3::Identity();  // cam_from_world rotation
  Vec3 translation = Vec3::Zero();   // cam_from_world translation

  Vec3 CamFromWorld(const Vec3& point_in_world) const {
    return rotation * point_in_world + translation;
  }
  Vec3 WorldFromCam(const Vec3& point_in_cam) const {
    return rotation.transpose() * (point_in_cam - translation);
  }
  Vec3 Center() const { return -rotation.transpose() * translation; }
  Vec3 Forward() const { return rotation.row(2).transpose(); }

  // z = forward, x = normalise(z x (0, 0, 1)), y = z x x: world +Z is up in the image. A camera
  // looking straight up or down has no such x; it takes x = world +X instead. roll_rad then
  // turns the image clockwise as the camera sees it (x toward y).
  // Precondition: target != position.
  static CameraPose LookAt(const Vec3& position_m, const Vec3& target_m, double roll_rad = 0.0);
  // forward = (sin yaw cos pitch, cos yaw cos pitch, sin pitch): yaw from +Y toward +X, pitch
  // above the X-Y plane (the launch's convention).
  static CameraPose FromYawPitch(const Vec3& position_m, double yaw_rad, double pitch_rad,
                                 double roll_rad = 0.0);
  // The inverse of FromYawPitch: (yaw, pitch, roll) in radians that rebuild this rotation.
  Vec3 YawPitchRollRad() const;
};

}  // namespace throwcam

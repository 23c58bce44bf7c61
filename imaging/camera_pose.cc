#include "imaging/camera_pose.h"

#include <algorithm>
#include <cmath>

#include "core/check.h"

namespace throwcam {
namespace {

CameraPose FromForward(const Vec3& position_m, const Vec3& forward, double roll_rad) {
  const Vec3 z = forward.normalized();
  Vec3 x = z.cross(Vec3::UnitZ());
  if (x.norm() < 1e-9) x = Vec3::UnitX();  // looking straight up or down
  x.normalize();
  Vec3 y = z.cross(x);
  const double c = std::cos(roll_rad);
  const double s = std::sin(roll_rad);
  const Vec3 x_rolled = c * x + s * y;
  const Vec3 y_rolled = -s * x + c * y;
  CameraPose pose;
  pose.rotation.row(0) = x_rolled.transpose();
  pose.rotation.row(1) = y_rolled.transpose();
  pose.rotation.row(2) = z.transpose();
  pose.translation = -pose.rotation * position_m;
  return pose;
}

}  // namespace

CameraPose CameraPose::LookAt(const Vec3& position_m, const Vec3& target_m, double roll_rad) {
  const Vec3 forward = target_m - position_m;
  THROWCAM_CHECK(forward.norm() > 1e-9, "camera at its own look-at point", position_m.transpose());
  return FromForward(position_m, forward, roll_rad);
}

CameraPose CameraPose::FromYawPitch(const Vec3& position_m, double yaw_rad, double pitch_rad,
                                    double roll_rad) {
  const Vec3 forward(std::sin(yaw_rad) * std::cos(pitch_rad),
                     std::cos(yaw_rad) * std::cos(pitch_rad), std::sin(pitch_rad));
  return FromForward(position_m, forward, roll_rad);
}

Vec3 CameraPose::YawPitchRollRad() const {
  const Vec3 z = Forward();
  Vec3 x0 = z.cross(Vec3::UnitZ());
  if (x0.norm() < 1e-9) x0 = Vec3::UnitX();  // as FromForward
  x0.normalize();
  const Vec3 y0 = z.cross(x0);
  const Vec3 x = rotation.row(0).transpose();
  return {std::atan2(z.x(), z.y()), std::asin(std::clamp(z.z(), -1.0, 1.0)),
          std::atan2(x.dot(y0), x.dot(x0))};
}

}  // namespace throwcam

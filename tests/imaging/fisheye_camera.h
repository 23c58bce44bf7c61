// A 180-degree fisheye camera for the lens tests: equidistant, 1920 x 1200 at 3 um, the image
// circle's radius the image's half height (f = 600 px / (pi / 2) = 382 px).
#pragma once

#include "imaging/camera.h"

namespace throwcam {

inline Camera FisheyeCamera(const Vec3& position, const Vec3& target) {
  SensorOptions sensor;
  sensor.resolution_px = {1920, 1200};
  sensor.pixel_pitch_m = 3e-6;
  sensor.focal_length_m = 600 * 3e-6 / (kPi / 2);
  sensor.lens = LensModel::kEquidistant;
  Camera c;
  c.intrinsics = Intrinsics::Ideal(sensor);
  c.pose = CameraPose::LookAt(position, target);
  return c;
}

}  // namespace throwcam

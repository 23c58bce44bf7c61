// What a camera reports about the ball in one frame, from either sensor (the image pipeline
// or the analytic sensor): the centre and equivalent radius of the ball's outline, in the
// camera's own (distorted) pixels, with their standard deviations.
#pragma once

#include "core/types.h"

namespace throwcam {

// The size's sigma of a centre-only measurement: its weight (1e-8 px^-2) is nothing beside a
// centre's, so every estimator that weights the size row ignores it.
constexpr double kCentreOnlySigmaRadiusPx = 1e4;

struct Measurement {
  int camera = 0;                 // index into the study's cameras
  bool visible = false;           // false: nothing usable was measured
  Vec2 center_px = Vec2::Zero();  // centre of the outline ellipse
  double radius_px = 0.0;         // sqrt(a b) of the outline ellipse
  double sigma_center_px = 0.0;   // per axis
  double sigma_radius_px = 0.0;
  bool touches_border = false;  // cut by the sensor's edge: centre and size are biased
  // A centre without a size (a box detector's centre, TrackNet's peak): radius_px is a
  // placeholder and sigma_radius_px kCentreOnlySigmaRadiusPx, so that the size row carries no
  // information; a position needs two such cameras' rays.
  bool centre_only = false;
  // When the camera exposed it, after the time of the frame set it belongs to (a real
  // capture's per-camera stamps); the online filter takes the ball's motion over it.
  double time_offset_s = 0.0;
};

}  // namespace throwcam

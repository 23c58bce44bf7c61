// When the detector can tell the ball's colour from what lies behind it: the tests the
// detector applies pixel by pixel and the analytic model applies along its rim rays.
#pragma once

#include <algorithm>

#include "core/types.h"

namespace throwcam {

// Where ball and background are parallel in RGB they are told apart by brightness alone when
// they differ by this share of the brighter, and by this many DN (RGB distance): more than the
// ball's own shading from its middle to its limb makes (clutter of its own hue stays
// unmeasured).
constexpr double kBrightnessShare = 0.5;
constexpr double kBrightnessContrastDn = 30.0;

inline bool BrightnessDistinct(const Vec3& ball, const Vec3& bg) {
  return (ball - bg).norm() >
         std::max(kBrightnessContrastDn, kBrightnessShare * std::max(ball.norm(), bg.norm()));
}

// Whether ball and background colours differ enough for the coverage to be measured: not
// parallel in RGB (then shading and coverage separate), or far apart in brightness.
inline bool ColoursDistinct(const Vec3& ball, const Vec3& bg) {
  const double ff = ball.squaredNorm();
  const double bb = bg.squaredNorm();
  const double fb = ball.dot(bg);
  return ff * bb - fb * fb > 0.05 * ff * bb || BrightnessDistinct(ball, bg);
}

}  // namespace throwcam

// An independent truth for what the plant hides: a segment against an axis-aligned box by
// slabs, with no Embree.
#pragma once

#include <algorithm>

#include "core/types.h"

namespace throwcam {

// Whether the segment from `origin` along unit `dir` meets the axis-aligned box before `t_max`.
inline bool SlabBlocks(const Vec3& lo, const Vec3& hi, const Vec3& origin, const Vec3& dir,
                       double t_max) {
  double enter = 0.0, leave = t_max;
  for (int k = 0; k < 3; ++k) {
    const double a = (lo[k] - origin[k]) / dir[k];
    const double b = (hi[k] - origin[k]) / dir[k];
    enter = std::max(enter, std::min(a, b));
    leave = std::min(leave, std::max(a, b));
  }
  return enter < leave;
}

}  // namespace throwcam

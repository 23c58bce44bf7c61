// A plan as it will be mounted: each camera's centre and orientation off by up to the
// planner's pose tolerance. The objective is evaluated with each camera moved alone to every
// extreme of its six degrees of freedom (12 mountings per camera) and with every camera at
// once at a seeded random corner of its tolerance (`joint` mountings); the worst of them is
// what the plan promises when mounted.
#pragma once

#include <cstdint>
#include <vector>

#include "imaging/camera.h"
#include "planner/objective.h"
#include "planner/planner_options.h"

namespace throwcam {

struct ToleranceCheck {
  ObjectiveValue nominal;
  ObjectiveValue worst;  // the mounting of the highest total error
  int mountings = 0;     // evaluated
};

// `camera` with its centre moved by `offset_m` (world) and turned by `angles_rad` about its own
// x, y and z axes.
Camera Mounted(const Camera& camera, const Vec3& offset_m, const Vec3& angles_rad);

// The worst case of `cameras` within `tolerance`; the first `fixed` cameras are not moved.
ToleranceCheck CheckMountingTolerance(const Objective& objective,
                                      const std::vector<Camera>& cameras,
                                      const PoseTolerance& tolerance, std::uint64_t seed,
                                      int joint = 32, size_t fixed = 0);

}  // namespace throwcam

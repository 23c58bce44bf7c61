// The study's `gripper` section: what the catching robot's gripper forgives. A part caught
// within its position tolerance and, about each of its body axes, within that axis's
// orientation tolerance closes on it; the planner weighs a part's catch-pose error by them.
#pragma once

#include "core/params.h"
#include "core/types.h"

namespace throwcam {

struct GripperSpec {
  double position_tolerance_m = 0.005;
  // About the part's body x, y, z. A turn the images cannot see (a cylinder's roll about its
  // own axis) is not weighed: a gripper for such a part must forgive it whatever it says here.
  Vec3 orientation_tolerance_deg = Vec3(5.0, 5.0, 5.0);

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("position_tolerance_m", position_tolerance_m, Spec().Positive().AtMost(1),
            "the catch point's tolerance (1 sigma)");
    a.Field("orientation_tolerance_deg", orientation_tolerance_deg, Spec().Positive().AtMost(180),
            "the catch orientation's tolerance about the part's body x, y, z (1 sigma)");
  }
};

}  // namespace throwcam

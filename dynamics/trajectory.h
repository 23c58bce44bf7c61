// A sampled flight: the state at each frame time, and where it crossed the catch plane.
#pragma once

#include <optional>
#include <vector>

#include "core/params.h"
#include "core/types.h"

namespace throwcam {

// When frames are taken and where the flight ends. Frame k is taken at t = k / fps.
struct CaptureOptions {
  double fps = 60.0;
  int frames = 17;  // at most: frames after the catch-plane crossing are not taken
  double catch_plane_y_m = 2.9;

  double FrameTimeS(int k) const { return k / fps; }

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("fps", fps, Spec().Required().Positive().AtMost(1e6), "frames per second");
    a.Field("frames", frames, Spec().InRange(1, 100000), "at most this many frames");
    a.Field("catch_plane_y_m", catch_plane_y_m, Spec(),
            "the flight ends where the ball crosses y = this");
  }
};

struct CatchEvent {
  double t_s = 0.0;
  Vec3 position_m = Vec3::Zero();
  Vec3 velocity_m_s = Vec3::Zero();
};

struct Trajectory {
  std::vector<double> t_s;
  std::vector<Vec3> position_m;
  std::vector<Vec3> velocity_m_s;
  std::optional<CatchEvent> catch_event;  // empty: the plane was not reached in time

  int frames() const { return static_cast<int>(t_s.size()); }
};

}  // namespace throwcam

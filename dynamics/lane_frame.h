// Where a throwing lane sits in a plant: its own frame (the launch point of its launch section
// at its origin, +Y toward its catcher, +Z up, as every flight of throwcam is flown) turned
// about +Z by `heading_deg` (from the plant's +Y toward +X, the launch's azimuth convention)
// and moved to `origin_m`. Flights are flown in the lane's frame and moved into the plant's,
// where the cameras and the plant's solids are.
#pragma once

#include <cmath>

#include "core/params.h"
#include "core/types.h"
#include "dynamics/trajectory.h"

namespace throwcam {

struct LaneFrame {
  Vec3 origin_m = Vec3::Zero();
  double heading_deg = 0.0;

  bool IsIdentity() const { return origin_m.isZero(0.0) && heading_deg == 0.0; }
  // plant_from_lane rotation: the lane's +Y goes to (sin h, cos h, 0), its +X to (cos h, -sin h, 0).
  Mat3 Rotation() const {
    const double h = DegToRad(heading_deg), c = std::cos(h), s = std::sin(h);
    Mat3 r;
    r << c, s, 0, -s, c, 0, 0, 0, 1;
    return r;
  }
  Vec3 ToPlant(const Vec3& lane_point) const { return Rotation() * lane_point + origin_m; }
  Vec3 DirectionToPlant(const Vec3& lane_direction) const { return Rotation() * lane_direction; }
  Vec3 ToLane(const Vec3& plant_point) const { return Rotation().transpose() * (plant_point - origin_m); }

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("origin_m", origin_m, Spec(), "where the lane's own origin is in the plant");
    a.Field("heading_deg", heading_deg, Spec().InRange(-360, 360),
            "the lane's +Y (toward its catcher) in the plant, from +Y toward +X");
  }
};

// A flight flown in the lane's frame, in the plant's.
inline Trajectory InPlant(const LaneFrame& frame, Trajectory t) {
  if (frame.IsIdentity()) return t;
  for (Vec3& x : t.position_m) x = frame.ToPlant(x);
  for (Vec3& v : t.velocity_m_s) v = frame.DirectionToPlant(v);
  if (t.catch_event) {
    t.catch_event->position_m = frame.ToPlant(t.catch_event->position_m);
    t.catch_event->velocity_m_s = frame.DirectionToPlant(t.catch_event->velocity_m_s);
  }
  return t;
}

// And back.
inline Trajectory InLane(const LaneFrame& frame, Trajectory t) {
  if (frame.IsIdentity()) return t;
  const Mat3 back = frame.Rotation().transpose();
  for (Vec3& x : t.position_m) x = frame.ToLane(x);
  for (Vec3& v : t.velocity_m_s) v = back * v;
  if (t.catch_event) {
    t.catch_event->position_m = frame.ToLane(t.catch_event->position_m);
    t.catch_event->velocity_m_s = back * t.catch_event->velocity_m_s;
  }
  return t;
}

}  // namespace throwcam

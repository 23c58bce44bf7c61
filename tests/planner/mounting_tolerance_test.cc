// A plan as mounted: the camera moved and turned by the tolerance, against closed forms; and the
// worst case within it, against a view that keeps the ball only just inside the image.
#include "planner/mounting_tolerance.h"

#include <gtest/gtest.h>

#include "tests/planner/paper_flight.h"

namespace throwcam {
namespace {

Camera LookingAt(const Vec3& from, const Vec3& to) {
  Camera c;
  c.intrinsics = Intrinsics::Ideal(SensorOptions{});
  c.pose = CameraPose::LookAt(from, to);
  return c;
}

TEST(Mounted, MovesTheCentreAndTurnsAboutTheCamerasOwnAxes) {
  const Camera c = LookingAt(Vec3(0.3, -0.5, 0.2), Vec3(0, 2, 0));
  const Vec3 offset(0.01, -0.02, 0.005);
  const Camera moved = Mounted(c, offset, Vec3::Zero());
  EXPECT_LT((moved.pose.Center() - (c.pose.Center() + offset)).norm(), 1e-12);
  EXPECT_LT((moved.pose.rotation - c.pose.rotation).norm(), 1e-12);
  // A turn about the camera's own y axis (down in the image) by a: a point on the old optical
  // axis is seen at x/z = -tan(a), i.e. the view swings right by a.
  const double a = DegToRad(0.5);
  const Camera turned = Mounted(c, Vec3::Zero(), Vec3(0, a, 0));
  const Vec3 ahead = c.pose.WorldFromCam(Vec3(0, 0, 2.0));
  const Vec3 seen = turned.pose.CamFromWorld(ahead);
  EXPECT_NEAR(seen.x() / seen.z(), -std::tan(a), 1e-12);
  EXPECT_NEAR(seen.y(), 0.0, 1e-12);
  EXPECT_LT((turned.pose.Center() - c.pose.Center()).norm(), 1e-12);
  // About its z axis (the optical axis): the axis stays, a point to its right turns by a.
  const Camera rolled = Mounted(c, Vec3::Zero(), Vec3(0, 0, a));
  const Vec3 right = rolled.pose.CamFromWorld(c.pose.WorldFromCam(Vec3(1, 0, 2)));
  EXPECT_NEAR(std::atan2(right.y(), right.x()), -a, 1e-12);
  const Vec3 axis = rolled.pose.CamFromWorld(ahead);
  EXPECT_NEAR(axis.x(), 0.0, 1e-12);
  EXPECT_NEAR(axis.y(), 0.0, 1e-12);
}

TEST(MountingTolerance, FindsTheFramesAViewOnlyJustHolds) {
  const PaperFlight flight;
  const TrajectoryObjective objective(flight.throws, 0.0322, NoiseModel{}, 1000.0);
  // Two cameras that see the whole flight with room to spare, from either end.
  const std::vector<Camera> cameras = {LookingAt(Vec3(0.0, -1.5, 0.3), Vec3(0, 1.5, 0.2)),
                                       LookingAt(Vec3(0.0, 5.0, 0.4), Vec3(0, 1.5, 0.2))};
  PoseTolerance none;
  none.position_m = 0;
  none.angle_deg = 0;
  const ToleranceCheck exact = CheckMountingTolerance(objective, cameras, none, 1);
  EXPECT_EQ(exact.mountings, 0);
  EXPECT_EQ(exact.worst.total_mm, exact.nominal.total_mm);
  const ToleranceCheck roomy = CheckMountingTolerance(objective, cameras, PoseTolerance{}, 1);
  EXPECT_EQ(roomy.mountings, 2 * 12 + 32);
  EXPECT_EQ(roomy.nominal.lost_frames, 0.0);
  EXPECT_EQ(roomy.worst.lost_frames, 0.0);
  EXPECT_GE(roomy.worst.total_mm, roomy.nominal.total_mm);
  EXPECT_LT(roomy.worst.total_mm, 1.5 * roomy.nominal.total_mm);
  // One camera turned until the last frame's centre is 40 px inside the image's right edge,
  // its outline some 30 px: seen as planned, lost by some mounting within 10 mm and 0.5 deg.
  const Vec3 last = flight.throws[0].position_m.back();
  Camera edge = LookingAt(Vec3(0.0, -1.5, 0.3), Vec3(0, 1.5, 0.2));
  const auto column = [&](const Camera& c) {
    const Vec3 p = c.pose.CamFromWorld(last);
    return c.intrinsics.fx_px * p.x() / p.z() + c.intrinsics.cx_px;
  };
  double lo = -0.5, hi = 0.5;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    const double u = column(Mounted(edge, Vec3::Zero(), Vec3(0, mid, 0)));
    (u < edge.intrinsics.width_px - 40.0 ? hi : lo) = mid;
  }
  edge = Mounted(edge, Vec3::Zero(), Vec3(0, lo, 0));
  const ToleranceCheck tight = CheckMountingTolerance(objective, {edge}, PoseTolerance{}, 1);
  EXPECT_EQ(tight.nominal.lost_frames, 0.0);
  EXPECT_GE(tight.worst.lost_frames, 1.0);

  EXPECT_EQ(tight.mountings, 12 + 32);
}

}  // namespace
}  // namespace throwcam

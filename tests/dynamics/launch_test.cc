#include "dynamics/launch.h"

#include <gtest/gtest.h>

namespace throwcam {
namespace {

TEST(Launch, VelocityFollowsTheAzimuthInclinationConvention) {
  Launch l;
  l.speed_m_s = 10;
  l.azimuth_deg = 0;
  l.inclination_deg = 0;
  EXPECT_LT((l.VelocityMS() - Vec3(0, 10, 0)).norm(), 1e-12);  // +Y toward the catcher
  l.azimuth_deg = 90;
  EXPECT_LT((l.VelocityMS() - Vec3(10, 0, 0)).norm(), 1e-12);  // from +Y toward +X
  l.azimuth_deg = 0;
  l.inclination_deg = 90;
  EXPECT_LT((l.VelocityMS() - Vec3(0, 0, 10)).norm(), 1e-12);  // up
}

TEST(Launch, JitteredThrowsStayWithinTheirBoundsAndDependOnlyOnSeedAndIndex) {
  LaunchOptions options;
  options.jitter.speed_m_s = 0.3;
  options.jitter.azimuth_deg = 2;
  options.jitter.inclination_deg = 2;
  options.jitter.drag_coefficient = 0.05;
  options.throws = 200;
  ObjectProperties ball;
  const std::vector<Throw> throws = DrawThrows(options, ball, 7);
  bool any_differs = false;
  for (const Throw& t : throws) {
    EXPECT_LE(std::abs(t.launch.speed_m_s - options.nominal.speed_m_s), 0.3);
    EXPECT_LE(std::abs(t.launch.azimuth_deg - options.nominal.azimuth_deg), 2.0);
    EXPECT_LE(std::abs(t.launch.inclination_deg - options.nominal.inclination_deg), 2.0);
    EXPECT_LE(std::abs(t.object.drag_coefficient - ball.drag_coefficient), 0.05);
    any_differs |= t.launch.speed_m_s != throws[0].launch.speed_m_s;
    const Throw alone = DrawThrow(options, ball, 7, t.index);
    EXPECT_EQ(alone.launch.speed_m_s, t.launch.speed_m_s);
    EXPECT_EQ(alone.launch.inclination_deg, t.launch.inclination_deg);
  }
  EXPECT_TRUE(any_differs);
  EXPECT_NE(DrawThrow(options, ball, 8, 0).launch.speed_m_s, throws[0].launch.speed_m_s);
}

}  // namespace
}  // namespace throwcam

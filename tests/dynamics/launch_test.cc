#include "dynamics/launch.h"

#include <gtest/gtest.h>

#include <set>
#include <tuple>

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

// The spread's throws are the corners of the jitter box over the jittered components (four or
// fewer), or each component alone at either end and all at once at either end (more).
TEST(Launch, SpreadThrowsAreTheJitterBoxsCornersOrItsAxesEnds) {
  LaunchOptions options;
  ObjectProperties ball;
  EXPECT_TRUE(SpreadThrows(options, ball).empty());  // no jitter, no spread
  options.jitter.speed_m_s = 0.3;
  options.jitter.inclination_deg = 2;
  options.jitter.drag_coefficient = 0.05;
  const std::vector<Throw> corners = SpreadThrows(options, ball);
  ASSERT_EQ(corners.size(), 8u);
  std::set<std::tuple<double, double, double>> seen;
  for (const Throw& t : corners) {
    EXPECT_NEAR(std::abs(t.launch.speed_m_s - options.nominal.speed_m_s), 0.3, 1e-12);
    EXPECT_NEAR(std::abs(t.launch.inclination_deg - options.nominal.inclination_deg), 2.0, 1e-12);
    EXPECT_NEAR(std::abs(t.object.drag_coefficient - ball.drag_coefficient), 0.05, 1e-12);
    EXPECT_EQ(t.launch.azimuth_deg, options.nominal.azimuth_deg);  // not jittered
    EXPECT_EQ(t.launch.spin_rad_s, options.nominal.spin_rad_s);
    seen.insert({t.launch.speed_m_s, t.launch.inclination_deg, t.object.drag_coefficient});
  }
  EXPECT_EQ(seen.size(), 8u);  // every corner once
  options.jitter.azimuth_deg = 1;
  options.jitter.spin_rad_s = Vec3(5, 5, 0);
  const std::vector<Throw> ends = SpreadThrows(options, ball);
  ASSERT_EQ(ends.size(), 2u * 6 + 2);
  int moved_alone = 0;
  for (size_t i = 0; i < 12; ++i) {
    const Throw& t = ends[i];
    const int moved = (t.launch.speed_m_s != options.nominal.speed_m_s) +
                      (t.launch.azimuth_deg != options.nominal.azimuth_deg) +
                      (t.launch.inclination_deg != options.nominal.inclination_deg) +
                      (t.launch.spin_rad_s.x() != 0) + (t.launch.spin_rad_s.y() != 0) +
                      (t.object.drag_coefficient != ball.drag_coefficient);
    moved_alone += moved == 1 ? 1 : 0;
  }
  EXPECT_EQ(moved_alone, 12);
  EXPECT_DOUBLE_EQ(ends[12].launch.speed_m_s, options.nominal.speed_m_s - 0.3);
  EXPECT_DOUBLE_EQ(ends[13].launch.spin_rad_s.y(), 5.0);
}

}  // namespace
}  // namespace throwcam

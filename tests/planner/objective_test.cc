// The planner's objective of per-frame errors: the paper's sums with lost frames penalised,
// worked by hand.
#include "planner/objective.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "dynamics/cvode_integrator.h"
#include "dynamics/flight_model.h"
#include "imaging/error_model.h"

namespace throwcam {
namespace {

TEST(PenalisedObjective, AddsThePenaltyWhereAFrameIsLostAndAveragesOverThrows) {
  // Two throws of 8 frames; the second loses frames 2 and 8.
  const std::vector<std::vector<std::optional<double>>> errors = {
      {1, 1, 1, 1, 1, 1, 1, 1}, {2, std::nullopt, 2, 2, 2, 2, 2, std::nullopt}};
  const ObjectiveValue v = PenalisedObjective(errors, 100.0);
  EXPECT_DOUBLE_EQ(v.total_mm, (8.0 + (6 * 2.0 + 200.0)) / 2);
  EXPECT_DOUBLE_EQ(v.sub_mm[0], (3.0 + (2 + 100 + 2)) / 2);
  EXPECT_DOUBLE_EQ(v.sub_mm[1], (2.0 + 4.0) / 2);
  EXPECT_DOUBLE_EQ(v.sub_mm[3], (1.0 + 100.0) / 2);
  EXPECT_DOUBLE_EQ(v.lost_frames, 1.0);  // 2 lost frames over 2 throws
  EXPECT_EQ(v.sub_lost_frames, (std::array<double, 4>{0.5, 0.0, 0.0, 0.5}));
}

std::vector<Trajectory> ThrowsAlongX(double vx) {
  CvodeIntegrator cvode;
  const FlightModel model = FlightModel::Make(ObjectProperties{}, Environment{}, Vec3::Zero());
  std::vector<Trajectory> out;
  for (double vz : {1.3, 1.5, 1.7}) {
    out.push_back(cvode.Fly(model, Vec3::Zero(), Vec3(vx, 10.9, vz), CaptureOptions{}));
  }
  return out;
}

Camera At(const Vec3& position) {
  Camera c;
  c.intrinsics = Intrinsics::Ideal(SensorOptions{});
  c.pose = CameraPose::LookAt(position, Vec3(0, 1.5, 0.1));
  return c;
}

// The forecast as computed afresh for every frame.
std::vector<std::vector<FrameForecast>> Fresh(const std::vector<Trajectory>& throws,
                                              const std::vector<Camera>& cameras) {
  std::vector<std::vector<FrameForecast>> out;
  for (const Trajectory& t : throws) {
    out.emplace_back();
    for (const Vec3& x : t.position_m) {
      FrameForecast f;
      const auto covariance =
          PredictCovariance(cameras, x, 0.0322, NoiseModel{}, SceneModel{}, &f.lost_probability);
      if (covariance) f.error_mm = 1000.0 * ExpectedErrorNorm(*covariance);
      out.back().push_back(f);
    }
  }
  return out;
}

void ExpectSame(const std::vector<std::vector<FrameForecast>>& a,
                const std::vector<std::vector<FrameForecast>>& b, int step) {
  ASSERT_EQ(a.size(), b.size());
  int compared = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].size(), b[i].size());
    for (size_t k = 0; k < a[i].size(); ++k) {
      EXPECT_EQ(a[i][k].error_mm, b[i][k].error_mm) << step << " " << i << " " << k;
      EXPECT_EQ(a[i][k].lost_probability, b[i][k].lost_probability) << step << " " << i << " " << k;
      compared += a[i][k].error_mm ? 1 : 0;
    }
  }
  EXPECT_GT(compared, 0) << step;  // the cameras see something
}

// The objective keeps each camera's contributions for the camera last seen in its place:
// whatever the order of the calls, cameras moved, added or dropped, another objective's calls
// between, the forecast is the fresh one to the last bit.
TEST(TrajectoryObjective, KeptContributionsGiveTheFreshForecastToTheLastBit) {
  const std::vector<Trajectory> throws = ThrowsAlongX(0.0), others = ThrowsAlongX(0.2);
  const TrajectoryObjective a(throws, 0.0322, NoiseModel{}, 100.0);
  const TrajectoryObjective b(others, 0.0322, NoiseModel{}, 100.0);
  const Camera c1 = At(Vec3(-0.2, -0.5, 0.1)), c2 = At(Vec3(0.2, 2.9, 0.2)),
               c3 = At(Vec3(0.1, 3.0, 0.4)), c4 = At(Vec3(1.0, 1.5, 0.3));
  const std::vector<std::vector<Camera>> calls = {
      {c1, c2}, {c1, c3}, {c1, c3}, {c4, c3}, {c4, c3, c2}, {c1}, {c2, c1}, {c1, c2, c3, c4}};
  for (size_t n = 0; n < calls.size(); ++n) {
    ExpectSame(a.Forecast(calls[n]), Fresh(throws, calls[n]), static_cast<int>(n));
    // The other objective between: its own throws, the same cameras.
    ExpectSame(b.Forecast(calls[n]), Fresh(others, calls[n]), 100 + static_cast<int>(n));
  }
  // A camera moved by the least step a search could make is a new camera.
  Camera nudged = c2;
  nudged.pose.translation.x() = std::nextafter(nudged.pose.translation.x(), 1.0);
  ExpectSame(a.Forecast({c1, nudged}), Fresh(throws, {c1, nudged}), 200);
  EXPECT_EQ(a.Evaluate({c1, c3}).total_mm,
            ExpectedObjective(Fresh(throws, {c1, c3}), 100.0).total_mm);
}

// With the spread's throws set, frame k of every throw counts as lost where a throw of the
// spread has its frame k out of every camera's view, and as before where the spread sees it.
TEST(TrajectoryObjective, AFrameTheSpreadLosesSomewhereCountsAsLost) {
  const std::vector<Trajectory> throws = ThrowsAlongX(0.0);
  TrajectoryObjective objective(throws, 0.0322, NoiseModel{}, 100.0);
  // A camera behind the launch that sees the throws' frames to the end, aimed along the
  // flight; the spread: the same throws turned 29 degrees to the side.
  const Camera behind = At(Vec3(0.0, -0.6, 0.1));
  const std::vector<std::vector<FrameForecast>> alone = objective.Forecast({behind});
  std::vector<Trajectory> wide = ThrowsAlongX(6.0);
  std::vector<int> lost_wide;
  for (size_t k = 0; k < wide.front().position_m.size(); ++k) {
    FrameForecast f;
    const bool seen = PredictCovariance({behind}, wide.front().position_m[k], 0.0322,
                                        NoiseModel{}, SceneModel{}, &f.lost_probability)
                          .has_value();
    if (!seen) lost_wide.push_back(static_cast<int>(k));
  }
  ASSERT_FALSE(lost_wide.empty());  // the spread leaves the view
  objective.SetSpread({wide.front()});
  const std::vector<std::vector<FrameForecast>> spread = objective.Forecast({behind});
  for (size_t i = 0; i < throws.size(); ++i) {
    for (size_t k = 0; k < alone[i].size(); ++k) {
      const bool lost_in_spread =
          std::find(lost_wide.begin(), lost_wide.end(), static_cast<int>(k)) != lost_wide.end();
      if (lost_in_spread) {
        EXPECT_FALSE(spread[i][k].error_mm.has_value()) << i << " " << k;
      } else {
        EXPECT_EQ(spread[i][k].error_mm, alone[i][k].error_mm) << i << " " << k;
      }
    }
  }
  EXPECT_GT(objective.Evaluate({behind}).lost_frames, ExpectedObjective(alone, 100.0).lost_frames);
  // And the kept contributions of the objective before the spread are not reused.
  objective.SetSpread({});
  ExpectSame(objective.Forecast({behind}), alone, 300);
}

}  // namespace
}  // namespace throwcam

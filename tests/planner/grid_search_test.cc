#include "planner/grid_search.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/random.h"
#include "tests/planner/paper_flight.h"
#include "world/build.h"

namespace throwcam {
namespace {

TEST(GridSearch, ThePapersCoarseGridHas315Points) {
  const PlannerOptions options;
  const std::vector<Vec3> points = GridPoints(options.box_min_m, options.box_max_m, 500);
  EXPECT_EQ(points.size(), 7u * 9u * 5u);
  EXPECT_EQ(points.front(), Vec3(-1.5, -0.5, -0.5));
  EXPECT_EQ(points[1], Vec3(-1.5, -0.5, 0.0));  // z innermost, as Algorithm 2's loops
  EXPECT_EQ(points.back(), Vec3(1.5, 3.5, 1.5));
}

TEST(GridSearch, AlgorithmFourTakesTheFirstMinimumOfEachSubTrajectory) {
  std::vector<GridRecord> records(4);
  records[0].value.sub_mm = {3, 1, 5, 9};
  records[1].value.sub_mm = {2, 1, 6, 9};
  records[2].value.sub_mm = {1, 0, 0, 0};
  records[2].feasibility = Feasibility::kInKeepOut;  // never chosen
  records[3].value.sub_mm = {2, 4, 4, 8};
  const std::array<int, 4> best = BestPerSubTrajectory(records);
  EXPECT_EQ(best[0], 1);
  EXPECT_EQ(best[1], 0);  // tie with record 1: the first wins
  EXPECT_EQ(best[2], 3);
  EXPECT_EQ(best[3], 3);
}

// A synthetic score with a known best position per sub-trajectory.
GridRecord Bowl(const Vec3& p) {
  static const std::array<Vec3, 4> kMinima = {Vec3(-0.2, -0.5, 0.1), Vec3(-0.4, -0.6, 0.2),
                                              Vec3(0.2, 2.9, 0.2), Vec3(0.1, 3.0, 0.4)};
  GridRecord r;
  r.position_m = p;
  for (size_t s = 0; s < 4; ++s) r.value.sub_mm[s] = (p - kMinima[s]).squaredNorm();
  return r;
}

TEST(GridSearch, CoarseToFineFindsTheMinimaOnTheFinestGrid) {
  PlannerOptions options;
  options.box_min_m = Vec3(-1.5, -1.0, -0.5);  // room for the refinement around y = -0.6
  const GridSearchResult result = PaperGridSearch(options, Bowl, 2);
  const std::array<Vec3, 4> expected = {Vec3(-0.2, -0.5, 0.1), Vec3(-0.4, -0.6, 0.2),
                                        Vec3(0.2, 2.9, 0.2), Vec3(0.1, 3.0, 0.4)};
  for (size_t s = 0; s < 4; ++s) {
    ASSERT_GE(result.best[s], 0);
    const Vec3 found = result.records[static_cast<size_t>(result.best[s])].position_m;
    EXPECT_LT((found - expected[s]).norm(), 0.101) << "sub-trajectory " << s + 1;
  }
  // 500 mm grid, then at most 4 x 27 points per refinement.
  EXPECT_LE(result.evaluations, 7 * 11 * 5 + 2 * 4 * 27);
  EXPECT_EQ(result.evaluations, static_cast<int>(result.records.size()));
}

TEST(GridSearch, SameResultOnOneAndTwoThreads) {
  const PlannerOptions options;
  const GridSearchResult a = DenseGridSearch(options, 250, Bowl, 1);
  const GridSearchResult b = DenseGridSearch(options, 250, Bowl, 2);
  ASSERT_EQ(a.records.size(), b.records.size());
  for (size_t i = 0; i < a.records.size(); ++i) {
    EXPECT_EQ(a.records[i].position_m, b.records[i].position_m);
    EXPECT_EQ(a.records[i].value.sub_mm, b.records[i].value.sub_mm);
  }
  EXPECT_EQ(a.best, b.best);
}

class PlannerScene : public ::testing::Test {
 protected:
  void SetUp() override {
    const PaperFlight flight;
    nominal_ = flight.nominal;
    throws_ = flight.throws;
  }
  Camera At(const Vec3& p) const {
    Camera c;
    c.intrinsics = Intrinsics::Ideal(SensorOptions{});
    c.pose = CameraPose::LookAt(p, Vec3::Zero());
    return c;
  }
  Trajectory nominal_;
  std::vector<Trajectory> throws_;
};

// A camera mounted within the pose tolerance of where it is planned must not end up in a
// keep-out or in a solid of the plant: both are kept clear of by the tolerance (in the search
// box; a camera on a mount is on a surface by design).
TEST_F(PlannerScene, KeepOutsAndThePlantAreKeptClearOfByTheMountingTolerance) {
  PlannerOptions options;
  options.box_min_m = Vec3(-3, -3, -3);
  options.box_max_m = Vec3(3, 3, 3);
  options.keep_out.push_back({"thrower", Vec3(-0.5, -0.5, -0.5), Vec3(0.5, 0.0, 0.5)});
  options.flight_clearance_m = 0.0;
  options.catch_clearance_m = 0.0;
  options.pose_tolerance.position_m = 0.01;
  PlantOptions plant;
  BoxSpec rack;
  rack.center_m = Vec3(2.0, 1.0, 0.0);
  rack.size_m = Vec3(0.5, 0.5, 0.5);  // x in [1.75, 2.25]
  plant.boxes.push_back(rack);
  const PlanningConstraints constraints(options, nominal_, 0.0322, BuildWorld(plant, {}));
  EXPECT_EQ(constraints.CheckPosition(Vec3(0.2, 0.005, 0.0)), Feasibility::kInKeepOut);
  EXPECT_EQ(constraints.CheckPosition(Vec3(0.2, 0.011, 0.0)), Feasibility::kOk);
  EXPECT_EQ(constraints.CheckPosition(Vec3(1.745, 1.0, 0.0)), Feasibility::kTooCloseToPlant);
  EXPECT_EQ(constraints.CheckPosition(Vec3(1.735, 1.0, 0.0)), Feasibility::kOk);
  // Along a diagonal of the tolerance box: the rack's corner 12 mm from the camera.
  const Vec3 corner(1.75, 0.75, 0.25);
  EXPECT_EQ(constraints.CheckPosition(corner - Vec3(0.007, 0.007, -0.007)),
            Feasibility::kTooCloseToPlant);
  EXPECT_EQ(constraints.CheckPosition(corner - Vec3(0.012, 0.012, -0.012)), Feasibility::kOk);
  // Without a tolerance the keep-out and the plant's surfaces are the limits.
  options.pose_tolerance.position_m = 0.0;
  const PlanningConstraints exact(options, nominal_, 0.0322, BuildWorld(plant, {}));
  EXPECT_EQ(exact.CheckPosition(Vec3(0.2, 0.005, 0.0)), Feasibility::kOk);
  EXPECT_EQ(exact.CheckPosition(Vec3(1.745, 1.0, 0.0)), Feasibility::kOk);
  // On mounts the plant is not checked (the mount is on its surface).
  options.pose_tolerance.position_m = 0.01;
  options.mounts.push_back(Mount{});
  const PlanningConstraints mounted(options, nominal_, 0.0322, BuildWorld(plant, {}));
  EXPECT_EQ(mounted.CheckPosition(Vec3(1.745, 1.0, 0.0)), Feasibility::kOk);
}

TEST_F(PlannerScene, KeepOutsAndClearancesAreHonoured) {
  PlannerOptions options;
  options.keep_out.push_back({"thrower", Vec3(-0.5, -0.5, -0.5), Vec3(0.5, 0.0, 0.5)});
  options.flight_clearance_m = 0.3;
  const PlanningConstraints constraints(options, nominal_, 0.0322);
  EXPECT_EQ(constraints.CheckPosition(Vec3(0.2, -0.3, 0.0)), Feasibility::kInKeepOut);
  EXPECT_EQ(constraints.CheckPosition(Vec3(0.0, 1.5, 0.25)), Feasibility::kTooCloseToFlight);
  EXPECT_EQ(constraints.CheckPosition(Vec3(0.0, 2.9, 0.3)), Feasibility::kTooCloseToFlight);
  EXPECT_EQ(constraints.CheckPosition(Vec3(2.0, 1.0, 0.0)), Feasibility::kOutsideBox);
  EXPECT_EQ(constraints.Check(At(Vec3(-0.2, -0.5, 0.8))), Feasibility::kOk);
  const TrajectoryObjective objective(throws_, 0.0322, NoiseModel{}, 1000.0);
  const PlacementScore score = [&](const Vec3& p) {
    GridRecord r;
    r.position_m = p;
    r.feasibility = constraints.CheckPosition(p);  // first: the launch point itself is a grid point
    if (r.feasibility == Feasibility::kOk) r.feasibility = constraints.Check(At(p));
    if (r.feasibility == Feasibility::kOk) r.value = objective.Evaluate({At(p)});
    return r;
  };
  const GridSearchResult result = PaperGridSearch(options, score, 2);
  for (int b : result.best) {
    ASSERT_GE(b, 0);
    const Vec3 p = result.records[static_cast<size_t>(b)].position_m;
    EXPECT_FALSE(options.keep_out[0].Contains(p));
    EXPECT_GE(constraints.FlightDistanceM(p), 0.3);
  }
}

TEST_F(PlannerScene, AnotherCameraNeverMakesTheObjectiveWorse) {
  const TrajectoryObjective objective(throws_, 0.0322, NoiseModel{}, 1000.0);
  Rng rng(61, 1);
  for (int trial = 0; trial < 40; ++trial) {
    std::vector<Camera> cameras;
    double previous = INFINITY;
    for (int k = 0; k < 3; ++k) {
      cameras.push_back(
          At(Vec3(rng.Uniform(-1.5, 1.5), rng.Uniform(-0.5, 3.5), rng.Uniform(0.3, 1.5))));
      const double value = objective.Evaluate(cameras).total_mm;
      EXPECT_LE(value, previous + 1e-9);
      previous = value;
    }
  }
}

TEST_F(PlannerScene, ACameraThatSeesNothingPaysThePenaltyForEveryFrame) {
  const TrajectoryObjective objective(throws_, 0.0322, NoiseModel{}, 1000.0);
  Camera away = At(Vec3(0, -0.5, 0));
  away.pose = CameraPose::LookAt(Vec3(0, -0.5, 0), Vec3(0, -2, 0));
  const ObjectiveValue v = objective.Evaluate({away});
  EXPECT_DOUBLE_EQ(v.lost_frames, 17.0);
  EXPECT_DOUBLE_EQ(v.total_mm, 17 * 1000.0);
  EXPECT_DOUBLE_EQ(v.sub_mm[0], 5 * 1000.0);
}

}  // namespace
}  // namespace throwcam

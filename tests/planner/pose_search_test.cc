#include "planner/pose_search.h"

#include <gtest/gtest.h>

#include <set>

#include "core/check.h"
#include "core/random.h"
#include "planner/subset_search.h"
#include "tests/planner/paper_flight.h"

namespace throwcam {
namespace {

class PoseSearch : public ::testing::Test {
 protected:
  void SetUp() override {
    const PaperFlight flight;
    nominal_ = flight.nominal;
    throws_ = flight.throws;
  }
  Trajectory nominal_;
  std::vector<Trajectory> throws_;
};

TEST_F(PoseSearch, SameSeedSamePlanAndEveryPlanIsFeasible) {
  PlannerOptions planner;
  planner.keep_out.push_back({"thrower", Vec3(-0.6, -0.5, -0.5), Vec3(0.6, 0.2, 0.6)});
  const PlanningConstraints constraints(planner, nominal_, 0.0322);
  const TrajectoryObjective objective(throws_, 0.0322, NoiseModel{}, 1000.0);
  PoseSearchOptions options;
  options.seed = 7;
  for (const Aim aim : {Aim::kLaunch, Aim::kFree}) {
    options.aim = aim;
    const PoseSearchSummary a = SearchPoses(objective, constraints, options);
    const PoseSearchSummary b = SearchPoses(objective, constraints, options);
    ASSERT_TRUE(a.feasible);
    EXPECT_EQ(a.total_error_mm, b.total_error_mm);
    EXPECT_EQ(a.cameras[0].position_m, b.cameras[0].position_m);
    EXPECT_EQ(a.evaluations, b.evaluations);
    for (const PlannedCamera& p : a.cameras) {
      EXPECT_EQ(constraints.Check(p.camera), Feasibility::kOk) << aim;
      EXPECT_FALSE(planner.keep_out[0].Contains(p.position_m));
    }
    // The convergence history only ever improves.
    for (size_t i = 1; i < a.convergence.size(); ++i) {
      EXPECT_LT(a.convergence[i].second, a.convergence[i - 1].second);
    }
    EXPECT_DOUBLE_EQ(a.convergence.back().second, a.total_error_mm);
  }
}

TEST_F(PoseSearch, AnInfeasibleProblemSaysSo) {
  PlannerOptions planner;
  planner.keep_out.push_back({"everything", Vec3(-9, -9, -9), Vec3(9, 9, 9)});
  const PlanningConstraints constraints(planner, nominal_, 0.0322);
  const TrajectoryObjective objective(throws_, 0.0322, NoiseModel{}, 1000.0);
  PoseSearchOptions options;
  options.global_evaluations = 50;
  options.local_evaluations = 20;
  const PoseSearchSummary s = SearchPoses(objective, constraints, options);
  EXPECT_FALSE(s.feasible);
  EXPECT_TRUE(s.cameras.empty());
}

// With mounts, every camera is on one (a wall rectangle or a pole), even outside the search box,
// and the plan names it.
TEST_F(PoseSearch, CamerasOnMountsStayOnThem) {
  PlannerOptions planner;
  Mount wall;
  wall.name = "wall";
  wall.corner_m = Vec3(2.0, 0.0, -0.5);  // beyond the search box's x = 1.5
  wall.edge_u_m = Vec3(0.0, 3.0, 0.0);
  wall.edge_v_m = Vec3(0.0, 0.0, 2.0);
  Mount pole;
  pole.name = "pole";
  pole.kind = MountKind::kPole;
  pole.base_m = Vec3(-1.0, 3.0, -0.5);
  pole.top_m = Vec3(-1.0, 3.0, 1.5);
  planner.mounts = {wall, pole};
  const PlanningConstraints constraints(planner, nominal_, 0.0322);
  const TrajectoryObjective objective(throws_, 0.0322, NoiseModel{}, 1000.0);
  PoseSearchOptions options;
  options.seed = 3;
  options.global_evaluations = 80;
  options.local_evaluations = 40;
  std::set<std::string> used;
  for (const Strategy strategy : {Strategy::kJoint, Strategy::kGreedy}) {
    options.strategy = strategy;
    options.cameras = 3;
    const PoseSearchSummary s = SearchPoses(objective, constraints, options);
    ASSERT_TRUE(s.feasible);
    for (const PlannedCamera& p : s.cameras) {
      used.insert(p.mount);
      if (p.mount == "wall") {
        EXPECT_NEAR(p.position_m.x(), 2.0, 1e-12);
        EXPECT_GE(p.position_m.y(), -1e-12);
        EXPECT_LE(p.position_m.y(), 3.0 + 1e-12);
        EXPECT_GE(p.position_m.z(), -0.5 - 1e-12);
        EXPECT_LE(p.position_m.z(), 1.5 + 1e-12);
      } else {
        ASSERT_EQ(p.mount, "pole");
        EXPECT_NEAR(p.position_m.x(), -1.0, 1e-12);
        EXPECT_NEAR(p.position_m.y(), 3.0, 1e-12);
        EXPECT_GE(p.position_m.z(), -0.5 - 1e-12);
        EXPECT_LE(p.position_m.z(), 1.5 + 1e-12);
      }
      EXPECT_EQ(constraints.Check(p.camera), Feasibility::kOk);
    }
  }
  EXPECT_FALSE(used.empty());
  EXPECT_EQ(PositionFromParameters(planner.mounts, planner.box_min_m, planner.box_max_m,
                                   Vec3(0.5, 0.25, 0.5)),
            Vec3(2.0, 0.75, 0.5));
  EXPECT_EQ(PositionFromParameters(planner.mounts, planner.box_min_m, planner.box_max_m,
                                   Vec3(1.99, 0.5, 0.9)),
            Vec3(-1.0, 3.0, 0.5));
}

TEST(NamedEnums, ParseWhatToStringGivesAndNothingElse) {
  for (const GlobalSearch g : {GlobalSearch::kDirectL, GlobalSearch::kCrs2, GlobalSearch::kMlsl,
                               GlobalSearch::kIsres}) {
    EXPECT_EQ(ParseEnum<GlobalSearch>(ToString(g)), g);
  }
  EXPECT_FALSE(ParseEnum<GlobalSearch>("SIMPLEX").has_value());
  EXPECT_EQ(EnumChoices<Strategy>(), "'joint' or 'greedy'");
  EXPECT_EQ(EnumChoices<LocalSearch>(), "'SBPLX', 'BOBYQA' or 'COBYLA'");
}

TEST(SubsetSearch, EnumeratesAllSubsetsInOrder) {
  const auto all = AllSubsets(4, 2);
  ASSERT_EQ(all.size(), 6u);
  EXPECT_EQ(all.front(), (std::vector<int>{0, 1}));
  EXPECT_EQ(all.back(), (std::vector<int>{2, 3}));
  EXPECT_EQ(AllSubsets(30, 3).size(), 4060u);
}

// A camera-set score with diminishing returns, like information: each candidate covers some
// of 40 "frames" with a precision; a frame's error is 1 / (sum of precisions).
struct Coverage {
  std::vector<std::vector<double>> precision;
  explicit Coverage(int candidates, std::uint64_t seed) {
    Rng rng(seed, 1);
    for (int c = 0; c < candidates; ++c) {
      std::vector<double> p(40);
      const int lo = static_cast<int>(rng.Uniform(0, 30));
      for (int k = 0; k < 40; ++k)
        p[static_cast<size_t>(k)] = (k >= lo && k < lo + 15) ? rng.Uniform(0.5, 2) : 0.01;
      precision.push_back(p);
    }
  }
  double operator()(const std::vector<int>& s) const {
    double total = 0;
    for (int k = 0; k < 40; ++k) {
      double info = 0;
      for (int c : s) info += precision[static_cast<size_t>(c)][static_cast<size_t>(k)];
      total += 1.0 / info;
    }
    return total;
  }
};

// The score is a set-cover-like problem (uncovered frames dominate), where greedy choices are
// known to be suboptimal at times: the search must find the exhaustive answer nearly always
// and say how far off it is otherwise.
TEST(SubsetSearch, GreedyWithSwapsNearlyAlwaysMatchesExhaustiveOnSmallProblems) {
  int matched = 0;
  int cases = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const Coverage score(8, seed);
    for (int k = 2; k <= 4; ++k) {
      const SubsetResult exact = ExhaustiveSubset(8, k, score);
      const SubsetResult greedy = GreedySwapSubset(8, k, score);
      EXPECT_GE(greedy.value, exact.value - 1e-9);
      matched += greedy.value <= exact.value * (1 + 1e-12) ? 1 : 0;
      ++cases;
    }
  }
  EXPECT_GE(matched, cases * 9 / 10) << matched << " of " << cases;
}

TEST(SubsetSearch, ThirtyCandidatesInAFractionOfTheExhaustiveEvaluations) {
  int matched = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const Coverage score(30, seed);
    const SubsetResult exact = ExhaustiveSubset(30, 3, score);
    const SubsetResult greedy = GreedySwapSubset(30, 3, score);
    EXPECT_LT(greedy.evaluations, exact.evaluations / 2);
    matched += greedy.value <= exact.value * (1 + 1e-12) ? 1 : 0;
  }
  EXPECT_GE(matched, 7);
}

}  // namespace
}  // namespace throwcam

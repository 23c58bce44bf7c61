// The model check: rank statistics worked by hand, and poses drawn in the study's own box.
#include "workflows/check_model.h"

#include <gtest/gtest.h>

#include "tests/workflows/test_studies.h"
#include "workflows/rank_statistics.h"

namespace throwcam {
namespace {

TEST(RankStatistics, RanksShareTiesAndSpearmanIsOneForAnyMonotoneMap) {
  EXPECT_EQ(Ranks({3.0, 1.0, 2.0}), (std::vector<double>{2, 0, 1}));
  EXPECT_EQ(Ranks({5.0, 1.0, 5.0, 0.0}), (std::vector<double>{2.5, 1, 2.5, 0}));
  const std::vector<double> x = {0.1, 0.5, 0.2, 3.0, 1.0};
  std::vector<double> cubed, negated;
  for (double v : x) {
    cubed.push_back(v * v * v + 7);
    negated.push_back(-v);
  }
  EXPECT_DOUBLE_EQ(Spearman(x, cubed), 1.0);
  EXPECT_DOUBLE_EQ(Spearman(x, negated), -1.0);
  // Hand-worked: ranks (0, 1, 2, 3) against (1, 0, 3, 2): rho = 1 - 6 * 4 / (4 * 15) = 0.6.
  EXPECT_NEAR(Spearman({1, 2, 3, 4}, {2, 1, 4, 3}), 0.6, 1e-12);
}

TEST(CheckModel, PosesLieInTheStudysSearchBox) {
  const Study study = PaperScene(
      2, "planner:\n  box_min_m: [0.3, -0.5, 0.0]\n  box_max_m: [1.0, 1.0, 0.6]\n");
  CheckModelOptions options;
  options.poses = 4;
  options.throws = 2;
  const ModelCheck c = CheckModel(study, options);
  ASSERT_GE(c.poses.size(), 3u);
  for (const PoseCheck& p : c.poses) {
    EXPECT_TRUE((p.position_m.array() >= study.planner.box_min_m.array()).all()) << p.name;
    EXPECT_TRUE((p.position_m.array() <= study.planner.box_max_m.array()).all()) << p.name;
    EXPECT_GT(p.frames_compared, 0);
    EXPECT_GT(p.Ratio(), 0.3);
    EXPECT_LT(p.Ratio(), 3.0);
  }
  EXPECT_EQ(c.checked.launch.throws, 2);
  EXPECT_EQ(c.checked.cameras.size(), c.poses.size());
  // The on-axis formula is exact on the axis only; the exact geometry everywhere.
  for (const OnAxisBias& b : c.on_axis) EXPECT_LT(b.exact_error_mm, 1e-6);
}

}  // namespace
}  // namespace throwcam

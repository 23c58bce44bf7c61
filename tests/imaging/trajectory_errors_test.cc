// The paper's error sums (Eq. 3.2-3.6) and sub-trajectories (Algorithm 2), worked by hand.
#include "imaging/trajectory_errors.h"

#include <gtest/gtest.h>


namespace throwcam {
namespace {

using Ranges = std::array<std::pair<int, int>, 4>;

TEST(SubTrajectoryRanges, SeventeenFramesAreThePapers1To5Then6To9Then10To13Then14To17) {
  // n_t = floor(17 / 4) = 4: frames 1..5, 6..9, 10..13, 14..17 (1-based, Fig. 7).
  EXPECT_EQ(SubTrajectoryRanges(17), (Ranges{{{0, 5}, {5, 9}, {9, 13}, {13, 17}}}));
}

TEST(SubTrajectoryRanges, OtherLengthsFollowAlgorithm2) {
  // n = 8: n_t = 2, last frames n_t + 1 = 3, 2 n_t + 1 = 5, 3 n_t + 1 = 7, n = 8.
  EXPECT_EQ(SubTrajectoryRanges(8), (Ranges{{{0, 3}, {3, 5}, {5, 7}, {7, 8}}}));
  // n = 12: n_t = 3: 1..4, 5..7, 8..10, 11..12.
  EXPECT_EQ(SubTrajectoryRanges(12), (Ranges{{{0, 4}, {4, 7}, {7, 10}, {10, 12}}}));
  // n = 4: n_t = 1: 1..2, 3..3, 4..4, and an empty last one (3 n_t + 1 = n).
  EXPECT_EQ(SubTrajectoryRanges(4), (Ranges{{{0, 2}, {2, 3}, {3, 4}, {4, 4}}}));
}

TEST(SumTrajectoryErrors, SumsEachSubTrajectoryAndCountsLostFrames) {
  // 8 frames of errors 1, 2, ..., 8 mm with frame 5 (1-based) lost.
  std::vector<std::optional<double>> e = {1, 2, 3, 4, std::nullopt, 6, 7, 8};
  const TrajectoryErrors t = SumTrajectoryErrors(e);
  EXPECT_DOUBLE_EQ(t.total_mm, 1 + 2 + 3 + 4 + 6 + 7 + 8);
  EXPECT_DOUBLE_EQ(t.sub_mm[0], 1 + 2 + 3);  // frames 1-3
  EXPECT_DOUBLE_EQ(t.sub_mm[1], 4);          // frames 4-5, 5 lost
  EXPECT_DOUBLE_EQ(t.sub_mm[2], 6 + 7);      // frames 6-7
  EXPECT_DOUBLE_EQ(t.sub_mm[3], 8);          // frame 8
  EXPECT_EQ(t.lost_frames, 1);
}

}  // namespace
}  // namespace throwcam

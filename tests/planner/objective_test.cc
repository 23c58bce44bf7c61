// The planner's objective of per-frame errors: the paper's sums with lost frames penalised,
// worked by hand.
#include "planner/objective.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace throwcam

// The paper's grid search (Algorithms 1, 2 and 4): one camera aimed at the launch point, placed
// on every point of a grid; each placement scored by its four sub-trajectory errors; the best
// placement per sub-trajectory kept. Algorithm 1 refines coarse to fine: a 500 mm grid over
// the search box, then 250 mm grids of +/-250 mm around the four best, then 100 mm grids of
// +/-100 mm around the four best of those. A dense grid at any spacing is the exhaustive check.
#pragma once

#include <array>
#include <functional>
#include <string>
#include <vector>

#include "planner/constraints.h"
#include "planner/objective.h"

namespace throwcam {

struct GridRecord {
  int stage = 0;  // 0: 500 mm, 1: 250 mm, 2: 100 mm (paper), or 0 for a dense grid
  Vec3 position_m = Vec3::Zero();
  Feasibility feasibility = Feasibility::kOk;
  ObjectiveValue value;  // valid when feasible
};

// Grid points from lo to hi (inclusive) in steps of spacing, all in whole millimetres so that
// the same grid always has the same points.
std::vector<Vec3> GridPoints(const Vec3& lo_m, const Vec3& hi_m, int spacing_mm);
// How many points GridPoints gives, without making them.
double GridPointCount(const Vec3& lo_m, const Vec3& hi_m, int spacing_mm);

// Algorithm 4: per sub-trajectory, the index of the feasible record with the least error
// (-1 when no record is feasible). Ties go to the first record, as in the paper.
std::array<int, 4> BestPerSubTrajectory(const std::vector<GridRecord>& records);

struct GridSearchResult {
  std::vector<GridRecord> records;             // every evaluated point, in evaluation order
  std::array<int, 4> best = {-1, -1, -1, -1};  // into records: the final answer per sub-trajectory
  int evaluations = 0;                         // objective evaluations (feasible points)
};

// Scores one camera position; thread-safe.
using PlacementScore = std::function<GridRecord(const Vec3& position_m)>;

// Algorithm 2 over a set of points, on `threads` workers (order of records = order of points).
std::vector<GridRecord> CaptureTrajectories(const std::vector<Vec3>& points, int stage,
                                            const PlacementScore& score, int threads);

// Algorithm 1 (500 -> 250 -> 100 mm).
GridSearchResult PaperGridSearch(const PlannerOptions& options, const PlacementScore& score,
                                 int threads);
// One grid over the whole search box.
GridSearchResult DenseGridSearch(const PlannerOptions& options, int spacing_mm,
                                 const PlacementScore& score, int threads);

}  // namespace throwcam

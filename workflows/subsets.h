// The subsets workflow (the paper's Table 4): camera sets of the study's cameras scored by the
// analytic objective, optionally measured through the image pipeline too; exhaustive where
// affordable, greedy plus swaps beyond, and the greedy answer beside the exhaustive one.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "planner/objective.h"
#include "studies/study.h"
#include "workflows/progress.h"

namespace throwcam {

struct SubsetsOptions {
  int min_size = 2;
  int max_size = 4;                // at most the number of cameras
  bool measure = false;            // also through the image pipeline (the objective's throws)
  int exhaustive_limit = 5000;     // more subsets of a size than this: greedy + swaps only
  int threads = 2;
  ProgressFn progress;
};

struct SubsetScore {
  std::vector<int> cameras;  // study indices, ascending
  std::string names;         // "C1+C3"
  ObjectiveValue value;
  std::optional<ObjectiveValue> measured;
  long measured_lost_frames = 0;  // summed over the throws
};

struct SubsetSizeBest {
  int size = 0;
  std::string names;
  double total_error_mm = 0.0;
  bool exhaustive = true;
  long evaluations = 0;
  // The greedy + swaps answer beside an exhaustive one.
  std::string greedy_names;
  double greedy_total_error_mm = 0.0;
  long greedy_evaluations = 0;
};

struct SubsetsResult {
  int candidates = 0;
  int objective_throws = 0;
  std::vector<SubsetScore> subsets;  // every exhaustively scored subset
  std::vector<SubsetSizeBest> best;  // per size
};

// InputError at the study's cameras when it has fewer than two.
SubsetsResult ScoreSubsets(const Study& study, const SubsetsOptions& options);

}  // namespace throwcam

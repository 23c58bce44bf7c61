// Choosing k of N candidate cameras. Exhaustive over every subset when that is affordable
// (the paper's Table 4 has 11 subsets of 4 cameras); for many candidates, greedy on the
// objective (each step adds the camera that lowers it most: the largest information gain),
// started from each of the three best single cameras, each followed by best-improvement
// single swaps until no swap helps.
#pragma once

#include <functional>
#include <vector>

namespace throwcam {

using SubsetScoreFn = std::function<double(const std::vector<int>& subset)>;

struct SubsetResult {
  std::vector<int> best;  // ascending indices
  double value = 0.0;
  int evaluations = 0;
};

// Every subset of `size` of 0..n-1, in lexicographic order.
std::vector<std::vector<int>> AllSubsets(int n, int size);
SubsetResult ExhaustiveSubset(int n, int size, const SubsetScoreFn& score);
SubsetResult GreedySwapSubset(int n, int size, const SubsetScoreFn& score);

}  // namespace throwcam

#include "planner/subset_search.h"

#include <algorithm>
#include <cmath>

#include "core/check.h"

namespace throwcam {

std::vector<std::vector<int>> AllSubsets(int n, int size) {
  THROWCAM_CHECK(size >= 1 && size <= n, "subset size", size, "of", n);
  std::vector<std::vector<int>> out;
  std::vector<int> s(static_cast<size_t>(size));
  for (int i = 0; i < size; ++i) s[static_cast<size_t>(i)] = i;
  for (;;) {
    out.push_back(s);
    int i = size - 1;
    while (i >= 0 && s[static_cast<size_t>(i)] == n - size + i) --i;
    if (i < 0) break;
    ++s[static_cast<size_t>(i)];
    for (int j = i + 1; j < size; ++j)
      s[static_cast<size_t>(j)] = s[static_cast<size_t>(j - 1)] + 1;
  }
  return out;
}

SubsetResult ExhaustiveSubset(int n, int size, const SubsetScoreFn& score) {
  SubsetResult out;
  out.value = INFINITY;
  for (const std::vector<int>& s : AllSubsets(n, size)) {
    const double v = score(s);
    ++out.evaluations;
    if (v < out.value) {
      out.value = v;
      out.best = s;
    }
  }
  return out;
}

namespace {

// Greedy from a forced first camera, then best-improvement single swaps until none helps.
SubsetResult GreedyFrom(int n, int size, int first, const SubsetScoreFn& score, int* evaluations) {
  std::vector<int> chosen = {first};
  double value = score(chosen);
  ++*evaluations;
  while (static_cast<int>(chosen.size()) < size) {
    int best = -1;
    double best_value = INFINITY;
    for (int c = 0; c < n; ++c) {
      if (std::find(chosen.begin(), chosen.end(), c) != chosen.end()) continue;
      std::vector<int> trial = chosen;
      trial.push_back(c);
      std::sort(trial.begin(), trial.end());
      const double v = score(trial);
      ++*evaluations;
      if (v < best_value) {
        best_value = v;
        best = c;
      }
    }
    chosen.push_back(best);
    std::sort(chosen.begin(), chosen.end());
    value = best_value;
  }
  for (;;) {
    std::vector<int> best_trial;
    double best_value = value;
    for (size_t i = 0; i < chosen.size(); ++i) {
      for (int c = 0; c < n; ++c) {
        if (std::find(chosen.begin(), chosen.end(), c) != chosen.end()) continue;
        std::vector<int> trial = chosen;
        trial[i] = c;
        std::sort(trial.begin(), trial.end());
        const double v = score(trial);
        ++*evaluations;
        if (v < best_value - 1e-12 * std::abs(best_value)) {
          best_value = v;
          best_trial = trial;
        }
      }
    }
    if (best_trial.empty()) break;
    chosen = best_trial;
    value = best_value;
  }
  SubsetResult out;
  out.best = chosen;
  out.value = value;
  return out;
}

}  // namespace

SubsetResult GreedySwapSubset(int n, int size, const SubsetScoreFn& score) {
  THROWCAM_CHECK(size >= 1 && size <= n, "subset size", size, "of", n);
  // Rank the single cameras; run the greedy chain from each of the best three, keep the best.
  int evaluations = 0;
  std::vector<std::pair<double, int>> singles;
  for (int c = 0; c < n; ++c) {
    singles.emplace_back(score({c}), c);
    ++evaluations;
  }
  std::stable_sort(singles.begin(), singles.end());
  SubsetResult out;
  out.value = INFINITY;
  const int chains = std::min(3, n);
  for (int i = 0; i < chains; ++i) {
    SubsetResult r =
        GreedyFrom(n, size, singles[static_cast<size_t>(i)].second, score, &evaluations);
    if (r.value < out.value) out = r;
  }
  out.evaluations = evaluations;
  return out;
}

}  // namespace throwcam

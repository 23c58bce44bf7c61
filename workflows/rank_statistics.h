// Rank statistics for comparing a model with measurements over cases.
#pragma once

#include <vector>

namespace throwcam {

// Ranks 0 .. n-1 of the values, ties sharing their mean rank.
std::vector<double> Ranks(const std::vector<double>& values);
// Pearson's correlation of two equally long samples (NaN when either is constant).
double Pearson(const std::vector<double>& a, const std::vector<double>& b);
// Spearman's rank correlation: Pearson's of the ranks.
double Spearman(const std::vector<double>& a, const std::vector<double>& b);

}  // namespace throwcam

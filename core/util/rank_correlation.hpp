#pragma once
// Spearman's rank correlation: how well two lists of scores order the same items alike.

#include <span>
#include <vector>

namespace gac {

/// Ranks 1..n of `values` in ascending order; tied values share the mean of their ranks.
std::vector<double> averageRanks(std::span<const double> values);

/// Spearman's rho of two equally long lists (the Pearson correlation of their average
/// ranks): 1 for the same order, -1 for the reverse. 0 when either list has fewer than two
/// distinct values (no order to compare).
double spearmanCorrelation(std::span<const double> a, std::span<const double> b);

}  // namespace gac

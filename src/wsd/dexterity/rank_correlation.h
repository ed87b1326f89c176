// Spearman's rank correlation (the agreement of two dexterity maps, experiments/dexterity_maps):
//   ρ_s = Pearson correlation of the ranks of a and of b, ties given their average rank,
// which for untied data equals 1 − 6 Σ d_k² / (n (n² − 1)), d_k the rank difference of item k.
#pragma once

#include <vector>

namespace wsd {

// Ranks 1 … n of `values`, ties averaged.
std::vector<double> AverageRanks(const std::vector<double>& values);
// ρ_s of two equally long series with n ≥ 2; NaN when either is constant.
double SpearmanCorrelation(const std::vector<double>& a, const std::vector<double>& b);

}  // namespace wsd

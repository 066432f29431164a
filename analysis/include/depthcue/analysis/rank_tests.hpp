#pragma once

// Rank tests as R computes them (stats::wilcox.test, kruskal.test, friedman.test), two-sided.
//
// Wilcoxon rank-sum (Mann–Whitney): W = the ranks of `a` summed, less n1(n1 + 1)/2. Exact
// (the null distribution counted) when both groups have fewer than 50 values and there are
// no ties; otherwise normal, with the tie correction of the variance and a continuity
// correction of 0.5, as R's default.
// Wilcoxon signed-rank: differences a − b, zeros dropped, V = the ranks of the
// positive ones summed; exact when fewer than 50 remain without ties or zeros, else normal
// with the same corrections.
// Kruskal–Wallis H and Friedman's chi-squared, corrected for ties, against chi-squared with
// k − 1 degrees of freedom.

#include <span>
#include <vector>

namespace depthcue::analysis {

struct RankTest {
  double statistic = 0.0; // W, V, H or Friedman's chi-squared
  double df = 0.0;        // chi-squared tests; 0 for W and V
  double p = 1.0;
  bool exact = false;
  bool ties = false; // ties (or, for V, zero differences) were present
  std::size_t n = 0; // values (signed-rank: nonzero differences; Friedman: blocks)
};

// Throws DomainError for an empty group, non-finite values, or (signed-rank) no nonzero
// difference and unequal lengths.
RankTest wilcoxonRankSum(std::span<const double> a, std::span<const double> b);
RankTest wilcoxonSignedRank(std::span<const double> a, std::span<const double> b);
// Groups: at least two, none empty; DomainError when every value is tied.
RankTest kruskalWallis(const std::vector<std::vector<double>>& groups);
// blocks[i][j]: block (subject) i, treatment j; every block the same length >= 2.
RankTest friedman(const std::vector<std::vector<double>>& blocks);

// Midranks (1-based; ties share their mean rank) of `values`, in their order; no NaN (the
// tests check their input for finite values first).
std::vector<double> midranks(std::span<const double> values);

} // namespace depthcue::analysis

#pragma once

// Tests on tables of counts, as R computes them: chisq.test (Pearson's chi-squared test of
// independence, with Yates's continuity correction for 2 x 2 tables unless turned off),
// fisher.test (exact; the conditional maximum-likelihood odds ratio and its interval for
// 2 x 2) and prop.test for two proportions.

#include <cstddef>
#include <optional>
#include <vector>

namespace depthcue::analysis {

// counts[r][c]: row r, column c; every row the same length.
using CountTable = std::vector<std::vector<std::size_t>>;

struct ChiSquareTest {
  double statistic = 0.0, df = 0.0, p = 1.0;
  bool yates = false; // a 2 x 2 continuity correction above 0 was applied (as R names it)
  std::vector<std::vector<double>> expected; // row total x column total / N
  double smallestExpected = 0.0;             // R warns below 5: the approximation may be poor
};

// Throws DomainError for fewer than two rows or columns, rows of unequal length, or a row
// or column that sums to 0 (its expected counts would be 0).
ChiSquareTest chiSquareIndependence(const CountTable& counts, bool yates = true);

struct FisherExactTest {
  double p = 1.0; // two-sided: the tables as or less probable than the observed one (R's rule:
                  // ties within a factor 1 + 1e-7 for 2 x 2, 3.45254e-7 in log for r x c)
  // 2 x 2 only: the conditional MLE of the odds ratio and its interval, from the
  // noncentral hypergeometric distribution (R's estimate and conf.int); +inf where the
  // data put no bound.
  std::optional<double> oddsRatio, ciLow, ciHigh;
  double confidence = 0.95;
  std::size_t steps = 0; // 2 x 2: the values the (1, 1) cell can take; r x c: search steps
};

// r x c tables are enumerated with the network algorithm's bounds; throws DomainError beyond
// kFisherMaxSteps steps of the search (use the chi-squared test), and as
// chiSquareIndependence for the shape.
inline constexpr std::size_t kFisherMaxSteps = 5'000'000;
FisherExactTest fisherExact(const CountTable& counts, double confidence = 0.95);

// prop.test(c(k1, k2), c(n1, n2)): the chi-squared test of equal proportions (Yates's
// correction unless turned off) and the Wald interval of p1 - p2 with the same correction.
struct TwoProportionTest {
  double p1 = 0.0, p2 = 0.0;
  double statistic = 0.0, df = 1.0, p = 1.0;
  double ciLow = 0.0, ciHigh = 0.0, confidence = 0.95;
  bool yates = true;
};
// Throws DomainError for n = 0, k > n, both proportions 0 or both 1, or a confidence outside
// (0, 1).
TwoProportionTest twoProportionTest(std::size_t k1, std::size_t n1, std::size_t k2, std::size_t n2,
                                    bool yates = true, double confidence = 0.95);

} // namespace depthcue::analysis

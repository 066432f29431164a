#pragma once

#include "depthcue/analysis/group.hpp"

#include <cstddef>

namespace depthcue::analysis {

// Welch's two-sample t-test of mean(a) - mean(b) = 0, two-sided, with a confidence interval
// of the difference. Throws DomainError for a group with fewer than two values or when both
// groups have zero variance.
struct WelchTTest {
  double t = 0.0, df = 0.0, p = 1.0;
  double meanDifference = 0.0; // mean(a) - mean(b)
  double ciLow = 0.0, ciHigh = 0.0;
};
WelchTTest welchTTest(const Group& a, const Group& b, double confidence = 0.95);

enum class Alternative { TwoSided, Greater, Less };

// Exact binomial test of k successes in n trials against the rate p0, as R's binom.test: the
// two-sided p sums every outcome no more probable than the observed one (relative tolerance
// 1e-7); the Clopper-Pearson interval is two-sided for TwoSided and one-sided otherwise.
struct BinomialTest {
  std::size_t k = 0, n = 0;
  double p0 = 0.5, p = 1.0;
  double estimate = 0.0; // k / n
  double ciLow = 0.0, ciHigh = 1.0;
};
// Throws DomainError for n == 0, k > n, p0 outside (0, 1) or confidence outside (0, 1).
BinomialTest binomialTest(std::size_t k, std::size_t n, double p0, Alternative alt,
                          double confidence = 0.95);

} // namespace depthcue::analysis

#pragma once

// Simple linear regression y = a + b x by ordinary least squares, with the t-based interval
// and two-sided p of the slope, as R's summary(lm(y ~ x)) and confint report them.

#include <cstddef>
#include <span>

namespace depthcue::analysis {

struct LinearFit {
  std::size_t n = 0;
  double intercept = 0.0;
  double slope = 0.0;
  double slopeSe = 0.0;
  double slopeCiLow = 0.0, slopeCiHigh = 0.0;
  double t = 0.0;  // slope / slopeSe
  double df = 0.0; // n − 2
  double p = 1.0;  // two-sided, H0: slope = 0
  double residualSd = 0.0;
  double rSquared = 0.0; // NaN when every y is the same
};

// Throws DomainError for unequal lengths, fewer than three points, non-finite values, x
// without spread, or a confidence outside (0, 1). A perfect fit has slopeSe 0, t ±inf, p 0.
LinearFit linearRegression(std::span<const double> x, std::span<const double> y,
                           double confidence = 0.95);

} // namespace depthcue::analysis

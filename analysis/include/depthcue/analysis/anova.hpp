#pragma once

#include "depthcue/analysis/group.hpp"

#include <span>

namespace depthcue::analysis {

// Classic one-way between-subjects ANOVA (equal variances assumed), groups of any sizes.
// Sums of squares are computed from values shifted by a common reference and two-pass group
// means, so a shared offset (e.g. 1e12 + O(1) deviations) costs no precision.
struct OneWayAnova {
  double dfBetween = 0.0, dfWithin = 0.0;
  double ssBetween = 0.0, ssWithin = 0.0;
  double msBetween = 0.0, msWithin = 0.0;
  double f = 0.0;       // +inf when ssWithin == 0 and ssBetween > 0; 0 when the means agree
  double p = 1.0;       // upper-tail p of F(dfBetween, dfWithin); 0 when f is +inf
  double r2 = 0.0;      // ssBetween / ssTotal (equals eta2 in a one-way design)
  double eta2 = 0.0;    // ssBetween / ssTotal
  double omega2 = 0.0;  // (ssBetween - dfBetween msWithin) / (ssTotal + msWithin)
  double residSd = 0.0; // sqrt(msWithin)
};

// Throws DomainError for fewer than two groups, an empty group, a non-finite value, no
// within-group degrees of freedom (every group of size 1), or all values identical (F = 0/0).
// Groups of size 1 are allowed otherwise.
OneWayAnova oneWayAnova(std::span<const Group> groups);

// A confidence interval for the population eta^2 of an effect tested by F(df1, df2), by
// inverting the noncentral F in its noncentrality (Steiger 2004): ncpLow is the lambda at
// which the observed F is the upper (1 + confidence) / 2 quantile, ncpHigh where it is the
// lower (1 - confidence) / 2 one, each clamped at 0, and eta^2 = lambda / (lambda + df1 +
// df2 + 1), the population proportion of variance with N = df1 + df2 + 1 observations. In
// the population eta^2 and omega^2 are one parameter; this interval is for it (the sample
// eta^2 is biased upward, omega^2 less so).
struct EtaSquaredInterval {
  double confidence = 0.95;
  double ncpLow = 0.0, ncpHigh = 0.0;
  double low = 0.0, high = 0.0;
};
// Throws DomainError for f < 0 or not finite, df not finite and > 0, confidence not in (0, 1).
EtaSquaredInterval etaSquaredInterval(double f, double df1, double df2, double confidence = 0.95);

// Welch's heteroscedastic one-way ANOVA (R's oneway.test(var.equal = FALSE)).
struct WelchAnova {
  double f = 0.0, df1 = 0.0, df2 = 0.0, p = 1.0;
};

// Throws DomainError for fewer than two groups, a group with fewer than two values, or a group
// with zero variance (its weight n / s^2 would be infinite).
WelchAnova welchAnova(std::span<const Group> groups);

} // namespace depthcue::analysis

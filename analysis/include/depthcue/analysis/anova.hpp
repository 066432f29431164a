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

// Welch's heteroscedastic one-way ANOVA (R's oneway.test(var.equal = FALSE)).
struct WelchAnova {
  double f = 0.0, df1 = 0.0, df2 = 0.0, p = 1.0;
};

// Throws DomainError for fewer than two groups, a group with fewer than two values, or a group
// with zero variance (its weight n / s^2 would be infinite).
WelchAnova welchAnova(std::span<const Group> groups);

} // namespace depthcue::analysis

#pragma once

// t-tests with their standardised effect sizes, as R's t.test and the effectsize package
// report them: one-sample, paired (on the differences), Student (pooled variance) and Welch.
//
// Cohen's d: one-sample and paired, (mean − mu) / SD (paired: d_z, of the differences);
// two-sample, the mean difference over the pooled SD (Welch too: the variances are not
// assumed equal for the test, but d is the pooled-SD d a reader compares across studies).
// Hedges' g = J d with J = Γ(df/2) / (√(df/2) Γ((df − 1)/2)), the exact small-sample
// correction. The interval of d inverts the noncentral t: with t = d·c (c = √n, or
// √(n1 n2 / (n1 + n2))), the bounds are λ / c where the noncentral t of df degrees and
// noncentrality λ puts t at its (1 ± confidence) / 2 quantile (Steiger & Fouladi 1997;
// Welch's uses Student's df, n1 + n2 − 2). g's interval is J times d's; with df = 1 g and its
// interval are NaN (J → 0 there: undefined, not zero).

#include "depthcue/analysis/group.hpp"

#include <cstddef>
#include <span>

namespace depthcue::analysis {

enum class TTestKind { OneSample, Paired, Student, Welch };

struct TTestResult {
  TTestKind kind = TTestKind::OneSample;
  std::size_t n1 = 0, n2 = 0; // values (paired: pairs, n2 = n1; one-sample: n2 = 0)
  double estimate = 0.0;      // mean − mu, mean difference (paired: of a − b), m1 − m2
  double ciLow = 0.0, ciHigh = 0.0;
  double t = 0.0, df = 0.0, p = 1.0; // two-sided
  double cohenD = 0.0, dCiLow = 0.0, dCiHigh = 0.0;
  double hedgesG = 0.0, gCiLow = 0.0, gCiHigh = 0.0;
};

// Throws DomainError for fewer than two values (pairs; per group), non-finite values, a
// confidence outside (0, 1), unequal pair counts, or zero variance (t undefined).
TTestResult oneSampleTTest(std::span<const double> x, double mu, double confidence = 0.95);
TTestResult pairedTTest(std::span<const double> a, std::span<const double> b,
                        double confidence = 0.95);
TTestResult twoSampleTTest(std::span<const double> a, std::span<const double> b, bool welch,
                           double confidence = 0.95);

// The noncentrality λ at which P(T ≤ t) = p for T noncentral t with df degrees of freedom.
double noncentralTLambda(double t, double df, double p);

// Hedges' correction J(df).
double hedgesJ(double df);

} // namespace depthcue::analysis

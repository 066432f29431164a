#pragma once

namespace depthcue::analysis {

// P(F > f) for F ~ F(df1, df2), from the complement so tiny p keep their digits. Non-integer
// degrees of freedom are fine; f = +inf gives 0. Throws DomainError for f < 0 or NaN, or
// df1, df2 not finite and > 0.
double fUpperTailP(double f, double df1, double df2);

// Quantile of Student's t with df degrees of freedom (df > 0, 0 < p < 1).
double studentTQuantile(double p, double df);

// Two-sided p of Student's t: P(|T| >= |t|).
double studentTTwoSidedP(double t, double df);

} // namespace depthcue::analysis

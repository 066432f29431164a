#pragma once

namespace depthcue::analysis {

// P(F > f) for F ~ F(df1, df2), from the complement so tiny p keep their digits. Non-integer
// degrees of freedom are fine; f = +inf gives 0. Throws DomainError for f < 0 or NaN, or
// df1, df2 not finite and > 0.
double fUpperTailP(double f, double df1, double df2);

// P(X > x) for X ~ chi-squared(df), from the complement; x = +inf gives 0. Throws
// DomainError for x < 0 or NaN, or df not finite and > 0.
double chiSquaredUpperP(double x, double df);

// Quantile of Student's t with df degrees of freedom (df > 0, 0 < p < 1).
double studentTQuantile(double p, double df);

// Two-sided p of Student's t: P(|T| >= |t|).
double studentTTwoSidedP(double t, double df);

// The studentized range: Q = (max - min of k independent N(mu, sigma^2) values) / S, where
// df S^2 / sigma^2 ~ chi-squared(df) independently; Tukey's HSD and Games-Howell refer their
// statistics to it. P(Q > q), by adaptive Gauss-Kronrod quadrature of the defining double
// integral written for the upper tail (no 1 - CDF), so p-values of 1e-20 keep their digits:
// about 13 significant digits where R's ptukey keeps 6 to 8. df = +inf gives the range of k
// standard normals. Throws DomainError for q < 0 or NaN, groups < 2 or not finite, df not > 0.
double studentizedRangeUpperP(double q, double groups, double df);

// The q with P(Q <= q) = p (0 < p < 1), inverted from studentizedRangeUpperP to about 12
// digits (R's qtukey stops at 4).
double studentizedRangeQuantile(double p, double groups, double df);

} // namespace depthcue::analysis

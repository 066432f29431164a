#pragma once

#include <cstddef>

namespace depthcue::analysis {

// Power of a balanced one-way ANOVA with k groups of n, effect size Cohen's f, level alpha:
// P(F' > F_crit) with F' non-central F(k - 1, k (n - 1), lambda = f^2 k n), as G*Power and
// R's pwr.anova.test. Throws DomainError for f < 0, alpha outside (0, 1), k < 2 or n < 2.
double anovaPower(double cohenF, double alpha, std::size_t groups, std::size_t nPerGroup);

// Smallest n per group whose power reaches wantedPower (alpha < wantedPower < 1, f > 0).
// Throws DomainError when the inputs admit no answer or it would exceed 10,000,000 per group.
std::size_t anovaSampleSize(double cohenF, double alpha, std::size_t groups, double wantedPower);

// Cohen's f = sqrt(eta2 / (1 - eta2)); throws DomainError unless 0 <= eta2 < 1.
double cohenFFromEta2(double eta2);

// Partial eta2 of an F test: F df1 / (F df1 + df2); throws DomainError for F < 0 or df <= 0.
double eta2FromF(double f, double df1, double df2);

} // namespace depthcue::analysis

#pragma once

// One-way repeated-measures ANOVA: one within-subject factor of k levels, one value per
// subject and level (y[subject][level]), as R's aov(y ~ cond + Error(subject / cond)), with
// the sphericity of its k − 1 orthonormal contrasts as R's mauchly.test and
// anova.mlm(test = "Spherical") compute it:
//
//   Greenhouse–Geisser ε = (tr Σ)² / ((k − 1) tr Σ²), Σ the contrasts' covariance;
//   Huynh–Feldt ε = (n (k − 1) ε_GG − 2) / ((k − 1)(n − 1 − (k − 1) ε_GG)), reported as
//   computed (it may exceed 1) and capped at 1 for its p;
//   Mauchly's W = det Σ / (tr Σ / (k − 1))^(k − 1), its p from Anderson's chi-squared series
//   with the second-order term (R's mauchly.test writes k for k − 1 in one factor of that
//   term, so from k = 4 on its p differs in the fifth digit; tests/analysis/data/rm_anova.R).
//
// Effect sizes: partial η² = SS_cond / (SS_cond + SS_error) and generalized η² (Olejnik &
// Algina 2003, as afex's "ges") = SS_cond / (SS_cond + SS_subjects + SS_error).

#include <cstddef>
#include <optional>
#include <vector>

namespace depthcue::analysis {

struct RmAnova {
  std::size_t subjects = 0, levels = 0;
  double ssCondition = 0.0, ssSubjects = 0.0, ssError = 0.0;
  double df1 = 0.0, df2 = 0.0; // k − 1, (k − 1)(n − 1)
  double f = 0.0, p = 1.0;
  double partialEta2 = 0.0, generalizedEta2 = 0.0;
  // Sphericity: none with two levels (one contrast is always spherical); hfEpsilon and hfP
  // also none where ε_HF is undefined (two subjects), mauchlyP where W is 0.
  std::optional<double> ggEpsilon, hfEpsilon, ggP, hfP, mauchlyW, mauchlyP;
};

// Throws DomainError for fewer than two subjects or levels, ragged rows, non-finite values,
// or an error term of zero up to rounding (at most 1e-12 of the total: F undefined).
RmAnova rmAnova(const std::vector<std::vector<double>>& y);

} // namespace depthcue::analysis

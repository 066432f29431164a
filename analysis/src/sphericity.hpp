#pragma once

// Internal: the sphericity of a within-subject term's orthonormal contrasts, shared by the
// one-way repeated-measures ANOVA and the factorial one. `spread` is the contrasts' residual
// SSP or covariance (every statistic here is scale-free), d × d with d ≥ 2.

#include <cstddef>
#include <optional>
#include <vector>

namespace depthcue::analysis::detail {

struct Sphericity {
  double ggEpsilon = 1.0;
  std::optional<double> hfEpsilon; // none where undefined (the denominator vanishes)
  double mauchlyW = 1.0;
  std::optional<double> mauchlyP; // none where W is 0 or df_res < d
};

// ε_GG = (tr S)² / (d tr S²); ε_HF = ((df + 1) d ε_GG − 2) / (d (df − d ε_GG));
// W = det S / (tr S / d)^d with Anderson's chi-squared series (second-order term) on df.
Sphericity sphericity(const std::vector<std::vector<double>>& spread, double residualDf);

// k − 1 orthonormal contrasts of k levels, as rows (normalised Helmert: contrast j compares
// level j + 1 with the mean of the levels before it).
std::vector<std::vector<double>> orthonormalHelmert(std::size_t k);

// det of a small square matrix by Gaussian elimination with partial pivoting.
double determinant(std::vector<std::vector<double>> a);

} // namespace depthcue::analysis::detail

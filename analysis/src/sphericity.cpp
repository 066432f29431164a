#include "sphericity.hpp"

#include "depthcue/analysis/distributions.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <utility>

namespace depthcue::analysis::detail {

std::vector<std::vector<double>> orthonormalHelmert(std::size_t k) {
  std::vector<std::vector<double>> c(k - 1, std::vector<double>(k, 0.0));
  for (std::size_t j = 1; j < k; ++j) {
    const double norm = std::sqrt(static_cast<double>(j * (j + 1)));
    for (std::size_t i = 0; i < j; ++i) {
      c[j - 1][i] = 1.0 / norm;
    }
    c[j - 1][j] = -static_cast<double>(j) / norm;
  }
  return c;
}

double determinant(std::vector<std::vector<double>> a) {
  const std::size_t n = a.size();
  double det = 1.0;
  for (std::size_t col = 0; col < n; ++col) {
    std::size_t pivot = col;
    for (std::size_t r = col + 1; r < n; ++r) {
      if (std::abs(a[r][col]) > std::abs(a[pivot][col])) {
        pivot = r;
      }
    }
    if (a[pivot][col] == 0.0) {
      return 0.0;
    }
    if (pivot != col) {
      std::swap(a[pivot], a[col]);
      det = -det;
    }
    det *= a[col][col];
    for (std::size_t r = col + 1; r < n; ++r) {
      const double factor = a[r][col] / a[col][col];
      for (std::size_t c = col; c < n; ++c) {
        a[r][c] -= factor * a[col][c];
      }
    }
  }
  return det;
}

Sphericity sphericity(const std::vector<std::vector<double>>& spread, double residualDf) {
  const std::size_t d = spread.size();
  double trace = 0.0, traceSquared = 0.0;
  for (std::size_t a = 0; a < d; ++a) {
    trace += spread[a][a];
    for (std::size_t b = 0; b < d; ++b) {
      traceSquared += spread[a][b] * spread[b][a];
    }
  }
  const auto pd = static_cast<double>(d);
  Sphericity s;
  s.ggEpsilon = trace * trace / (pd * traceSquared);
  const double hf =
      ((residualDf + 1.0) * pd * s.ggEpsilon - 2.0) / (pd * (residualDf - pd * s.ggEpsilon));
  // Where the spread has rank 1 with df_res = 1 the denominator vanishes: ε_HF is then
  // undefined, as R's NaN, rather than a negative or 0/0 number.
  if (std::isfinite(hf) && hf > 0.0) {
    s.hfEpsilon = hf;
  }
  // A singular spread (fewer residual df than contrasts) can round to a tiny negative
  // determinant.
  s.mauchlyW = std::max(0.0, determinant(spread) / std::pow(trace / pd, pd));
  if (s.mauchlyW > 0.0 && residualDf >= pd) {
    const double rho = 1.0 - (2.0 * pd * pd + pd + 2.0) / (6.0 * pd * residualDf);
    const double w2 = (pd + 2.0) * (pd - 1.0) * (pd - 2.0) *
                      (2.0 * pd * pd * pd + 6.0 * pd * pd + 3.0 * pd + 2.0) /
                      (288.0 * (residualDf * pd * rho) * (residualDf * pd * rho));
    const double z = -residualDf * rho * std::log(s.mauchlyW);
    const double f = pd * (pd + 1.0) / 2.0 - 1.0;
    const double pr1 = chiSquaredUpperP(z, f);
    const double pr2 = chiSquaredUpperP(z, f + 4.0);
    s.mauchlyP = pr1 + w2 * (pr2 - pr1);
  }
  return s;
}

} // namespace depthcue::analysis::detail

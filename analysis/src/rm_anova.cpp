#include "depthcue/analysis/rm_anova.hpp"

#include "boost_call.hpp"
#include "depthcue/analysis/distributions.hpp"
#include "depthcue/core/error.hpp"

#include <boost/math/distributions/chi_squared.hpp>
#include <cmath>
#include <fmt/format.h>

namespace depthcue::analysis {

namespace {

using Matrix = std::vector<std::vector<double>>;

// k − 1 orthonormal contrasts of k levels (normalised Helmert: contrast j compares level j + 1
// with the mean of the levels before it), as rows.
Matrix helmert(std::size_t k) {
  Matrix c(k - 1, std::vector<double>(k, 0.0));
  for (std::size_t j = 1; j < k; ++j) {
    const double norm = std::sqrt(static_cast<double>(j * (j + 1)));
    for (std::size_t i = 0; i < j; ++i) {
      c[j - 1][i] = 1.0 / norm;
    }
    c[j - 1][j] = -static_cast<double>(j) / norm;
  }
  return c;
}

// det of a small symmetric positive semi-definite matrix by Gaussian elimination with
// partial pivoting (k is a handful of levels).
double determinant(Matrix a) {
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

double chiSquaredUpper(double x, double df) {
  return detail::boostCall(fmt::format("chi-squared: upper tail at {} with df {}", x, df), [&] {
    return boost::math::cdf(
        boost::math::complement(boost::math::chi_squared_distribution<double>(df), x));
  });
}

} // namespace

RmAnova rmAnova(const std::vector<std::vector<double>>& y) {
  const char* test = "repeated-measures ANOVA";
  if (y.size() < 2) {
    throw DomainError(fmt::format("{}: needs at least two subjects, got {}", test, y.size()));
  }
  const std::size_t k = y.front().size();
  if (k < 2) {
    throw DomainError(fmt::format("{}: needs at least two levels, got {}", test, k));
  }
  for (const auto& row : y) {
    if (row.size() != k) {
      throw DomainError(
          fmt::format("{}: a subject has {} values where the first has {}", test, row.size(), k));
    }
    for (const double v : row) {
      if (!std::isfinite(v)) {
        throw DomainError(fmt::format("{}: a value is not finite ({})", test, v));
      }
    }
  }
  const std::size_t n = y.size();
  const auto nd = static_cast<double>(n);
  const auto kd = static_cast<double>(k);
  // Deviations from the first value keep a shared offset out of the squares.
  const double shift = y[0][0];
  std::vector<double> subjectMean(n, 0.0), levelMean(k, 0.0);
  double grand = 0.0;
  for (std::size_t s = 0; s < n; ++s) {
    for (std::size_t j = 0; j < k; ++j) {
      const double v = y[s][j] - shift;
      subjectMean[s] += v / kd;
      levelMean[j] += v / nd;
      grand += v / (nd * kd);
    }
  }
  RmAnova r;
  r.subjects = n;
  r.levels = k;
  for (std::size_t s = 0; s < n; ++s) {
    r.ssSubjects += kd * (subjectMean[s] - grand) * (subjectMean[s] - grand);
  }
  for (std::size_t j = 0; j < k; ++j) {
    r.ssCondition += nd * (levelMean[j] - grand) * (levelMean[j] - grand);
  }
  for (std::size_t s = 0; s < n; ++s) {
    for (std::size_t j = 0; j < k; ++j) {
      const double e = (y[s][j] - shift) - subjectMean[s] - levelMean[j] + grand;
      r.ssError += e * e;
    }
  }
  r.df1 = kd - 1.0;
  r.df2 = (kd - 1.0) * (nd - 1.0);
  // Zero up to rounding (exactly additive data leave 1e-29 where 0 is meant): F would be
  // noise over noise.
  if (r.ssError <= 1e-12 * (r.ssCondition + r.ssSubjects + r.ssError)) {
    throw DomainError(fmt::format("{}: the error term is zero (every subject differs between "
                                  "levels by the same amounts), so F is undefined",
                                  test));
  }
  r.f = (r.ssCondition / r.df1) / (r.ssError / r.df2);
  r.p = fUpperTailP(r.f, r.df1, r.df2);
  r.partialEta2 = r.ssCondition / (r.ssCondition + r.ssError);
  r.generalizedEta2 = r.ssCondition / (r.ssCondition + r.ssSubjects + r.ssError);
  if (k == 2) {
    return r;
  }
  // The contrasts' scores per subject, centred, and their covariance Σ.
  const Matrix c = helmert(k);
  const std::size_t p = k - 1;
  Matrix scores(n, std::vector<double>(p, 0.0));
  std::vector<double> means(p, 0.0);
  for (std::size_t s = 0; s < n; ++s) {
    for (std::size_t a = 0; a < p; ++a) {
      for (std::size_t j = 0; j < k; ++j) {
        scores[s][a] += c[a][j] * (y[s][j] - shift);
      }
      means[a] += scores[s][a] / nd;
    }
  }
  Matrix sigma(p, std::vector<double>(p, 0.0));
  for (std::size_t s = 0; s < n; ++s) {
    for (std::size_t a = 0; a < p; ++a) {
      for (std::size_t b = 0; b < p; ++b) {
        sigma[a][b] += (scores[s][a] - means[a]) * (scores[s][b] - means[b]) / (nd - 1.0);
      }
    }
  }
  double trace = 0.0, traceSquared = 0.0;
  for (std::size_t a = 0; a < p; ++a) {
    trace += sigma[a][a];
    for (std::size_t b = 0; b < p; ++b) {
      traceSquared += sigma[a][b] * sigma[b][a];
    }
  }
  const auto pd = static_cast<double>(p);
  const double gg = trace * trace / (pd * traceSquared);
  const double residualDf = nd - 1.0;
  const double hf = ((residualDf + 1.0) * pd * gg - 2.0) / (pd * (residualDf - pd * gg));
  r.ggEpsilon = gg;
  r.ggP = fUpperTailP(r.f, gg * r.df1, gg * r.df2);
  // With two subjects the denominator vanishes (Σ has rank 1): ε_HF is then undefined, as
  // R's NaN, rather than a negative or 0/0 number.
  if (std::isfinite(hf) && hf > 0.0) {
    r.hfEpsilon = hf;
    const double hfUsed = std::min(1.0, hf);
    r.hfP = fUpperTailP(r.f, hfUsed * r.df1, hfUsed * r.df2);
  }
  // Mauchly: W from Σ; its p as mauchly.test, on the residual df n − 1.
  // A singular Σ (fewer subjects than contrasts) can round to a tiny negative determinant.
  const double w = std::max(0.0, determinant(sigma) / std::pow(trace / pd, pd));
  r.mauchlyW = w;
  if (w > 0.0 && residualDf >= pd) {
    const double rho = 1.0 - (2.0 * pd * pd + pd + 2.0) / (6.0 * pd * residualDf);
    const double w2 = (pd + 2.0) * (pd - 1.0) * (pd - 2.0) *
                      (2.0 * pd * pd * pd + 6.0 * pd * pd + 3.0 * pd + 2.0) /
                      (288.0 * (residualDf * pd * rho) * (residualDf * pd * rho));
    const double z = -residualDf * rho * std::log(w);
    const double f = pd * (pd + 1.0) / 2.0 - 1.0;
    const double pr1 = chiSquaredUpper(z, f);
    const double pr2 = chiSquaredUpper(z, f + 4.0);
    r.mauchlyP = pr1 + w2 * (pr2 - pr1);
  }
  return r;
}

} // namespace depthcue::analysis

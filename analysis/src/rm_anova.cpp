#include "depthcue/analysis/rm_anova.hpp"

#include "depthcue/analysis/distributions.hpp"
#include "depthcue/core/error.hpp"
#include "sphericity.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace depthcue::analysis {

namespace {

using Matrix = std::vector<std::vector<double>>;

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
  const Matrix c = detail::orthonormalHelmert(k);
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
  const detail::Sphericity s = detail::sphericity(sigma, nd - 1.0);
  r.ggEpsilon = s.ggEpsilon;
  r.ggP = fUpperTailP(r.f, s.ggEpsilon * r.df1, s.ggEpsilon * r.df2);
  if (s.hfEpsilon) {
    r.hfEpsilon = *s.hfEpsilon;
    const double hfUsed = std::min(1.0, *s.hfEpsilon);
    r.hfP = fUpperTailP(r.f, hfUsed * r.df1, hfUsed * r.df2);
  }
  r.mauchlyW = s.mauchlyW;
  r.mauchlyP = s.mauchlyP;
  return r;
}

} // namespace depthcue::analysis

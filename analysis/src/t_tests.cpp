#include "depthcue/analysis/t_tests.hpp"

#include "boost_call.hpp"
#include "depthcue/analysis/distributions.hpp"
#include "depthcue/core/error.hpp"
#include "shifted_sums.hpp"

#include <boost/math/distributions/non_central_t.hpp>
#include <boost/math/special_functions/gamma.hpp>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <vector>

namespace depthcue::analysis {

namespace {

const char* kindName(TTestKind kind) {
  switch (kind) {
  case TTestKind::OneSample:
    return "one-sample t-test";
  case TTestKind::Paired:
    return "paired t-test";
  case TTestKind::Student:
    return "Student's t-test";
  case TTestKind::Welch:
    return "Welch's t-test";
  }
  return "t-test";
}

void checkValues(std::span<const double> x, TTestKind kind, const char* what) {
  if (x.size() < 2) {
    throw DomainError(fmt::format("{}: {} has {} value{}; it needs at least two", kindName(kind),
                                  what, x.size(), x.size() == 1 ? "" : "s"));
  }
  for (const double v : x) {
    if (!std::isfinite(v)) {
      throw DomainError(
          fmt::format("{}: {} holds a value that is not finite ({})", kindName(kind), what, v));
    }
  }
}

void checkConfidence(double confidence, TTestKind kind) {
  if (!(confidence > 0.0 && confidence < 1.0)) {
    throw DomainError(
        fmt::format("{}: confidence must be in (0, 1), got {}", kindName(kind), confidence));
  }
}

// Fills d, g and their intervals from d and the scale c with t = d c on df degrees.
void effectSizes(TTestResult& r, double d, double scale, double df, double confidence) {
  r.cohenD = d;
  const double t = d * scale;
  r.dCiLow = noncentralTLambda(t, df, 0.5 + confidence / 2.0) / scale;
  r.dCiHigh = noncentralTLambda(t, df, 0.5 - confidence / 2.0) / scale;
  if (!(df > 1.0)) {
    // J(1) = 0: one degree of freedom leaves Hedges' g undefined, not zero.
    r.hedgesG = r.gCiLow = r.gCiHigh = std::nan("");
    return;
  }
  const double j = hedgesJ(df);
  r.hedgesG = j * d;
  r.gCiLow = j * r.dCiLow;
  r.gCiHigh = j * r.dCiHigh;
}

// One-sample inference on `x` against mu; the shared core of the one-sample and paired tests.
TTestResult oneSample(std::span<const double> x, double mu, double confidence, TTestKind kind) {
  const detail::ShiftedMoments m = detail::shiftedMoments(x, x.front());
  const double n = static_cast<double>(m.n);
  const double sd = std::sqrt(m.ss / (n - 1.0));
  // R's rule: a standard error below 10 ulps of the mean is rounding, not variation.
  const double meanValue = x.front() + m.mean;
  if (sd == 0.0 ||
      sd / std::sqrt(n) < 10.0 * std::numeric_limits<double>::epsilon() * std::abs(meanValue)) {
    throw DomainError(fmt::format("{}: the values do not vary, so t is undefined", kindName(kind)));
  }
  TTestResult r;
  r.kind = kind;
  r.n1 = m.n;
  r.n2 = kind == TTestKind::Paired ? m.n : 0;
  // (x.front() - mu) + m.mean keeps the digits when mean and mu share a large offset.
  r.estimate = (x.front() - mu) + m.mean;
  const double se = sd / std::sqrt(n);
  r.df = n - 1.0;
  r.t = r.estimate / se;
  r.p = studentTTwoSidedP(r.t, r.df);
  const double q = studentTQuantile(0.5 + confidence / 2.0, r.df);
  r.ciLow = r.estimate - q * se;
  r.ciHigh = r.estimate + q * se;
  effectSizes(r, r.estimate / sd, std::sqrt(n), r.df, confidence);
  return r;
}

} // namespace

double hedgesJ(double df) {
  if (!(df > 1.0)) {
    throw DomainError(fmt::format("Hedges' correction: df must be > 1, got {}", df));
  }
  // Γ(df/2) / Γ((df−1)/2) through tgamma_delta_ratio, which stays finite for large df.
  return detail::boostCall(fmt::format("Hedges' correction at df = {}", df), [&] {
    return 1.0 / (boost::math::tgamma_delta_ratio(0.5 * (df - 1.0), 0.5) * std::sqrt(0.5 * df));
  });
}

double noncentralTLambda(double t, double df, double p) {
  const auto cdf = [&](double lambda) {
    return detail::boostCall(
        fmt::format("noncentral t: cdf at t = {} with df = {}, noncentrality {}", t, df, lambda),
        [&] {
          return boost::math::cdf(boost::math::non_central_t_distribution<double>(df, lambda), t);
        });
  };
  // cdf falls as λ grows; bracket the root around t, then bisect to the last bit.
  double step = 1.0 + std::abs(t);
  double lo = t - step, hi = t + step;
  for (int i = 0; i < 200 && cdf(lo) < p; ++i) {
    lo -= step;
    step *= 2.0;
  }
  step = 1.0 + std::abs(t);
  for (int i = 0; i < 200 && cdf(hi) > p; ++i) {
    hi += step;
    step *= 2.0;
  }
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) {
      break;
    }
    (cdf(mid) > p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

TTestResult oneSampleTTest(std::span<const double> x, double mu, double confidence) {
  checkConfidence(confidence, TTestKind::OneSample);
  checkValues(x, TTestKind::OneSample, "the sample");
  if (!std::isfinite(mu)) {
    throw DomainError(fmt::format("one-sample t-test: mu must be finite, got {}", mu));
  }
  return oneSample(x, mu, confidence, TTestKind::OneSample);
}

TTestResult pairedTTest(std::span<const double> a, std::span<const double> b, double confidence) {
  checkConfidence(confidence, TTestKind::Paired);
  if (a.size() != b.size()) {
    throw DomainError(fmt::format("paired t-test: {} values against {}; each needs its pair",
                                  a.size(), b.size()));
  }
  checkValues(a, TTestKind::Paired, "the first condition");
  checkValues(b, TTestKind::Paired, "the second condition");
  std::vector<double> differences;
  for (std::size_t i = 0; i < a.size(); ++i) {
    differences.push_back(a[i] - b[i]);
  }
  return oneSample(differences, 0.0, confidence, TTestKind::Paired);
}

TTestResult twoSampleTTest(std::span<const double> a, std::span<const double> b, bool welch,
                           double confidence) {
  const TTestKind kind = welch ? TTestKind::Welch : TTestKind::Student;
  checkConfidence(confidence, kind);
  checkValues(a, kind, "the first group");
  checkValues(b, kind, "the second group");
  const double shift = a.front();
  const detail::ShiftedMoments ma = detail::shiftedMoments(a, shift);
  const detail::ShiftedMoments mb = detail::shiftedMoments(b, shift);
  const double na = static_cast<double>(ma.n);
  const double nb = static_cast<double>(mb.n);
  const double pooledDf = na + nb - 2.0;
  const double pooledVar = (ma.ss + mb.ss) / pooledDf;
  // Zero, or rounding only (R: "data are essentially constant").
  const double scale = std::max(std::abs(shift + ma.mean), std::abs(shift + mb.mean));
  if (pooledVar == 0.0 || std::sqrt(pooledVar * (1.0 / na + 1.0 / nb)) <
                              10.0 * std::numeric_limits<double>::epsilon() * scale) {
    throw DomainError(
        fmt::format("{}: both groups have zero variance, so t is undefined", kindName(kind)));
  }
  TTestResult r;
  r.kind = kind;
  r.n1 = ma.n;
  r.n2 = mb.n;
  r.estimate = ma.mean - mb.mean;
  double se = 0.0;
  if (welch) {
    const double va = ma.ss / (na - 1.0) / na;
    const double vb = mb.ss / (nb - 1.0) / nb;
    se = std::sqrt(va + vb);
    r.df = (va + vb) * (va + vb) / (va * va / (na - 1.0) + vb * vb / (nb - 1.0));
  } else {
    se = std::sqrt(pooledVar * (1.0 / na + 1.0 / nb));
    r.df = pooledDf;
  }
  r.t = r.estimate / se;
  r.p = studentTTwoSidedP(r.t, r.df);
  const double q = studentTQuantile(0.5 + confidence / 2.0, r.df);
  r.ciLow = r.estimate - q * se;
  r.ciHigh = r.estimate + q * se;
  effectSizes(r, r.estimate / std::sqrt(pooledVar), std::sqrt(na * nb / (na + nb)), pooledDf,
              confidence);
  return r;
}

} // namespace depthcue::analysis

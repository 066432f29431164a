#include "depthcue/analysis/comparisons.hpp"

#include "depthcue/analysis/anova.hpp"
#include "depthcue/analysis/distributions.hpp"
#include "depthcue/core/error.hpp"
#include "shifted_sums.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <numeric>

namespace depthcue::analysis {

namespace {

constexpr PAdjust kAdjusts[] = {PAdjust::None, PAdjust::Bonferroni, PAdjust::Holm,
                                PAdjust::BenjaminiHochberg};
constexpr PairwiseMethod kMethods[] = {PairwiseMethod::Tukey, PairwiseMethod::GamesHowell,
                                       PairwiseMethod::PooledT, PairwiseMethod::WelchT};

void checkConfidence(double confidence, std::string_view what) {
  if (!(confidence > 0.0 && confidence < 1.0)) {
    throw DomainError(fmt::format("{}: confidence must be in (0, 1), got {}", what, confidence));
  }
}

// Group means and sums of squares about them in coordinates shifted by one shared value, so
// the differences of means of 1e12-offset data keep their digits.
std::vector<detail::ShiftedMoments> momentsOf(std::span<const Group> groups) {
  const double shift = groups.front().values.front();
  std::vector<detail::ShiftedMoments> moments;
  for (const Group& g : groups) {
    moments.push_back(detail::shiftedMoments(g.values, shift));
  }
  return moments;
}

double sampleVariance(const detail::ShiftedMoments& m) {
  return m.ss / static_cast<double>(m.n - 1);
}

} // namespace

std::optional<PAdjust> pAdjustNamed(std::string_view name) {
  for (const PAdjust a : kAdjusts) {
    if (pAdjustName(a) == name) {
      return a;
    }
  }
  return std::nullopt;
}

std::string_view pAdjustName(PAdjust method) {
  switch (method) {
  case PAdjust::None:
    return "none";
  case PAdjust::Bonferroni:
    return "bonferroni";
  case PAdjust::Holm:
    return "holm";
  case PAdjust::BenjaminiHochberg:
    return "bh";
  }
  return "none";
}

std::vector<double> adjustP(std::span<const double> p, PAdjust method) {
  for (const double x : p) {
    if (!(x >= 0.0 && x <= 1.0)) {
      throw DomainError(fmt::format("p-value adjustment: p must be in [0, 1], got {}", x));
    }
  }
  const std::size_t m = p.size();
  std::vector<double> adjusted(p.begin(), p.end());
  if (m == 0 || method == PAdjust::None) {
    return adjusted;
  }
  const double count = static_cast<double>(m);
  if (method == PAdjust::Bonferroni) {
    for (double& x : adjusted) {
      x = std::min(1.0, count * x);
    }
    return adjusted;
  }
  // Holm steps down from the smallest p, BH up from the largest; both keep the adjusted
  // values monotone in the raw ones (R's cummax / cummin). Ties keep their input order, as
  // R's order() does.
  std::vector<std::size_t> order(m);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return p[a] < p[b]; });
  if (method == PAdjust::Holm) {
    double running = 0.0;
    for (std::size_t r = 0; r < m; ++r) {
      running = std::max(running, std::min(1.0, (count - static_cast<double>(r)) * p[order[r]]));
      adjusted[order[r]] = running;
    }
    return adjusted;
  }
  double running = 1.0;
  for (std::size_t r = m; r-- > 0;) {
    running = std::min(running, count / static_cast<double>(r + 1) * p[order[r]]);
    adjusted[order[r]] = running;
  }
  return adjusted;
}

std::string_view pairwiseMethodName(PairwiseMethod method) {
  switch (method) {
  case PairwiseMethod::Tukey:
    return "tukey";
  case PairwiseMethod::GamesHowell:
    return "games-howell";
  case PairwiseMethod::PooledT:
    return "pooled-t";
  case PairwiseMethod::WelchT:
    return "welch-t";
  }
  return "tukey";
}

std::optional<PairwiseMethod> pairwiseMethodNamed(std::string_view name) {
  for (const PairwiseMethod m : kMethods) {
    if (pairwiseMethodName(m) == name) {
      return m;
    }
  }
  return std::nullopt;
}

PairwiseComparisons pairwiseComparisons(std::span<const Group> groups, PairwiseMethod method,
                                        PAdjust adjust, double confidence) {
  const std::string test = fmt::format("pairwise comparisons ({})", pairwiseMethodName(method));
  detail::checkGroups(groups, test);
  checkConfidence(confidence, test);
  PairwiseComparisons out;
  out.method = method;
  out.adjust = method == PairwiseMethod::PooledT || method == PairwiseMethod::WelchT
                   ? adjust
                   : PAdjust::None;
  out.confidence = confidence;
  const std::vector<detail::ShiftedMoments> moments = momentsOf(groups);
  const double k = static_cast<double>(groups.size());
  const bool pooled = method == PairwiseMethod::Tukey || method == PairwiseMethod::PooledT;

  double msWithin = 0.0, dfWithin = 0.0;
  if (pooled) {
    const OneWayAnova anova = oneWayAnova(groups);
    if (anova.dfWithin <= 0.0 || !(anova.msWithin > 0.0)) {
      throw DomainError(fmt::format("{}: the pooled variance is zero: every group's values are "
                                    "identical, so no difference has a standard error",
                                    test));
    }
    msWithin = anova.msWithin;
    dfWithin = anova.dfWithin;
  } else {
    for (std::size_t i = 0; i < groups.size(); ++i) {
      if (moments[i].n < 2) {
        throw DomainError(fmt::format("{}: {} has a single value; each group needs at least two "
                                      "for its own variance",
                                      test, detail::groupLabel(groups[i], i)));
      }
    }
  }
  if (method == PairwiseMethod::Tukey) {
    out.criticalQ = studentizedRangeQuantile(confidence, k, dfWithin);
  }

  std::vector<double> raw;
  for (std::size_t i = 0; i < groups.size(); ++i) {
    for (std::size_t j = i + 1; j < groups.size(); ++j) {
      const detail::ShiftedMoments& a = moments[i];
      const detail::ShiftedMoments& b = moments[j];
      const double na = static_cast<double>(a.n), nb = static_cast<double>(b.n);
      PairComparison c;
      c.first = i;
      c.second = j;
      c.difference = b.mean - a.mean;
      if (pooled) {
        c.se = std::sqrt(msWithin * (1.0 / na + 1.0 / nb));
        c.df = dfWithin;
      } else {
        const double va = sampleVariance(a) / na, vb = sampleVariance(b) / nb;
        if (!(va + vb > 0.0)) {
          // One constant group is fine (the df is then the other's n - 1); two are not.
          throw DomainError(fmt::format("{}: {} and {} both have no spread, so their difference "
                                        "has no standard error",
                                        test, detail::groupLabel(groups[i], i),
                                        detail::groupLabel(groups[j], j)));
        }
        c.se = std::sqrt(va + vb);
        c.df = (va + vb) * (va + vb) / (va * va / (na - 1.0) + vb * vb / (nb - 1.0));
      }
      if (method == PairwiseMethod::Tukey || method == PairwiseMethod::GamesHowell) {
        // The range statistic of a pair is its t times sqrt 2.
        c.statistic = std::abs(c.difference) / c.se * std::numbers::sqrt2;
        c.p = studentizedRangeUpperP(c.statistic, k, c.df);
        c.pAdjusted = c.p;
        const double q = method == PairwiseMethod::Tukey
                             ? *out.criticalQ
                             : studentizedRangeQuantile(confidence, k, c.df);
        const double half = q / std::numbers::sqrt2 * c.se;
        c.ciLow = c.difference - half;
        c.ciHigh = c.difference + half;
      } else {
        c.statistic = c.difference / c.se;
        c.p = studentTTwoSidedP(c.statistic, c.df);
        const double half = studentTQuantile(0.5 + confidence / 2.0, c.df) * c.se;
        c.ciLow = c.difference - half;
        c.ciHigh = c.difference + half;
      }
      raw.push_back(c.p);
      out.pairs.push_back(c);
    }
  }
  if (out.adjust != PAdjust::None) {
    const std::vector<double> adjusted = adjustP(raw, out.adjust);
    for (std::size_t i = 0; i < out.pairs.size(); ++i) {
      out.pairs[i].pAdjusted = adjusted[i];
    }
  } else if (method == PairwiseMethod::PooledT || method == PairwiseMethod::WelchT) {
    for (PairComparison& c : out.pairs) {
      c.pAdjusted = c.p;
    }
  }
  return out;
}

std::vector<MarginalMean> marginalMeans(std::span<const Group> groups, double confidence) {
  const std::string test = "estimated marginal means";
  checkConfidence(confidence, test);
  const OneWayAnova anova = oneWayAnova(groups);
  if (!(anova.msWithin > 0.0)) {
    throw DomainError(
        fmt::format("{}: the pooled variance is zero, so the means have no standard error", test));
  }
  const std::vector<detail::ShiftedMoments> moments = momentsOf(groups);
  const double shift = groups.front().values.front();
  const double t = studentTQuantile(0.5 + confidence / 2.0, anova.dfWithin);
  std::vector<MarginalMean> out;
  for (std::size_t i = 0; i < groups.size(); ++i) {
    MarginalMean m;
    m.name = groups[i].name;
    m.n = moments[i].n;
    m.mean = shift + moments[i].mean;
    m.se = std::sqrt(anova.msWithin / static_cast<double>(m.n));
    m.df = anova.dfWithin;
    m.ciLow = m.mean - t * m.se;
    m.ciHigh = m.mean + t * m.se;
    out.push_back(m);
  }
  return out;
}

} // namespace depthcue::analysis

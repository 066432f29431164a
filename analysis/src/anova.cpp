#include "depthcue/analysis/anova.hpp"

#include "depthcue/analysis/distributions.hpp"
#include "depthcue/core/error.hpp"
#include "shifted_sums.hpp"

#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <vector>

namespace depthcue::analysis {

OneWayAnova oneWayAnova(std::span<const Group> groups) {
  const std::string test = "one-way ANOVA";
  detail::checkGroups(groups, test);
  const detail::Decomposition d = detail::decompose(groups);
  detail::checkFiniteSums({d.ssBetween, d.ssWithin, d.ssBetween + d.ssWithin}, test);
  if (d.total == d.k) {
    throw DomainError(fmt::format("{}: every group has a single value, so there are no "
                                  "within-group degrees of freedom",
                                  test));
  }
  const double ssTotal = d.ssBetween + d.ssWithin;
  if (ssTotal == 0.0) {
    throw DomainError(
        fmt::format("{}: all {} values are identical, so F = 0/0 is undefined", test, d.total));
  }
  OneWayAnova a;
  a.dfBetween = static_cast<double>(d.k - 1);
  a.dfWithin = static_cast<double>(d.total - d.k);
  a.ssBetween = d.ssBetween;
  a.ssWithin = d.ssWithin;
  a.msBetween = a.ssBetween / a.dfBetween;
  a.msWithin = a.ssWithin / a.dfWithin;
  if (a.ssWithin == 0.0) {
    // Means differ but no value varies within its group: infinitely strong evidence.
    a.f = std::numeric_limits<double>::infinity();
    a.p = 0.0;
  } else {
    a.f = a.msBetween / a.msWithin;
    a.p = fUpperTailP(a.f, a.dfBetween, a.dfWithin);
  }
  a.r2 = a.ssBetween / ssTotal;
  a.eta2 = a.r2;
  a.omega2 = (a.ssBetween - a.dfBetween * a.msWithin) / (ssTotal + a.msWithin);
  a.residSd = std::sqrt(a.msWithin);
  return a;
}

WelchAnova welchAnova(std::span<const Group> groups) {
  const std::string test = "Welch's ANOVA";
  detail::checkGroups(groups, test);
  const double shift = groups.front().values.front();
  std::vector<double> weight;
  std::vector<detail::ShiftedMoments> moments;
  for (std::size_t i = 0; i < groups.size(); ++i) {
    const Group& g = groups[i];
    if (g.values.size() < 2) {
      throw DomainError(fmt::format("{}: {} has a single value; every group needs at least two "
                                    "to estimate its variance",
                                    test, detail::groupLabel(g, i)));
    }
    moments.push_back(detail::shiftedMoments(g.values, shift));
    detail::checkFiniteSums({moments.back().mean, moments.back().ss}, test);
    const double n = static_cast<double>(g.values.size());
    const double variance = moments.back().ss / (n - 1.0);
    if (variance == 0.0) {
      throw DomainError(fmt::format("{}: {} has zero variance, so its weight n/s^2 is infinite",
                                    test, detail::groupLabel(g, i)));
    }
    weight.push_back(n / variance);
  }
  const double k = static_cast<double>(groups.size());
  detail::CompensatedSum weightSum;
  detail::CompensatedSum weightedMean;
  for (std::size_t i = 0; i < weight.size(); ++i) {
    weightSum.add(weight[i]);
    weightedMean.add(weight[i] * moments[i].mean);
  }
  const double w = weightSum.value();
  const double mean = weightedMean.value() / w;
  detail::CompensatedSum spread;
  detail::CompensatedSum lambda;
  for (std::size_t i = 0; i < weight.size(); ++i) {
    const double diff = moments[i].mean - mean;
    spread.add(weight[i] * diff * diff);
    const double share = 1.0 - weight[i] / w;
    lambda.add(share * share / static_cast<double>(moments[i].n - 1));
  }
  detail::checkFiniteSums({w, mean, spread.value(), lambda.value()}, test);
  const double numerator = spread.value() / (k - 1.0);
  const double denominator = 1.0 + 2.0 * (k - 2.0) / (k * k - 1.0) * lambda.value();
  WelchAnova r;
  r.f = numerator / denominator;
  r.df1 = k - 1.0;
  r.df2 = (k * k - 1.0) / (3.0 * lambda.value());
  r.p = fUpperTailP(r.f, r.df1, r.df2);
  return r;
}

} // namespace depthcue::analysis

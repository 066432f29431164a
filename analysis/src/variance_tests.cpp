#include "depthcue/analysis/variance_tests.hpp"

#include "depthcue/analysis/descriptives.hpp"
#include "depthcue/analysis/distributions.hpp"
#include "depthcue/core/error.hpp"
#include "shifted_sums.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <vector>

namespace depthcue::analysis {

namespace {

enum class Centre { Mean, Median };

VarianceTest deviationAnova(std::span<const Group> groups, Centre centre, const std::string& test) {
  detail::checkGroups(groups, test);
  const double shift = groups.front().values.front();
  std::vector<Group> deviations;
  deviations.reserve(groups.size());
  std::size_t total = 0;
  for (const Group& g : groups) {
    std::vector<double> shifted;
    shifted.reserve(g.values.size());
    for (double x : g.values) {
      shifted.push_back(x - shift);
    }
    const double c =
        centre == Centre::Mean ? detail::shiftedMoments(shifted, 0.0).mean : *median(shifted);
    Group z{g.name, {}};
    z.values.reserve(shifted.size());
    for (double x : shifted) {
      z.values.push_back(std::abs(x - c));
    }
    // x - shift and |x - c| overflow for values near +-1e308.
    detail::checkFiniteSums(
        {c, z.values.empty() ? 0.0 : *std::max_element(z.values.begin(), z.values.end())}, test);
    total += z.values.size();
    deviations.push_back(std::move(z));
  }
  if (total == groups.size()) {
    throw DomainError(fmt::format("{}: every group has a single value, so there are no "
                                  "within-group degrees of freedom",
                                  test));
  }
  // With one or two values a group's absolute deviations from its centre are equal whatever
  // the values, so when no group has three the within-group spread is zero by construction:
  // F would be infinite (or 0/0) for any data, which says nothing about the variances.
  if (std::all_of(groups.begin(), groups.end(),
                  [](const Group& g) { return g.values.size() <= 2; })) {
    throw DomainError(fmt::format("{}: undefined when no group has more than two values (the "
                                  "absolute deviations from a group's {} are then equal by "
                                  "construction)",
                                  test, centre == Centre::Mean ? "mean" : "median"));
  }
  const detail::Decomposition d = detail::decompose(deviations);
  detail::checkFiniteSums({d.ssBetween, d.ssWithin, d.ssBetween + d.ssWithin}, test);
  if (d.ssBetween + d.ssWithin == 0.0) {
    throw DomainError(fmt::format("{}: every absolute deviation from the group {} is the same, "
                                  "so F = 0/0 is undefined",
                                  test, centre == Centre::Mean ? "mean" : "median"));
  }
  VarianceTest r;
  r.df1 = static_cast<double>(d.k - 1);
  r.df2 = static_cast<double>(d.total - d.k);
  if (d.ssWithin == 0.0) {
    r.f = std::numeric_limits<double>::infinity();
    r.p = 0.0;
  } else {
    r.f = (d.ssBetween / r.df1) / (d.ssWithin / r.df2);
    r.p = fUpperTailP(r.f, r.df1, r.df2);
  }
  return r;
}

} // namespace

VarianceTest leveneTest(std::span<const Group> groups) {
  return deviationAnova(groups, Centre::Mean, "Levene's test");
}

VarianceTest brownForsytheTest(std::span<const Group> groups) {
  return deviationAnova(groups, Centre::Median, "Brown-Forsythe test");
}

} // namespace depthcue::analysis

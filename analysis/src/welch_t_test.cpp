#include "depthcue/analysis/distributions.hpp"
#include "depthcue/analysis/tests.hpp"
#include "depthcue/core/error.hpp"
#include "shifted_sums.hpp"

#include <array>
#include <cmath>
#include <fmt/format.h>

namespace depthcue::analysis {

WelchTTest welchTTest(const Group& a, const Group& b, double confidence) {
  const std::string test = "Welch's t-test";
  if (!(confidence > 0.0 && confidence < 1.0)) {
    throw DomainError(fmt::format("{}: confidence must be in (0, 1), got {}", test, confidence));
  }
  const std::array<Group, 2> groups{a, b};
  detail::checkGroups(groups, test);
  for (std::size_t i = 0; i < 2; ++i) {
    if (groups[i].values.size() < 2) {
      throw DomainError(fmt::format("{}: {} has a single value; each group needs at least two "
                                    "to estimate its variance",
                                    test, detail::groupLabel(groups[i], i)));
    }
  }
  const double shift = a.values.front();
  const detail::ShiftedMoments ma = detail::shiftedMoments(a.values, shift);
  const detail::ShiftedMoments mb = detail::shiftedMoments(b.values, shift);
  const double na = static_cast<double>(ma.n);
  const double nb = static_cast<double>(mb.n);
  const double va = ma.ss / (na - 1.0) / na; // squared standard error of each mean
  const double vb = mb.ss / (nb - 1.0) / nb;
  if (va + vb == 0.0) {
    throw DomainError(fmt::format("{}: both groups have zero variance, so t is undefined", test));
  }
  WelchTTest r;
  r.meanDifference = ma.mean - mb.mean;
  const double se = std::sqrt(va + vb);
  r.t = r.meanDifference / se;
  r.df = (va + vb) * (va + vb) / (va * va / (na - 1.0) + vb * vb / (nb - 1.0));
  r.p = studentTTwoSidedP(r.t, r.df);
  const double q = studentTQuantile(0.5 + confidence / 2.0, r.df);
  r.ciLow = r.meanDifference - q * se;
  r.ciHigh = r.meanDifference + q * se;
  return r;
}

} // namespace depthcue::analysis

#include "depthcue/analysis/anova.hpp"

#include "boost_call.hpp"
#include "depthcue/core/error.hpp"

#include <boost/math/distributions/non_central_f.hpp>
#include <boost/math/tools/roots.hpp>
#include <cmath>
#include <fmt/format.h>

namespace depthcue::analysis {

namespace {

// The noncentrality at which P(F' <= f) = target, where that probability falls from its
// central value at 0 towards 0 as lambda grows; 0 when already at or below it at lambda 0.
double ncpWhereCdfIs(double target, double f, double df1, double df2, const std::string& what) {
  auto cdfAt = [&](double ncp) {
    return boost::math::cdf(boost::math::non_central_f_distribution<double>(df1, df2, ncp), f);
  };
  auto g = [&](double ncp) { return cdfAt(ncp) - target; };
  const double atZero = g(0.0);
  if (atZero <= 0.0) {
    return 0.0;
  }
  // The noncentrality that moves F' to f is of the order of f df1; search up from there.
  const double scale = std::max(1.0, f * df1);
  double low = 0.0, high = scale;
  double gHigh = g(high);
  while (gHigh > 0.0) {
    low = high;
    high *= 2.0;
    if (high > 1e6 * scale) {
      throw DomainError(
          fmt::format("{}: no noncentrality up to {} reaches the {} quantile", what, high, target));
    }
    gHigh = g(high);
  }
  std::uintmax_t iterations = 200;
  const auto bracket =
      boost::math::tools::toms748_solve(g, low, high, low == 0.0 ? atZero : g(low), gHigh,
                                        boost::math::tools::eps_tolerance<double>(48), iterations);
  return 0.5 * (bracket.first + bracket.second);
}

} // namespace

EtaSquaredInterval etaSquaredInterval(double f, double df1, double df2, double confidence) {
  const std::string what = fmt::format("eta^2 interval at F({}, {}) = {}", df1, df2, f);
  if (!std::isfinite(f) || f < 0.0) {
    throw DomainError(fmt::format("{}: F must be finite and >= 0", what));
  }
  if (!std::isfinite(df1) || df1 <= 0.0 || !std::isfinite(df2) || df2 <= 0.0) {
    throw DomainError(fmt::format("{}: the degrees of freedom must be finite and > 0", what));
  }
  if (!(confidence > 0.0 && confidence < 1.0)) {
    throw DomainError(fmt::format("{}: confidence must be in (0, 1), got {}", what, confidence));
  }
  EtaSquaredInterval out;
  out.confidence = confidence;
  const double tail = (1.0 - confidence) / 2.0;
  detail::boostCall(what, [&] {
    out.ncpLow = ncpWhereCdfIs(1.0 - tail, f, df1, df2, what);
    out.ncpHigh = ncpWhereCdfIs(tail, f, df1, df2, what);
    return 0;
  });
  const double n = df1 + df2 + 1.0;
  out.low = out.ncpLow / (out.ncpLow + n);
  out.high = out.ncpHigh / (out.ncpHigh + n);
  return out;
}

} // namespace depthcue::analysis

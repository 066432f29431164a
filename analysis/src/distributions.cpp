#include "depthcue/analysis/distributions.hpp"

#include "boost_call.hpp"
#include "depthcue/core/error.hpp"

#include <algorithm>
#include <boost/math/distributions/chi_squared.hpp>
#include <boost/math/distributions/fisher_f.hpp>
#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <fmt/format.h>
#include <limits>

namespace depthcue::analysis {

namespace {

void checkDf(double df, const char* what) {
  if (!std::isfinite(df) || df <= 0.0) {
    throw DomainError(fmt::format("{} must be a finite number > 0, got {}", what, df));
  }
}

} // namespace

double chiSquaredUpperP(double x, double df) {
  checkDf(df, "chi-squared distribution: df");
  if (std::isnan(x) || x < 0.0) {
    throw DomainError(fmt::format("chi-squared distribution: x must be >= 0, got {}", x));
  }
  if (std::isinf(x)) {
    return 0.0;
  }
  return detail::boostCall(
      fmt::format("chi-squared distribution: upper tail at {} with df {}", x, df), [&] {
        return boost::math::cdf(
            boost::math::complement(boost::math::chi_squared_distribution<double>(df), x));
      });
}

double fUpperTailP(double f, double df1, double df2) {
  checkDf(df1, "F distribution: df1");
  checkDf(df2, "F distribution: df2");
  if (std::isnan(f) || f < 0.0) {
    throw DomainError(fmt::format("F distribution: F must be >= 0, got {}", f));
  }
  if (std::isinf(f)) {
    return 0.0;
  }
  return detail::boostCall(
      fmt::format("F distribution: upper tail at F = {} with df ({}, {})", f, df1, df2), [&] {
        const boost::math::fisher_f_distribution<double> dist(df1, df2);
        return boost::math::cdf(boost::math::complement(dist, f));
      });
}

double studentTQuantile(double p, double df) {
  checkDf(df, "t distribution: df");
  if (!(p > 0.0 && p < 1.0)) {
    throw DomainError(fmt::format("t distribution: probability must be in (0, 1), got {}", p));
  }
  return detail::boostCall(fmt::format("t distribution: quantile at p = {} with df = {}", p, df),
                           [&] {
                             const boost::math::students_t_distribution<double> dist(df);
                             return boost::math::quantile(dist, p);
                           });
}

double studentTTwoSidedP(double t, double df) {
  checkDf(df, "t distribution: df");
  if (std::isnan(t)) {
    throw DomainError("t distribution: t is not a number");
  }
  if (std::isinf(t)) {
    return 0.0;
  }
  // Twice the upper tail of |t|, from the complement so small p keep their digits.
  return detail::boostCall(
      fmt::format("t distribution: two-sided p at t = {} with df = {}", t, df), [&] {
        const boost::math::students_t_distribution<double> dist(df);
        return std::min(1.0, 2.0 * boost::math::cdf(boost::math::complement(dist, std::abs(t))));
      });
}

} // namespace depthcue::analysis

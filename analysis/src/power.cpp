#include "depthcue/analysis/power.hpp"

#include "boost_call.hpp"
#include "depthcue/core/error.hpp"

#include <boost/math/distributions/fisher_f.hpp>
#include <boost/math/distributions/non_central_f.hpp>
#include <cmath>
#include <fmt/format.h>
#include <string>

namespace depthcue::analysis {

namespace {

constexpr std::size_t maxPerGroup = 10'000'000;

void checkCommon(double cohenF, double alpha, std::size_t groups) {
  if (!std::isfinite(cohenF) || cohenF < 0.0) {
    throw DomainError(
        fmt::format("ANOVA power: Cohen's f must be a finite number >= 0, got {}", cohenF));
  }
  if (!(alpha > 0.0 && alpha < 1.0)) {
    throw DomainError(fmt::format("ANOVA power: alpha must be in (0, 1), got {}", alpha));
  }
  if (groups < 2) {
    throw DomainError(fmt::format("ANOVA power: needs at least two groups, got {}", groups));
  }
}

double powerUnchecked(double cohenF, double alpha, std::size_t groups, std::size_t n) {
  const double k = static_cast<double>(groups);
  const double df1 = k - 1.0;
  const double df2 = k * (static_cast<double>(n) - 1.0);
  const double lambda = cohenF * cohenF * k * static_cast<double>(n);
  const std::string context =
      fmt::format("ANOVA power: f = {}, alpha = {}, {} groups of {}", cohenF, alpha, groups, n);
  const double critical = detail::boostCall(context, [&] {
    const boost::math::fisher_f_distribution<double> central(df1, df2);
    return boost::math::quantile(boost::math::complement(central, alpha));
  });
  if (lambda == 0.0) {
    return alpha; // no effect: the test rejects at its nominal rate
  }
  auto upperTail = [&](double noncentrality) {
    return detail::boostCall(context, [&] {
      const boost::math::non_central_f_distribution<double> shifted(df1, df2, noncentrality);
      return boost::math::cdf(boost::math::complement(shifted, critical));
    });
  };
  // Boost's series cannot sum a huge noncentrality (it fails to truncate lambda / 2 to an
  // integer beyond ~1e9). Power grows with lambda (the noncentral F is stochastically
  // increasing in it), so when it is already 1 in double precision at kLargeLambda it is 1
  // for every larger lambda too.
  constexpr double kLargeLambda = 1e8;
  if (lambda > kLargeLambda && upperTail(kLargeLambda) == 1.0) {
    return 1.0;
  }
  return upperTail(lambda);
}

} // namespace

double anovaPower(double cohenF, double alpha, std::size_t groups, std::size_t nPerGroup) {
  checkCommon(cohenF, alpha, groups);
  if (nPerGroup < 2) {
    throw DomainError(
        fmt::format("ANOVA power: needs at least two subjects per group, got {}", nPerGroup));
  }
  return powerUnchecked(cohenF, alpha, groups, nPerGroup);
}

std::size_t anovaSampleSize(double cohenF, double alpha, std::size_t groups, double wantedPower) {
  checkCommon(cohenF, alpha, groups);
  if (!(wantedPower > alpha && wantedPower < 1.0)) {
    throw DomainError(
        fmt::format("ANOVA sample size: wanted power must be between alpha ({}) and 1, got {}",
                    alpha, wantedPower));
  }
  if (cohenF == 0.0) {
    throw DomainError("ANOVA sample size: Cohen's f is 0, so no sample size reaches the power");
  }
  // Power grows with n: double until it is reached, then bisect to the smallest such n.
  std::size_t low = 1; // power(low) < wanted (n = 1 has no error df)
  std::size_t high = 2;
  while (powerUnchecked(cohenF, alpha, groups, high) < wantedPower) {
    low = high;
    high *= 2;
    if (high > maxPerGroup) {
      if (powerUnchecked(cohenF, alpha, groups, maxPerGroup) < wantedPower) {
        throw DomainError(fmt::format("ANOVA sample size: f = {} would need more than {} "
                                      "subjects per group",
                                      cohenF, maxPerGroup));
      }
      high = maxPerGroup;
      break;
    }
  }
  while (high - low > 1) {
    const std::size_t mid = low + (high - low) / 2;
    if (powerUnchecked(cohenF, alpha, groups, mid) >= wantedPower) {
      high = mid;
    } else {
      low = mid;
    }
  }
  return high;
}

double cohenFFromEta2(double eta2) {
  if (!(eta2 >= 0.0 && eta2 < 1.0)) {
    throw DomainError(fmt::format("Cohen's f: eta squared must be in [0, 1), got {}", eta2));
  }
  return std::sqrt(eta2 / (1.0 - eta2));
}

double eta2FromF(double f, double df1, double df2) {
  if (!std::isfinite(f) || f < 0.0) {
    throw DomainError(fmt::format("eta squared: F must be a finite number >= 0, got {}", f));
  }
  if (!std::isfinite(df1) || df1 <= 0.0 || !std::isfinite(df2) || df2 <= 0.0) {
    throw DomainError(
        fmt::format("eta squared: degrees of freedom must be > 0, got ({}, {})", df1, df2));
  }
  return f * df1 / (f * df1 + df2);
}

} // namespace depthcue::analysis

#include "boost_call.hpp"
#include "depthcue/analysis/tests.hpp"
#include "depthcue/core/error.hpp"

#include <algorithm>
#include <boost/math/distributions/binomial.hpp>
#include <boost/math/special_functions/beta.hpp>
#include <cmath>
#include <fmt/format.h>

namespace depthcue::analysis {

namespace {

using Binomial = boost::math::binomial_distribution<double>;

// P(X <= x); x may be -1 (empty sum).
double lowerTail(const Binomial& dist, double x) {
  return x < 0.0 ? 0.0 : boost::math::cdf(dist, x);
}

// P(X > x); x may be n (empty sum).
double upperTailAbove(const Binomial& dist, double x, double n) {
  return x >= n ? 0.0 : boost::math::cdf(boost::math::complement(dist, x));
}

double twoSidedP(std::size_t k, std::size_t n, double p0) {
  const Binomial dist(static_cast<double>(n), p0);
  auto pmf = [&](std::size_t i) { return boost::math::pdf(dist, static_cast<double>(i)); };
  const double limit = pmf(k) * (1.0 + 1e-7); // R's relErr: ties within rounding count
  const double expected = static_cast<double>(n) * p0;
  const double kd = static_cast<double>(k);
  const double nd = static_cast<double>(n);
  if (kd == expected) {
    return 1.0;
  }
  // The pmf rises up to its mode floor((n + 1) p0) and falls after it, so the outcomes on the
  // far side of the mean that are no more probable than the observed one form a tail, found
  // by bisection instead of a loop over up to n terms.
  const auto mode = std::min(n, static_cast<std::size_t>(std::floor((nd + 1.0) * p0)));
  if (kd < expected) {
    // Upper side: [ceil(mean), n]; count the pmf <= limit. Below the mode (at most a value or
    // two) count directly; from the mode on the pmf falls, so the rest is a suffix.
    const auto first = static_cast<std::size_t>(std::ceil(expected));
    std::size_t count = 0;
    std::size_t lo = std::max(first, mode);
    for (std::size_t i = first; i < lo; ++i) {
      count += pmf(i) <= limit ? 1 : 0;
    }
    std::size_t hi = n + 1; // smallest i in [lo, n + 1] with pmf(i) <= limit (n + 1: none)
    while (lo < hi) {
      const std::size_t mid = lo + (hi - lo) / 2;
      if (pmf(mid) <= limit) {
        hi = mid;
      } else {
        lo = mid + 1;
      }
    }
    count += n + 1 - hi;
    const double p =
        lowerTail(dist, kd) + upperTailAbove(dist, nd - static_cast<double>(count), nd);
    return std::min(1.0, p);
  }
  // Lower side: [0, floor(mean)], on which the pmf rises (floor(mean) <= mode): a prefix.
  const auto last = static_cast<std::size_t>(std::floor(expected));
  std::size_t lo = 0;        // count = smallest i in [0, last + 1] with pmf(i) > limit
  std::size_t hi = last + 1; // (last + 1: every value counts)
  while (lo < hi) {
    const std::size_t mid = lo + (hi - lo) / 2;
    if (pmf(mid) > limit) {
      hi = mid;
    } else {
      lo = mid + 1;
    }
  }
  const double count = static_cast<double>(lo);
  const double p = lowerTail(dist, count - 1.0) + upperTailAbove(dist, kd - 1.0, nd);
  return std::min(1.0, p);
}

} // namespace

BinomialTest binomialTest(std::size_t k, std::size_t n, double p0, Alternative alt,
                          double confidence) {
  const std::string test = "binomial test";
  if (n == 0) {
    throw DomainError(fmt::format("{}: needs at least one trial (n = 0)", test));
  }
  if (k > n) {
    throw DomainError(fmt::format("{}: successes ({}) cannot exceed trials ({})", test, k, n));
  }
  if (!(p0 > 0.0 && p0 < 1.0)) {
    throw DomainError(fmt::format("{}: p0 must be strictly between 0 and 1, got {}", test, p0));
  }
  if (!(confidence > 0.0 && confidence < 1.0)) {
    throw DomainError(fmt::format("{}: confidence must be in (0, 1), got {}", test, confidence));
  }
  BinomialTest r;
  r.k = k;
  r.n = n;
  r.p0 = p0;
  const double kd = static_cast<double>(k);
  const double nd = static_cast<double>(n);
  r.estimate = kd / nd;
  const Binomial dist(nd, p0);
  const double alpha = 1.0 - confidence;
  // Clopper-Pearson limits are beta quantiles: Beta(k, n - k + 1) below, Beta(k + 1, n - k) above.
  auto lowerLimit = [&](double tail) {
    return k == 0 ? 0.0 : boost::math::ibeta_inv(kd, nd - kd + 1.0, tail);
  };
  auto upperLimit = [&](double tail) {
    return k == n ? 1.0 : boost::math::ibeta_inv(kd + 1.0, nd - kd, 1.0 - tail);
  };
  detail::boostCall(fmt::format("{}: {} of {} against p0 = {}", test, k, n, p0), [&] {
    switch (alt) {
    case Alternative::TwoSided:
      r.p = twoSidedP(k, n, p0);
      r.ciLow = lowerLimit(alpha / 2.0);
      r.ciHigh = upperLimit(alpha / 2.0);
      break;
    case Alternative::Greater:
      r.p = k == 0 ? 1.0 : boost::math::cdf(boost::math::complement(dist, kd - 1.0));
      r.ciLow = lowerLimit(alpha);
      r.ciHigh = 1.0;
      break;
    case Alternative::Less:
      r.p = boost::math::cdf(dist, kd);
      r.ciLow = 0.0;
      r.ciHigh = upperLimit(alpha);
      break;
    }
  });
  return r;
}

} // namespace depthcue::analysis

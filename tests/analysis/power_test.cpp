#include "depthcue/analysis/power.hpp"
#include "depthcue/core/error.hpp"

#include <boost/math/special_functions/beta.hpp>
#include <catch2/catch.hpp>
#include <cmath>

using depthcue::DomainError;
using depthcue::analysis::anovaPower;
using depthcue::analysis::anovaSampleSize;
using depthcue::analysis::cohenFFromEta2;
using depthcue::analysis::eta2FromF;

namespace {

// P(F(d1, d2) > x) from the regularised incomplete beta.
double centralTail(double x, double d1, double d2) {
  return boost::math::ibetac(d1 / 2.0, d2 / 2.0, d1 * x / (d1 * x + d2));
}

// ANOVA power from the Poisson mixture of central incomplete betas that defines the
// non-central F, with the critical value found by bisection: independent of the library's
// non-central distribution code.
double powerBySeries(double f, double alpha, int k, int n) {
  const double d1 = k - 1.0;
  const double d2 = k * (n - 1.0);
  const double lambda = f * f * k * n;
  double lo = 0.0;
  double hi = 1e3;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (centralTail(mid, d1, d2) > alpha ? lo : hi) = mid;
  }
  const double critical = 0.5 * (lo + hi);
  const double y = d1 * critical / (d1 * critical + d2);
  double power = 0.0;
  for (int j = 0; j < 400; ++j) {
    const double weight =
        std::exp(-lambda / 2.0 + j * std::log(lambda / 2.0) - std::lgamma(j + 1.0));
    power += weight * boost::math::ibetac(d1 / 2.0 + j, d2 / 2.0, y);
  }
  return power;
}

} // namespace

TEST_CASE("pwr.anova.test's example: f = 0.25, k = 4, 80 % power needs 45 per group") {
  // R: pwr.anova.test(k = 4, f = 0.25, sig.level = 0.05, power = 0.8) gives n = 44.59.
  CHECK(anovaSampleSize(0.25, 0.05, 4, 0.8) == 45);
  CHECK(anovaPower(0.25, 0.05, 4, 44) < 0.8);
  CHECK(anovaPower(0.25, 0.05, 4, 45) >= 0.8);
}

TEST_CASE("ANOVA power matches the Poisson-mixture series of the non-central F") {
  CHECK(anovaPower(0.25, 0.05, 4, 45) == Approx(powerBySeries(0.25, 0.05, 4, 45)).epsilon(1e-8));
  CHECK(anovaPower(0.28, 0.05, 4, 20) == Approx(powerBySeries(0.28, 0.05, 4, 20)).epsilon(1e-8));
  CHECK(anovaPower(0.4, 0.01, 2, 10) == Approx(powerBySeries(0.4, 0.01, 2, 10)).epsilon(1e-8));
  CHECK(anovaPower(0.1, 0.05, 6, 300) == Approx(powerBySeries(0.1, 0.05, 6, 300)).epsilon(1e-8));
}

TEST_CASE("pwr's Cohen exercise: f = 0.28, k = 4, n = 20 has power 0.515") {
  // R: pwr.anova.test(f = 0.28, k = 4, n = 20, sig.level = 0.05) gives power = 0.5149793.
  CHECK(anovaPower(0.28, 0.05, 4, 20) == Approx(0.5149793).margin(5e-7));
}

TEST_CASE("with no effect the power equals alpha") {
  CHECK(anovaPower(0.0, 0.05, 3, 10) == 0.05);
}

TEST_CASE("the sample size is the smallest n whose power reaches the target") {
  for (double f : {0.1, 0.38233, 0.8}) {
    const auto n = anovaSampleSize(f, 0.05, 2, 0.8);
    CHECK(powerBySeries(f, 0.05, 2, static_cast<int>(n)) >= 0.8);
    if (n > 2) {
      CHECK(powerBySeries(f, 0.05, 2, static_cast<int>(n) - 1) < 0.8);
    }
  }
  // A huge effect is reached at the minimum of two per group.
  CHECK(anovaSampleSize(5.0, 0.05, 3, 0.8) == 2);
}

TEST_CASE("the seed study's time effect F(1, 17) = 2.485 needs 28 per group for 80 % power") {
  const double f = std::sqrt(2.485 / 17.0);
  CHECK(anovaSampleSize(f, 0.05, 2, 0.8) == 28);
  CHECK(powerBySeries(f, 0.05, 2, 27) < 0.8);
  CHECK(powerBySeries(f, 0.05, 2, 28) >= 0.8);
}

TEST_CASE("effect sizes from an observed F") {
  // The seed study's time effect, F(1, 17) = 2.485.
  const double eta2 = eta2FromF(2.485, 1, 17);
  CHECK(eta2 == Approx(2.485 / 19.485).epsilon(1e-15));
  // For a partial eta2 from F, f^2 = F df1 / df2.
  CHECK(cohenFFromEta2(eta2) == Approx(std::sqrt(2.485 / 17.0)).epsilon(1e-14));
  CHECK(cohenFFromEta2(0.0) == 0.0);
}

TEST_CASE("a huge noncentrality has power 1 instead of escaping as a Boost error") {
  // lambda = f^2 k n = 2e15, far beyond what Boost's series sums; power is 1 there, since it
  // already is (in double precision) at lambda = 2000 (f = 1, n = 1000).
  CHECK(anovaPower(1.0, 0.05, 2, 1000) == 1.0);
  CHECK(anovaPower(1e6, 0.05, 2, 1000) == 1.0);
  CHECK(anovaPower(1e4, 0.05, 3, 2) == 1.0);
}

TEST_CASE("power and sample size refuse impossible arguments") {
  CHECK_THROWS_MATCHES(
      anovaPower(-0.1, 0.05, 2, 10), DomainError,
      Catch::Message("ANOVA power: Cohen's f must be a finite number >= 0, got -0.1"));
  CHECK_THROWS_MATCHES(anovaPower(0.25, 1.0, 2, 10), DomainError,
                       Catch::Message("ANOVA power: alpha must be in (0, 1), got 1"));
  CHECK_THROWS_MATCHES(anovaPower(0.25, 0.05, 1, 10), DomainError,
                       Catch::Message("ANOVA power: needs at least two groups, got 1"));
  CHECK_THROWS_MATCHES(anovaPower(0.25, 0.05, 2, 1), DomainError,
                       Catch::Message("ANOVA power: needs at least two subjects per group, got 1"));
  CHECK_THROWS_MATCHES(
      anovaSampleSize(0.25, 0.05, 2, 0.01), DomainError,
      Catch::Message(
          "ANOVA sample size: wanted power must be between alpha (0.05) and 1, got 0.01"));
  CHECK_THROWS_MATCHES(
      anovaSampleSize(0.0, 0.05, 2, 0.8), DomainError,
      Catch::Message("ANOVA sample size: Cohen's f is 0, so no sample size reaches the power"));
  CHECK_THROWS_MATCHES(anovaSampleSize(1e-5, 0.05, 2, 0.99), DomainError,
                       Catch::Message("ANOVA sample size: f = 1e-05 would need more than "
                                      "10000000 subjects per group"));
  CHECK_THROWS_MATCHES(cohenFFromEta2(1.0), DomainError,
                       Catch::Message("Cohen's f: eta squared must be in [0, 1), got 1"));
  CHECK_THROWS_MATCHES(eta2FromF(-1.0, 1, 17), DomainError,
                       Catch::Message("eta squared: F must be a finite number >= 0, got -1"));
  CHECK_THROWS_MATCHES(eta2FromF(1.0, 0, 17), DomainError,
                       Catch::Message("eta squared: degrees of freedom must be > 0, got (0, 17)"));
}

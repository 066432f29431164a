#include "depthcue/analysis/tests.hpp"
#include "depthcue/core/error.hpp"

#include <catch2/catch.hpp>
#include <cmath>

using depthcue::DomainError;
using depthcue::analysis::Alternative;
using depthcue::analysis::binomialTest;

namespace {

// The binomial pmf from log-gamma, independent of the library.
double pmf(int i, int n, double p) {
  return std::exp(std::lgamma(n + 1.0) - std::lgamma(i + 1.0) - std::lgamma(n - i + 1.0) +
                  i * std::log(p) + (n - i) * std::log1p(-p));
}

// Two-sided p by its definition: the total probability of every outcome no more likely than
// the observed one (with R's relative tolerance).
double twoSidedByDefinition(int k, int n, double p) {
  const double observed = pmf(k, n, p);
  double sum = 0.0;
  for (int i = 0; i <= n; ++i) {
    if (pmf(i, n, p) <= observed * (1.0 + 1e-7)) {
      sum += pmf(i, n, p);
    }
  }
  return std::min(1.0, sum);
}

double upperSum(int k, int n, double p) {
  double s = 0.0;
  for (int i = k; i <= n; ++i) {
    s += pmf(i, n, p);
  }
  return s;
}

double lowerSum(int k, int n, double p) {
  double s = 0.0;
  for (int i = 0; i <= k; ++i) {
    s += pmf(i, n, p);
  }
  return s;
}

} // namespace

TEST_CASE("the binomial test reproduces R's binom.test on Mendel's peas") {
  // R: binom.test(c(682, 243), p = 3/4): p-value = 0.3825, 95 % CI 0.7076683 0.7654066.
  const auto b = binomialTest(682, 925, 0.75, Alternative::TwoSided);
  CHECK(b.p == Approx(0.3825).margin(5e-5));
  CHECK(b.p == Approx(twoSidedByDefinition(682, 925, 0.75)).epsilon(1e-9));
  CHECK(b.ciLow == Approx(0.7076683).margin(5e-8));
  CHECK(b.ciHigh == Approx(0.7654066).margin(5e-8));
  CHECK(b.estimate == Approx(682.0 / 925.0).epsilon(1e-15));
  CHECK(b.k == 682);
  CHECK(b.n == 925);
}

TEST_CASE("the binomial test against chance matches exact fractions") {
  // 9 of 10 at p0 = 1/2: P(X >= 9) = 11/1024, two-sided doubles it.
  CHECK(binomialTest(9, 10, 0.5, Alternative::TwoSided).p == Approx(22.0 / 1024.0).epsilon(1e-13));
  CHECK(binomialTest(9, 10, 0.5, Alternative::Greater).p == Approx(11.0 / 1024.0).epsilon(1e-13));
  CHECK(binomialTest(9, 10, 0.5, Alternative::Less).p == Approx(1023.0 / 1024.0).epsilon(1e-13));
  CHECK(binomialTest(5, 10, 0.5, Alternative::TwoSided).p == 1.0);
  CHECK(binomialTest(0, 10, 0.5, Alternative::Greater).p == 1.0);
}

TEST_CASE("the two-sided binomial p follows its definition for asymmetric p0") {
  for (int n : {1, 2, 7, 20, 51}) {
    for (double p0 : {0.3, 0.5, 0.55, 0.9}) {
      for (int k = 0; k <= n; ++k) {
        INFO("k = " << k << ", n = " << n << ", p0 = " << p0);
        CHECK(binomialTest(static_cast<std::size_t>(k), static_cast<std::size_t>(n), p0,
                           Alternative::TwoSided)
                  .p == Approx(twoSidedByDefinition(k, n, p0)).epsilon(1e-10));
      }
    }
  }
  // The cylinder experiment: 17 of 20 against chance.
  CHECK(binomialTest(17, 20, 0.5, Alternative::TwoSided).p ==
        Approx(twoSidedByDefinition(17, 20, 0.5)).epsilon(1e-12));
  CHECK(binomialTest(17, 20, 0.5, Alternative::Greater).p ==
        Approx(upperSum(17, 20, 0.5)).epsilon(1e-12));
}

TEST_CASE("the two-sided binomial p of a billion trials is computed without a long loop") {
  // 500,010,000 of 1e9 at 1/2: z = 0.632, so p is near the normal value 0.527; by symmetry it
  // is exactly twice the upper tail.
  const auto b = binomialTest(500'010'000, 1'000'000'000, 0.5, Alternative::TwoSided);
  const auto g = binomialTest(500'010'000, 1'000'000'000, 0.5, Alternative::Greater);
  CHECK(b.p == Approx(2.0 * g.p).epsilon(1e-9));
  CHECK(b.p == Approx(std::erfc(10'000.0 / std::sqrt(2.5e8) / std::sqrt(2.0))).epsilon(1e-3));
}

TEST_CASE("Clopper-Pearson limits put exactly alpha/2 in each binomial tail") {
  const auto b = binomialTest(7, 20, 0.5, Alternative::TwoSided);
  CHECK(upperSum(7, 20, b.ciLow) == Approx(0.025).epsilon(1e-10));
  CHECK(lowerSum(7, 20, b.ciHigh) == Approx(0.025).epsilon(1e-10));
  const auto g = binomialTest(7, 20, 0.5, Alternative::Greater, 0.9);
  CHECK(upperSum(7, 20, g.ciLow) == Approx(0.1).epsilon(1e-10));
  CHECK(g.ciHigh == 1.0);
  const auto l = binomialTest(7, 20, 0.5, Alternative::Less, 0.9);
  CHECK(lowerSum(7, 20, l.ciHigh) == Approx(0.1).epsilon(1e-10));
  CHECK(l.ciLow == 0.0);
}

TEST_CASE("Clopper-Pearson limits at 0 and n successes have closed forms") {
  const auto none = binomialTest(0, 5, 0.5, Alternative::TwoSided);
  CHECK(none.ciLow == 0.0);
  CHECK(none.ciHigh == Approx(1.0 - std::pow(0.025, 1.0 / 5.0)).epsilon(1e-12));
  const auto all = binomialTest(5, 5, 0.5, Alternative::TwoSided);
  CHECK(all.ciHigh == 1.0);
  CHECK(all.ciLow == Approx(std::pow(0.025, 1.0 / 5.0)).epsilon(1e-12));
}

TEST_CASE("the binomial test refuses impossible arguments") {
  CHECK_THROWS_MATCHES(binomialTest(0, 0, 0.5, Alternative::TwoSided), DomainError,
                       Catch::Message("binomial test: needs at least one trial (n = 0)"));
  CHECK_THROWS_MATCHES(binomialTest(11, 10, 0.5, Alternative::TwoSided), DomainError,
                       Catch::Message("binomial test: successes (11) cannot exceed trials (10)"));
  CHECK_THROWS_MATCHES(binomialTest(3, 10, 1.0, Alternative::TwoSided), DomainError,
                       Catch::Message("binomial test: p0 must be strictly between 0 and 1, got 1"));
  CHECK_THROWS_MATCHES(binomialTest(3, 10, 0.5, Alternative::TwoSided, 1.5), DomainError,
                       Catch::Message("binomial test: confidence must be in (0, 1), got 1.5"));
}

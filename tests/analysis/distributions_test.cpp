#include "depthcue/analysis/distributions.hpp"
#include "depthcue/core/error.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <numbers>

using depthcue::DomainError;
using depthcue::analysis::fUpperTailP;
using depthcue::analysis::studentTQuantile;
using depthcue::analysis::studentTTwoSidedP;

namespace {

// P(|T| > t) for Student's t by Simpson integration of the density over [0, t]: a method
// independent of the library's incomplete-beta route.
double tTwoSidedBySimpson(double t, double df) {
  const double c = std::exp(std::lgamma((df + 1.0) / 2.0) - std::lgamma(df / 2.0)) /
                   std::sqrt(df * std::numbers::pi);
  auto density = [&](double x) { return c * std::pow(1.0 + x * x / df, -(df + 1.0) / 2.0); };
  const int intervals = 4000;
  const double h = t / intervals;
  double sum = density(0.0) + density(t);
  for (int i = 1; i < intervals; ++i) {
    sum += density(i * h) * (i % 2 == 1 ? 4.0 : 2.0);
  }
  return 1.0 - 2.0 * sum * h / 3.0;
}

} // namespace

TEST_CASE("a t quantile that overflows is a DomainError naming the computation") {
  CHECK_THROWS_AS(studentTQuantile(0.975, 1e-300), DomainError);
  CHECK_THROWS_WITH(studentTQuantile(0.975, 1e-300),
                    Catch::StartsWith("t distribution: quantile at p = 0.975 with df = 1e-300: "
                                      "cannot be computed (overflow: "));
}

TEST_CASE("the seed study's F values give its reported p-values") {
  CHECK(fUpperTailP(0.0451025, 1, 29) == Approx(0.83330).margin(5e-6));
  CHECK(fUpperTailP(1.73418, 1, 29) == Approx(0.19819).margin(5e-6));
  CHECK(fUpperTailP(2.48479, 1, 17) == Approx(0.13338).margin(5e-6));
}

TEST_CASE("F(1, df) upper tail equals the two-sided t tail found by integration") {
  CHECK(fUpperTailP(0.0451025, 1, 29) ==
        Approx(tTwoSidedBySimpson(std::sqrt(0.0451025), 29)).epsilon(1e-10));
  CHECK(fUpperTailP(1.73418, 1, 29) ==
        Approx(tTwoSidedBySimpson(std::sqrt(1.73418), 29)).epsilon(1e-10));
  CHECK(fUpperTailP(2.48479, 1, 17) ==
        Approx(tTwoSidedBySimpson(std::sqrt(2.48479), 17)).epsilon(1e-10));
  CHECK(fUpperTailP(4.0, 1, 7.5) == Approx(tTwoSidedBySimpson(2.0, 7.5)).epsilon(1e-10));
}

TEST_CASE("F upper tail matches the closed forms for df1 = 2 and df2 = 2, non-integer df too") {
  // df1 = 2: P(F > x) = (1 + 2x/df2)^(-df2/2).
  CHECK(fUpperTailP(3.0, 2, 7.5) == Approx(std::pow(1.0 + 6.0 / 7.5, -3.75)).epsilon(1e-13));
  CHECK(fUpperTailP(0.25, 2, 40) == Approx(std::pow(1.0 + 0.5 / 40, -20.0)).epsilon(1e-13));
  // df2 = 2: P(F > x) = 1 - y^(df1/2), y = df1 x / (df1 x + 2).
  const double y = 3.3 * 1.7 / (3.3 * 1.7 + 2.0);
  CHECK(fUpperTailP(1.7, 3.3, 2) == Approx(1.0 - std::pow(y, 1.65)).epsilon(1e-13));
}

TEST_CASE("tiny F upper-tail probabilities keep their significant digits") {
  // (1 + 2e5)^-5 = 3.1249...e-27: a 1 - cdf formula would return 0.
  const double expected = std::pow(1.0 + 2.0e5, -5.0);
  CHECK(fUpperTailP(1e6, 2, 10) == Approx(expected).epsilon(1e-12));
  CHECK(fUpperTailP(1e6, 2, 10) > 0.0);
}

TEST_CASE("F upper tail at the edges: 0 gives 1, infinity gives 0") {
  CHECK(fUpperTailP(0.0, 3, 12) == 1.0);
  CHECK(fUpperTailP(std::numeric_limits<double>::infinity(), 3, 12) == 0.0);
}

TEST_CASE("F upper tail refuses impossible arguments") {
  CHECK_THROWS_MATCHES(fUpperTailP(-1.0, 1, 2), DomainError,
                       Catch::Message("F distribution: F must be >= 0, got -1"));
  CHECK_THROWS_MATCHES(fUpperTailP(std::nan(""), 1, 2), DomainError,
                       Catch::Message("F distribution: F must be >= 0, got nan"));
  CHECK_THROWS_MATCHES(fUpperTailP(1.0, 0, 2), DomainError,
                       Catch::Message("F distribution: df1 must be a finite number > 0, got 0"));
  CHECK_THROWS_MATCHES(fUpperTailP(1.0, 1, -3), DomainError,
                       Catch::Message("F distribution: df2 must be a finite number > 0, got -3"));
}

TEST_CASE("Student's t quantiles match the closed forms for df = 1 and df = 2") {
  // df = 1 is Cauchy: tan(pi (p - 1/2)).
  CHECK(studentTQuantile(0.975, 1) == Approx(std::tan(std::numbers::pi * 0.475)).epsilon(1e-13));
  // df = 2: (2p - 1) / sqrt(2 p (1 - p)).
  CHECK(studentTQuantile(0.975, 2) == Approx(0.95 / std::sqrt(2 * 0.975 * 0.025)).epsilon(1e-13));
  CHECK(studentTQuantile(0.1, 2) == Approx(-0.8 / std::sqrt(2 * 0.1 * 0.9)).epsilon(1e-13));
  // Printed tables: t(0.975, 7) = 2.365, t(0.975, 30) = 2.042.
  CHECK(studentTQuantile(0.975, 7) == Approx(2.365).margin(5e-4));
  CHECK(studentTQuantile(0.975, 30) == Approx(2.042).margin(5e-4));
}

TEST_CASE("two-sided t p-values match integration and the edges") {
  CHECK(studentTTwoSidedP(-1.3, 9) == Approx(tTwoSidedBySimpson(1.3, 9)).epsilon(1e-10));
  CHECK(studentTTwoSidedP(0.0, 9) == 1.0);
  CHECK(studentTTwoSidedP(std::numeric_limits<double>::infinity(), 9) == 0.0);
  CHECK_THROWS_MATCHES(studentTQuantile(1.0, 3), DomainError,
                       Catch::Message("t distribution: probability must be in (0, 1), got 1"));
  CHECK_THROWS_MATCHES(studentTQuantile(0.5, 0), DomainError,
                       Catch::Message("t distribution: df must be a finite number > 0, got 0"));
  CHECK_THROWS_MATCHES(studentTTwoSidedP(std::nan(""), 3), DomainError,
                       Catch::Message("t distribution: t is not a number"));
}

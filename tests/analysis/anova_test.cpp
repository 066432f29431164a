#include "depthcue/analysis/anova.hpp"
#include "depthcue/analysis/variance_tests.hpp"
#include "depthcue/core/error.hpp"
#include "exact_anova.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <fmt/format.h>
#include <functional>
#include <limits>
#include <vector>

using depthcue::DomainError;
using depthcue::analysis::brownForsytheTest;
using depthcue::analysis::Group;
using depthcue::analysis::leveneTest;
using depthcue::analysis::oneWayAnova;
using depthcue::analysis::welchAnova;

namespace {

double relativeError(double actual, long double expected) {
  return static_cast<double>(std::abs((static_cast<long double>(actual) - expected) / expected));
}

// Upper tail of F(2, df2) in closed form: (1 + 2x/df2)^(-df2/2).
double fTailDf1Two(double x, double df2) {
  return std::pow(1.0 + 2.0 * x / df2, -df2 / 2.0);
}

} // namespace

TEST_CASE("one-way ANOVA of three equal groups matches the hand computation") {
  const std::vector<Group> groups{{"a", {1, 2, 3}}, {"b", {4, 5, 6}}, {"c", {7, 8, 9}}};
  const auto a = oneWayAnova(groups);
  // Means 2, 5, 8 around 5: SSb = 3 (9 + 0 + 9) = 54; SSw = 3 * 2 = 6.
  CHECK(a.dfBetween == 2.0);
  CHECK(a.dfWithin == 6.0);
  CHECK(a.ssBetween == Approx(54.0).epsilon(1e-14));
  CHECK(a.ssWithin == Approx(6.0).epsilon(1e-14));
  CHECK(a.msBetween == Approx(27.0).epsilon(1e-14));
  CHECK(a.msWithin == Approx(1.0).epsilon(1e-14));
  CHECK(a.f == Approx(27.0).epsilon(1e-14));
  // F(2, 6) tail: (1 + 2 * 27 / 6)^-3 = 10^-3.
  CHECK(a.p == Approx(1e-3).epsilon(1e-12));
  CHECK(a.r2 == Approx(0.9).epsilon(1e-14));
  CHECK(a.eta2 == Approx(0.9).epsilon(1e-14));
  CHECK(a.omega2 == Approx(52.0 / 61.0).epsilon(1e-14));
  CHECK(a.residSd == Approx(1.0).epsilon(1e-14));
}

TEST_CASE("one-way ANOVA of unequal group sizes matches the hand computation") {
  const std::vector<Group> groups{{"a", {1, 2, 3, 4}}, {"b", {2, 4}}, {"c", {6, 7, 8}}};
  const auto a = oneWayAnova(groups);
  // Grand mean 37/9; SSb = 4 (14.5/9)^2 + 2 (10/9)^2 + 3 (26/9)^2 = 341/9; SSw = 5 + 2 + 2.
  CHECK(a.ssBetween == Approx(341.0 / 9.0).epsilon(1e-14));
  CHECK(a.ssWithin == Approx(9.0).epsilon(1e-14));
  CHECK(a.f == Approx((341.0 / 18.0) / 1.5).epsilon(1e-14));
  CHECK(a.p == Approx(std::pow(422.0 / 81.0, -3.0)).epsilon(1e-12));
  CHECK(a.r2 == Approx((341.0 / 9.0) / (341.0 / 9.0 + 9.0)).epsilon(1e-14));
  CHECK(a.omega2 == Approx((341.0 / 9.0 - 2.0 * 1.5) / (341.0 / 9.0 + 9.0 + 1.5)).epsilon(1e-14));
  CHECK(a.residSd == Approx(std::sqrt(1.5)).epsilon(1e-14));
}

TEST_CASE("one-way ANOVA keeps ten digits when every value shares an offset of 1e12") {
  // Values 1e12 + a/8: exact binary fractions, so the exact ANOVA is computable in integers.
  const std::int64_t scale = 8;
  const std::int64_t offset = 1'000'000'000'000LL * scale;
  const std::vector<std::vector<std::int64_t>> deviations{
      {3, -5, 12, 7}, {1, 9, -2, 4, 15}, {-11, 0, 6}, {20, 13, 17, 9, 22, 10}};
  std::vector<std::vector<std::int64_t>> units;
  std::vector<Group> groups;
  for (const auto& d : deviations) {
    units.emplace_back();
    Group g{fmt::format("g{}", groups.size()), {}};
    for (std::int64_t a : d) {
      units.back().push_back(offset + a);
      g.values.push_back(static_cast<double>(offset + a) / static_cast<double>(scale));
    }
    groups.push_back(std::move(g));
  }
  // The doubles hold the intended values exactly.
  REQUIRE(groups[0].values[0] - 1e12 == 3.0 / 8.0);
  const auto exact = depthcue::test::exactAnova(units, scale);
  const auto a = oneWayAnova(groups);
  CHECK(relativeError(a.ssBetween, exact.ssBetween) < 1e-10);
  CHECK(relativeError(a.ssWithin, exact.ssWithin) < 1e-10);
  const long double exactF = (exact.ssBetween / 3.0L) / (exact.ssWithin / 14.0L);
  CHECK(relativeError(a.f, exactF) < 1e-10);
  CHECK(relativeError(a.r2, exact.ssBetween / (exact.ssBetween + exact.ssWithin)) < 1e-10);
  // p of F(3, 14) at the exact F, from the finite series of the incomplete beta for an
  // integer first parameter: P(F > f) = I_x(7, 3/2), x = 14 / (14 + 3 f), and
  // I_x(a, b) = 1 - (1 - x)^b sum_{j < a} [Gamma(b + j) / (Gamma(b) j!)] x^j.
  const long double x = 14.0L / (14.0L + 3.0L * exactF);
  long double term = 1.0L;
  long double series = 0.0L;
  for (int j = 0; j < 7; ++j) {
    series += term;
    term *= (1.5L + j) / (j + 1) * x;
  }
  const long double exactP = 1.0L - std::pow(1.0L - x, 1.5L) * series;
  CHECK(relativeError(a.p, exactP) < 1e-9);
}

// Every sums-of-squares statistic (the two ANOVAs here, the two variance tests of
// variance_tests.hpp) says so when finite values overflow, instead of "F must be >= 0, got
// -nan".
TEST_CASE("ANOVAs and variance tests of values near the double range refuse with a clear "
          "message") {
  const std::vector<Group> huge{{"a", {1e308, -1e308}}, {"b", {1e308, 1e308, -1e308}}};
  const std::vector<std::pair<std::string, std::function<void(const std::vector<Group>&)>>>
      statistics{{"one-way ANOVA", [](const auto& g) { oneWayAnova(g); }},
                 {"Welch's ANOVA", [](const auto& g) { welchAnova(g); }},
                 {"Levene's test", [](const auto& g) { leveneTest(g); }},
                 {"Brown-Forsythe test", [](const auto& g) { brownForsytheTest(g); }}};
  for (const auto& [name, run] : statistics) {
    CHECK_THROWS_MATCHES(run(huge), DomainError,
                         Catch::Message(name + ": the sums of squares overflow the range of "
                                               "double (values too large or too far apart, e.g. "
                                               "near +-1e308); rescale the data"));
  }
}

TEST_CASE("the exact-arithmetic helper agrees with a hand-computed ANOVA") {
  // Same data as the unequal-size hand example, scaled by 4.
  const auto exact = depthcue::test::exactAnova({{4, 8, 12, 16}, {8, 16}, {24, 28, 32}}, 4);
  CHECK(static_cast<double>(exact.ssBetween) == Approx(341.0 / 9.0).epsilon(1e-15));
  CHECK(static_cast<double>(exact.ssWithin) == Approx(9.0).epsilon(1e-15));
}

TEST_CASE("one-way ANOVA with a 1e12 offset equals the unshifted hand result") {
  const double offset = 1e12;
  const std::vector<Group> groups{{"a", {offset + 1, offset + 2, offset + 3}},
                                  {"b", {offset + 4, offset + 5, offset + 6}},
                                  {"c", {offset + 7, offset + 8, offset + 9}}};
  const auto a = oneWayAnova(groups);
  CHECK(a.f == Approx(27.0).epsilon(1e-12));
  CHECK(a.p == Approx(1e-3).epsilon(1e-10));
}

TEST_CASE("one-way ANOVA accepts a group of a single value") {
  const std::vector<Group> groups{{"single", {5}}, {"three", {1, 2, 3}}};
  const auto a = oneWayAnova(groups);
  // Grand mean 11/4: SSb = (9/4)^2 + 3 (3/4)^2 = 6.75, SSw = 2, df (1, 2).
  CHECK(a.ssBetween == Approx(6.75).epsilon(1e-14));
  CHECK(a.ssWithin == Approx(2.0).epsilon(1e-14));
  CHECK(a.f == Approx(6.75).epsilon(1e-14));
  // F(df1, 2) tail is 1 - y^(df1/2) with y = df1 F / (df1 F + 2).
  CHECK(a.p == Approx(1.0 - std::sqrt(6.75 / 8.75)).epsilon(1e-12));
}

TEST_CASE("zero within-group variance gives F = infinity and p = 0") {
  const std::vector<Group> groups{{"a", {1, 1, 1}}, {"b", {2, 2}}};
  const auto a = oneWayAnova(groups);
  CHECK(std::isinf(a.f));
  CHECK(a.f > 0);
  CHECK(a.p == 0.0);
  CHECK(a.r2 == 1.0);
  CHECK(a.residSd == 0.0);
  CHECK(a.omega2 == 1.0);
}

TEST_CASE("identical group means give F = 0 and p = 1") {
  const std::vector<Group> groups{{"a", {1, 2, 3}}, {"b", {0, 2, 4}}, {"c", {2}}};
  const auto a = oneWayAnova(groups);
  CHECK(a.f == 0.0);
  CHECK(a.p == 1.0);
  CHECK(a.eta2 == 0.0);
}

TEST_CASE("one-way ANOVA refuses degenerate input with a clear message") {
  const std::vector<Group> one{{"a", {1, 2}}};
  CHECK_THROWS_MATCHES(oneWayAnova(one), DomainError,
                       Catch::Message("one-way ANOVA: needs at least two groups, got 1"));
  const std::vector<Group> none;
  CHECK_THROWS_MATCHES(oneWayAnova(none), DomainError,
                       Catch::Message("one-way ANOVA: needs at least two groups, got 0"));
  const std::vector<Group> empty{{"a", {1, 2}}, {"light field", {}}};
  CHECK_THROWS_MATCHES(oneWayAnova(empty), DomainError,
                       Catch::Message("one-way ANOVA: group 'light field' has no values"));
  const std::vector<Group> unnamed{{"", {1, 2}}, {"", {}}};
  CHECK_THROWS_MATCHES(oneWayAnova(unnamed), DomainError,
                       Catch::Message("one-way ANOVA: group 2 has no values"));
  const std::vector<Group> singles{{"a", {1}}, {"b", {2}}};
  CHECK_THROWS_MATCHES(oneWayAnova(singles), DomainError,
                       Catch::Message("one-way ANOVA: every group has a single value, so there "
                                      "are no within-group degrees of freedom"));
  const std::vector<Group> same{{"a", {3, 3}}, {"b", {3, 3, 3}}};
  CHECK_THROWS_MATCHES(
      oneWayAnova(same), DomainError,
      Catch::Message("one-way ANOVA: all 5 values are identical, so F = 0/0 is undefined"));
  const std::vector<Group> infinite{{"a", {1, std::numeric_limits<double>::infinity()}},
                                    {"b", {1, 2}}};
  CHECK_THROWS_MATCHES(oneWayAnova(infinite), DomainError,
                       Catch::Message("one-way ANOVA: group 'a' has a non-finite value (inf)"));
}

TEST_CASE("Welch's ANOVA of three groups matches the hand computation") {
  // Variances 1, 4, 2.5 -> weights 3, 3/4, 2 (sum 23/4); weighted mean 4.
  const std::vector<Group> groups{{"a", {1, 2, 3}}, {"b", {2, 4, 6}}, {"c", {5, 6, 7, 8, 9}}};
  const auto w = welchAnova(groups);
  // A = (3 * 4 + 0.75 * 0 + 2 * 9) / 2 = 15;
  // L = sum (1 - w/W)^2 / (n - 1) = ((11/23)^2 / 2 + (20/23)^2 / 2 + (15/23)^2 / 4) = 316.75/529.
  const double lambda = 316.75 / 529.0;
  const double expectedF = 15.0 / (1.0 + 2.0 * 1.0 / 8.0 * lambda);
  const double expectedDf2 = 8.0 / (3.0 * lambda);
  CHECK(w.f == Approx(expectedF).epsilon(1e-13));
  CHECK(w.df1 == 2.0);
  CHECK(w.df2 == Approx(expectedDf2).epsilon(1e-13));
  CHECK(w.p == Approx(fTailDf1Two(expectedF, expectedDf2)).epsilon(1e-11));
}

TEST_CASE("Welch's ANOVA of two groups is the square of Welch's t-test (R's sleep data)") {
  // R: t.test(extra ~ group, data = sleep) gives t = -1.8608, df = 17.776, p = 0.07939.
  const std::vector<Group> sleep{{"1", {0.7, -1.6, -0.2, -1.2, -0.1, 3.4, 3.7, 0.8, 0.0, 2.0}},
                                 {"2", {1.9, 0.8, 1.1, 0.1, -0.1, 4.4, 5.5, 1.6, 4.6, 3.4}}};
  const auto w = welchAnova(sleep);
  CHECK(w.f == Approx(1.8608 * 1.8608).epsilon(1e-4));
  CHECK(w.df1 == 1.0);
  CHECK(w.df2 == Approx(17.776).margin(5e-4));
  CHECK(w.p == Approx(0.07939).margin(5e-6));
}

TEST_CASE("Welch's ANOVA keeps its digits under a 1e12 offset") {
  const double offset = 1e12;
  const std::vector<Group> groups{
      {"a", {offset + 1, offset + 2, offset + 3}},
      {"b", {offset + 2, offset + 4, offset + 6}},
      {"c", {offset + 5, offset + 6, offset + 7, offset + 8, offset + 9}}};
  const auto w = welchAnova(groups);
  const double lambda = 316.75 / 529.0;
  CHECK(w.f == Approx(15.0 / (1.0 + lambda / 4.0)).epsilon(1e-10));
  CHECK(w.df2 == Approx(8.0 / (3.0 * lambda)).epsilon(1e-10));
}

TEST_CASE("Welch's ANOVA refuses groups of one value and groups without variance") {
  const std::vector<Group> single{{"a", {1, 2, 3}}, {"b", {4}}};
  CHECK_THROWS_MATCHES(welchAnova(single), DomainError,
                       Catch::Message("Welch's ANOVA: group 'b' has a single value; every group "
                                      "needs at least two to estimate its variance"));
  const std::vector<Group> flat{{"a", {1, 2, 3}}, {"b", {4, 4}}};
  CHECK_THROWS_MATCHES(
      welchAnova(flat), DomainError,
      Catch::Message(
          "Welch's ANOVA: group 'b' has zero variance, so its weight n/s^2 is infinite"));
  const std::vector<Group> one{{"a", {1, 2, 3}}};
  CHECK_THROWS_MATCHES(welchAnova(one), DomainError,
                       Catch::Message("Welch's ANOVA: needs at least two groups, got 1"));
  const std::vector<Group> empty{{"a", {1, 2, 3}}, {"b", {}}};
  CHECK_THROWS_MATCHES(welchAnova(empty), DomainError,
                       Catch::Message("Welch's ANOVA: group 'b' has no values"));
}

#include "depthcue/analysis/variance_tests.hpp"
#include "depthcue/core/error.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <vector>

using depthcue::DomainError;
using depthcue::analysis::brownForsytheTest;
using depthcue::analysis::Group;
using depthcue::analysis::leveneTest;

namespace {
double fTailDf1Two(double x, double df2) {
  return std::pow(1.0 + 2.0 * x / df2, -df2 / 2.0);
}
// P(F(1, 5) > f) = P(|T_5| > sqrt f), from Student's closed form for odd df (Abramowitz &
// Stegun 26.7.3): A(t|5) = (2/pi) (theta + sin theta (cos theta + 2/3 cos^3 theta)),
// theta = atan(t / sqrt 5).
double fTailDf1Five(double f) {
  const double theta = std::atan(std::sqrt(f) / std::sqrt(5.0));
  const double c = std::cos(theta);
  const double a = 2.0 / std::numbers::pi * (theta + std::sin(theta) * (c + 2.0 / 3.0 * c * c * c));
  return 1.0 - a;
}
} // namespace

TEST_CASE("Levene's test matches the ANOVA of absolute deviations worked by hand") {
  // |x - mean|: a {1,0,1}, b {2,0,2}, c {2,1,0,1,2}; group means 2/3, 4/3, 6/5, grand 12/11.
  const std::vector<Group> groups{{"a", {1, 2, 3}}, {"b", {2, 4, 6}}, {"c", {5, 6, 7, 8, 9}}};
  const auto l = leveneTest(groups);
  const double ssBetween = 588.0 / 1089.0 + 192.0 / 1089.0 + 36.0 / 605.0;
  const double ssWithin = 2.0 / 3.0 + 8.0 / 3.0 + 14.0 / 5.0;
  const double f = (ssBetween / 2.0) / (ssWithin / 8.0);
  CHECK(l.df1 == 2.0);
  CHECK(l.df2 == 8.0);
  CHECK(l.f == Approx(f).epsilon(1e-13));
  CHECK(l.p == Approx(fTailDf1Two(f, 8.0)).epsilon(1e-12));
}

TEST_CASE("the Brown-Forsythe test centres on medians, worked by hand") {
  // |x - median|: a (median 2) {1,0,4}, b (median 3.5) {0.5,0.5,0.5,6.5}.
  // Means 5/3 and 2, grand 13/7: SSb = 4/21; SSw = 26/3 + 27 = 107/3; df (1, 5).
  const std::vector<Group> groups{{"a", {1, 2, 6}}, {"b", {3, 3, 4, 10}}};
  const auto bf = brownForsytheTest(groups);
  const double f = (4.0 / 21.0) / ((107.0 / 3.0) / 5.0);
  CHECK(bf.df1 == 1.0);
  CHECK(bf.df2 == 5.0);
  CHECK(bf.f == Approx(f).epsilon(1e-13));
  CHECK(bf.p > 0.8);
  CHECK(bf.p == Approx(fTailDf1Five(f)).epsilon(1e-12));
  // Levene on the same data centres on means 3 and 5: deviations {2,1,3} and {2,2,1,5}.
  const auto l = leveneTest(groups);
  // Means 2 and 2.5, grand 16/7: SSb = 3 (2/7)^2 + 4 (3/14)^2 = 3/7; SSw = 2 + 9 = 11.
  CHECK(l.f == Approx((3.0 / 7.0) / (11.0 / 5.0)).epsilon(1e-13));
}

TEST_CASE("variance tests keep their digits under a 1e12 offset") {
  const double o = 1e12;
  const std::vector<Group> groups{{"a", {o + 1, o + 2, o + 6}},
                                  {"b", {o + 3, o + 3, o + 4, o + 10}}};
  CHECK(brownForsytheTest(groups).f == Approx((4.0 / 21.0) / ((107.0 / 3.0) / 5.0)).epsilon(1e-10));
  CHECK(leveneTest(groups).f == Approx((3.0 / 7.0) / (11.0 / 5.0)).epsilon(1e-10));
}

TEST_CASE("equal spreads give F = 0 and constant but different spreads give F = infinity") {
  const std::vector<Group> same{{"a", {1, 2, 3}}, {"b", {11, 12, 13}}};
  CHECK(leveneTest(same).f == 0.0);
  CHECK(leveneTest(same).p == 1.0);
  // Deviations 1, 1, 1, 1 and 2, 2, 2, 2: the spreads differ and nothing varies within.
  const std::vector<Group> constant{{"a", {1, 3, 1, 3}}, {"b", {0, 4, 0, 4}}};
  const auto l = leveneTest(constant);
  CHECK(std::isinf(l.f));
  CHECK(l.p == 0.0);
}

TEST_CASE("variance tests are undefined when no group has more than two values") {
  // Two values' deviations from their mean or median are equal whatever they are: F = inf
  // here would be an artefact of the group sizes, so it is refused, with the reason.
  const std::vector<Group> pairs{{"a", {0, 1}}, {"b", {0, 1.0001}}};
  CHECK_THROWS_MATCHES(leveneTest(pairs), DomainError,
                       Catch::Message("Levene's test: undefined when no group has more than two "
                                      "values (the absolute deviations from a group's mean are "
                                      "then equal by construction)"));
  CHECK_THROWS_MATCHES(brownForsytheTest(pairs), DomainError,
                       Catch::Message("Brown-Forsythe test: undefined when no group has more "
                                      "than two values (the absolute deviations from a group's "
                                      "median are then equal by construction)"));
  const std::vector<Group> mixed{{"a", {1}}, {"b", {0, 4}}};
  CHECK_THROWS_AS(leveneTest(mixed), DomainError);
  // One group of three is enough for a defined test.
  const std::vector<Group> three{{"a", {0, 1, 5}}, {"b", {0, 1.0001}}};
  CHECK(std::isfinite(leveneTest(three).f));
}

// Their refusal of values near the double range: anova_test.cpp, with the ANOVAs.

TEST_CASE("variance tests refuse degenerate input with a clear message") {
  const std::vector<Group> one{{"a", {1, 2}}};
  CHECK_THROWS_MATCHES(leveneTest(one), DomainError,
                       Catch::Message("Levene's test: needs at least two groups, got 1"));
  const std::vector<Group> empty{{"a", {1, 2}}, {"b", {}}};
  CHECK_THROWS_MATCHES(brownForsytheTest(empty), DomainError,
                       Catch::Message("Brown-Forsythe test: group 'b' has no values"));
  const std::vector<Group> singles{{"a", {1}}, {"b", {2}}};
  CHECK_THROWS_MATCHES(leveneTest(singles), DomainError,
                       Catch::Message("Levene's test: every group has a single value, so there "
                                      "are no within-group degrees of freedom"));
  const std::vector<Group> flat{{"a", {1, 3, 1, 3}}, {"b", {5, 7, 5, 7}}};
  CHECK_THROWS_MATCHES(brownForsytheTest(flat), DomainError,
                       Catch::Message("Brown-Forsythe test: every absolute deviation from the "
                                      "group median is the same, so F = 0/0 is undefined"));
}

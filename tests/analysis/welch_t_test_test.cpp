#include "depthcue/analysis/anova.hpp"
#include "depthcue/analysis/tests.hpp"
#include "depthcue/core/error.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

using depthcue::DomainError;
using depthcue::analysis::Group;
using depthcue::analysis::welchTTest;

namespace {
const Group sleep1{"1", {0.7, -1.6, -0.2, -1.2, -0.1, 3.4, 3.7, 0.8, 0.0, 2.0}};
const Group sleep2{"2", {1.9, 0.8, 1.1, 0.1, -0.1, 4.4, 5.5, 1.6, 4.6, 3.4}};
} // namespace

TEST_CASE("Welch's t-test reproduces R's t.test on the sleep data") {
  // R: t = -1.8608, df = 17.776, p-value = 0.07939, 95 % CI -3.3654832 0.2054832.
  const auto t = welchTTest(sleep1, sleep2);
  CHECK(t.t == Approx(-1.8608).margin(5e-5));
  CHECK(t.df == Approx(17.776).margin(5e-4));
  CHECK(t.p == Approx(0.07939).margin(5e-6));
  CHECK(t.meanDifference == Approx(0.75 - 2.33).epsilon(1e-14));
  CHECK(t.ciLow == Approx(-3.3654832).margin(5e-8));
  CHECK(t.ciHigh == Approx(0.2054832).margin(5e-8));
}

TEST_CASE("Welch's t-test matches the hand formula on a small example") {
  // a: mean 2, var 1, n 3; b: 2, 4, 6, 8 has mean 5, SS 20, var 20/3, n 4.
  const auto t = welchTTest({"a", {1, 2, 3}}, {"b", {2, 4, 6, 8}});
  CHECK(t.meanDifference == Approx(-3.0).epsilon(1e-14));
  const double va = 1.0 / 3.0;
  const double vb = (20.0 / 3.0) / 4.0;
  CHECK(t.t == Approx(-3.0 / std::sqrt(va + vb)).epsilon(1e-14));
  CHECK(t.df == Approx((va + vb) * (va + vb) / (va * va / 2.0 + vb * vb / 3.0)).epsilon(1e-14));
}

TEST_CASE("Welch's ANOVA of two groups equals Welch's t squared") {
  const std::vector<Group> groups{sleep1, sleep2};
  const auto w = depthcue::analysis::welchAnova(groups);
  const auto t = welchTTest(sleep1, sleep2);
  CHECK(w.f == Approx(t.t * t.t).epsilon(1e-12));
  CHECK(w.df2 == Approx(t.df).epsilon(1e-12));
  CHECK(w.p == Approx(t.p).epsilon(1e-10));
}

TEST_CASE("Welch's t-test refuses a group of one value and two constant groups") {
  CHECK_THROWS_MATCHES(welchTTest({"a", {1, 2}}, {"b", {3}}), DomainError,
                       Catch::Message("Welch's t-test: group 'b' has a single value; each group "
                                      "needs at least two to estimate its variance"));
  CHECK_THROWS_MATCHES(
      welchTTest({"a", {1, 1}}, {"b", {3, 3}}), DomainError,
      Catch::Message("Welch's t-test: both groups have zero variance, so t is undefined"));
  CHECK_THROWS_MATCHES(welchTTest({"a", {}}, {"b", {3, 3}}), DomainError,
                       Catch::Message("Welch's t-test: group 'a' has no values"));
  CHECK_THROWS_MATCHES(welchTTest({"a", {1, 2}}, {"b", {3, 4}}, 0.0), DomainError,
                       Catch::Message("Welch's t-test: confidence must be in (0, 1), got 0"));
}

#include "depthcue/analysis/descriptives.hpp"
#include "depthcue/core/error.hpp"

#include <catch2/catch.hpp>
#include <cmath>

using depthcue::DomainError;
using depthcue::analysis::describe;
using depthcue::analysis::Group;

TEST_CASE("descriptives of a small group match the hand computation") {
  const auto d = describe({"lf", {2, 4, 4, 4, 5, 5, 7, 9}});
  CHECK(d.name == "lf");
  CHECK(d.n == 8);
  CHECK(d.mean == Approx(5.0).epsilon(1e-15));
  REQUIRE(d.sd);
  CHECK(*d.sd == Approx(std::sqrt(32.0 / 7.0)).epsilon(1e-14));
  REQUIRE(d.sem);
  CHECK(*d.sem == Approx(std::sqrt(32.0 / 7.0 / 8.0)).epsilon(1e-14));
  // t(0.975, 7) = 2.364624 (tables); half-width = 2.364624 * 0.755929.
  REQUIRE(d.ciLow);
  REQUIRE(d.ciHigh);
  CHECK(*d.ciLow == Approx(5.0 - 2.364624 * std::sqrt(32.0 / 56.0)).margin(1e-6));
  CHECK(*d.ciHigh == Approx(5.0 + 2.364624 * std::sqrt(32.0 / 56.0)).margin(1e-6));
}

TEST_CASE("the confidence interval of three values uses t with 2 df in closed form") {
  const auto d = describe({"x", {1, 2, 3}}, 0.95);
  const double q = 0.95 / std::sqrt(2 * 0.975 * 0.025); // t(0.975, 2)
  CHECK(*d.ciLow == Approx(2.0 - q / std::sqrt(3.0)).epsilon(1e-13));
  CHECK(*d.ciHigh == Approx(2.0 + q / std::sqrt(3.0)).epsilon(1e-13));
  const auto d80 = describe({"x", {1, 2, 3}}, 0.8);
  const double q80 = 0.8 / std::sqrt(2 * 0.9 * 0.1); // t(0.9, 2)
  CHECK(*d80.ciHigh == Approx(2.0 + q80 / std::sqrt(3.0)).epsilon(1e-13));
  CHECK(d80.confidence == 0.8);
}

TEST_CASE("a single value has a mean but no SD, SEM or interval") {
  const auto d = describe({"one", {4.5}});
  CHECK(d.n == 1);
  CHECK(d.mean == 4.5);
  CHECK_FALSE(d.sd);
  CHECK_FALSE(d.sem);
  CHECK_FALSE(d.ciLow);
  CHECK_FALSE(d.ciHigh);
}

TEST_CASE("descriptives keep their digits under a 1e12 offset") {
  const auto d = describe({"big", {1e12 + 1, 1e12 + 2, 1e12 + 3, 1e12 + 6}});
  CHECK(d.mean == 1e12 + 3);
  // Deviations -2, -1, 0, 3: SS = 14, sd = sqrt(14/3).
  CHECK(*d.sd == Approx(std::sqrt(14.0 / 3.0)).epsilon(1e-12));
}

TEST_CASE("descriptives refuse an empty group, non-finite values and a bad confidence") {
  CHECK_THROWS_MATCHES(describe({"2D", {}}), DomainError,
                       Catch::Message("descriptives: group '2D' has no values"));
  CHECK_THROWS_MATCHES(describe({"2D", {1, NAN}}), DomainError,
                       Catch::Message("descriptives: group '2D' has a non-finite value (nan)"));
  CHECK_THROWS_MATCHES(describe({"2D", {1, 2}}, 1.0), DomainError,
                       Catch::Message("descriptives: confidence must be in (0, 1), got 1"));
}

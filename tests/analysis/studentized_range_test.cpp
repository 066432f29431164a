// The studentized range distribution against 20-digit mpmath quadrature of its defining
// integral (data/studentized_range.py wrote data/studentized_range_ref.txt), the k = 2 identity
// with Student's t and the printed tables.
#include "depthcue/analysis/distributions.hpp"
#include "depthcue/core/error.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <sstream>
#include <string>

using depthcue::DomainError;
using namespace depthcue::analysis;

namespace {

const std::filesystem::path kFixture =
    std::filesystem::path(DEPTHCUE_SOURCE_DIR) / "tests/analysis/data/studentized_range_ref.txt";

double relativeError(double value, double reference) {
  return std::abs(value - reference) / std::abs(reference);
}

} // namespace

TEST_CASE("studentized range upper tail matches 20-digit quadrature to 12 digits",
          "[analysis][studentized-range]") {
  std::ifstream in(kFixture);
  REQUIRE(in);
  int cases = 0;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') {
      continue;
    }
    std::istringstream fields(line);
    double q = 0.0, k = 0.0, reference = 0.0;
    std::string dfText;
    fields >> q >> k >> dfText >> reference;
    const double df = dfText == "inf" ? std::numeric_limits<double>::infinity() : std::stod(dfText);
    INFO("q = " << q << ", k = " << k << ", df = " << dfText);
    CHECK(relativeError(studentizedRangeUpperP(q, k, df), reference) < 1e-12);
    ++cases;
  }
  CHECK(cases == 18);
}

TEST_CASE("studentized range of two groups is sqrt 2 times |t|", "[analysis][studentized-range]") {
  // Q = |X1 - X2| / S = sqrt(2) |T| for k = 2: an identity with an independent closed form.
  for (const double q : {0.3, 1.0, 2.5, 5.0, 9.0, 20.0}) {
    for (const double df : {1.0, 3.0, 12.0, 100.0, 5000.0}) {
      INFO("q = " << q << ", df = " << df);
      const double t = studentTTwoSidedP(q / std::numbers::sqrt2, df);
      CHECK(relativeError(studentizedRangeUpperP(q, 2.0, df), t) < 1e-12);
    }
  }
  // df = inf: the range of two standard normals, P(|Z1 - Z2| > q) = erfc(q / 2).
  for (const double q : {0.5, 3.0, 10.0}) {
    CHECK(relativeError(studentizedRangeUpperP(q, 2.0, std::numeric_limits<double>::infinity()),
                        std::erfc(q / 2.0)) < 1e-12);
  }
}

TEST_CASE("studentized range quantiles invert the tail and match the printed tables",
          "[analysis][studentized-range]") {
  // Harter (1960) / the tables of most textbooks: q(0.95; k, df).
  CHECK(studentizedRangeQuantile(0.95, 3, 12) == Approx(3.773).margin(5e-4));
  CHECK(studentizedRangeQuantile(0.95, 5, 20) == Approx(4.232).margin(5e-4));
  CHECK(studentizedRangeQuantile(0.99, 4, 10) == Approx(5.769).margin(5e-4));
  CHECK(studentizedRangeQuantile(0.95, 10, 60) == Approx(4.646).margin(5e-4));
  for (const double p : {0.5, 0.95, 0.999}) {
    for (const double k : {2.0, 6.0, 20.0}) {
      for (const double df : {2.0, 400.0}) {
        const double q = studentizedRangeQuantile(p, k, df);
        INFO("p = " << p << ", k = " << k << ", df = " << df);
        CHECK(relativeError(studentizedRangeUpperP(q, k, df), 1.0 - p) < 1e-10);
      }
    }
  }
}

TEST_CASE("studentized range ends and bad arguments", "[analysis][studentized-range]") {
  CHECK(studentizedRangeUpperP(0.0, 3, 10) == 1.0);
  CHECK(studentizedRangeUpperP(std::numeric_limits<double>::infinity(), 3, 10) == 0.0);
  CHECK_THROWS_WITH(studentizedRangeUpperP(-1.0, 3, 10),
                    "studentized range: q must be >= 0, got -1");
  CHECK_THROWS_WITH(studentizedRangeUpperP(1.0, 1, 10),
                    "studentized range: upper tail: groups must be a finite number >= 2, got 1");
  CHECK_THROWS_WITH(studentizedRangeUpperP(1.0, 3, 0),
                    "studentized range: upper tail: df must be > 0 (or inf), got 0");
  CHECK_THROWS_WITH(studentizedRangeQuantile(1.0, 3, 10),
                    "studentized range: probability must be in (0, 1), got 1");
  CHECK_THROWS_AS(studentizedRangeQuantile(0.5, 3, std::nan("")), DomainError);
}

// Tests on count tables against R 4.2.2's chisq.test, fisher.test and prop.test on the tables
// of their help pages (Agresti; Fleiss): data/categorical.R wrote data/categorical_r.txt.
#include "depthcue/analysis/categorical.hpp"
#include "depthcue/core/error.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

using namespace depthcue;
using namespace depthcue::analysis;

namespace {

// label -> {"statistic": ..., "p": ...} from "label key value key value ...".
std::map<std::string, double> reference(const std::string& label) {
  std::ifstream in(std::filesystem::path(DEPTHCUE_SOURCE_DIR) /
                   "tests/analysis/data/categorical_r.txt");
  REQUIRE(in);
  for (std::string line; std::getline(in, line);) {
    std::istringstream fields(line);
    std::string first;
    fields >> first;
    if (first != label) {
      continue;
    }
    std::map<std::string, double> out;
    std::string key;
    double value = 0.0;
    while (fields >> key >> value) {
      out[key] = value;
    }
    return out;
  }
  FAIL("no fixture line " << label);
  return {};
}

double relativeError(double value, double ref) {
  return ref == 0.0 ? std::abs(value) : std::abs(value - ref) / std::abs(ref);
}

// R's layout: matrix(c(...), nrow) fills column by column.
CountTable byColumns(std::size_t rows, const std::vector<std::size_t>& values) {
  const std::size_t cols = values.size() / rows;
  CountTable t(rows, std::vector<std::size_t>(cols));
  for (std::size_t i = 0; i < values.size(); ++i) {
    t[i % rows][i / rows] = values[i];
  }
  return t;
}

const CountTable kTea = byColumns(2, {3, 1, 1, 3});
const CountTable kConvictions = byColumns(2, {2, 10, 15, 3});
const CountTable kJob = byColumns(4, {1, 2, 1, 0, 3, 3, 6, 1, 10, 10, 14, 9, 6, 7, 12, 11});

} // namespace

TEST_CASE("chi-squared test of independence matches R's chisq.test", "[analysis][categorical]") {
  const CountTable party = {{762, 327, 468}, {484, 239, 477}};
  const struct {
    const char* label;
    const CountTable& table;
    bool yates;
  } cases[] = {{"chisq_party", party, true},
               {"chisq_convictions_yates", kConvictions, true},
               {"chisq_convictions_plain", kConvictions, false},
               {"chisq_job", kJob, true}};
  for (const auto& c : cases) {
    INFO(c.label);
    const auto r = reference(c.label);
    const ChiSquareTest t = chiSquareIndependence(c.table, c.yates);
    CHECK(relativeError(t.statistic, r.at("statistic")) < 1e-14);
    CHECK(t.df == r.at("df"));
    CHECK(relativeError(t.p, r.at("p")) < 1e-13);
  }
  const ChiSquareTest convictions = chiSquareIndependence(kConvictions);
  CHECK(convictions.yates);
  CHECK(convictions.expected[0][0] == Approx(17.0 * 12.0 / 30.0).epsilon(1e-15));
  CHECK(!chiSquareIndependence(kJob).yates); // only 2 x 2 tables are corrected
  // A table at its expectation needs no correction, and R does not name one.
  const ChiSquareTest even = chiSquareIndependence({{5, 5}, {5, 5}});
  CHECK(!even.yates);
  CHECK(even.statistic == 0.0);
  CHECK(even.p == 1.0);
  CHECK(chiSquareIndependence(kJob).smallestExpected == Approx(20.0 * 4.0 / 96.0));
}

TEST_CASE("Fisher's exact test matches R's fisher.test on 2 x 2 and r x c tables",
          "[analysis][categorical]") {
  for (const auto& [label, table] : {std::pair<const char*, CountTable>{"fisher_tea", kTea},
                                     {"fisher_convictions", kConvictions},
                                     {"fisher_zero_cell", byColumns(2, {0, 5, 6, 2})}}) {
    INFO(label);
    const auto r = reference(label);
    const FisherExactTest t = fisherExact(table);
    CHECK(relativeError(t.p, r.at("p")) < 1e-13);
    // fisher.test's uniroot stops at 1.2e-4 in t, which is 1 / psi above 1: 0.7 % of the
    // tea-tasting table's upper end (622 where it is 626.24). The same computation at
    // tol = 1e-15 ("fisher_tight_...") is the reference; fisher.test's own is checked loosely.
    REQUIRE(t.oddsRatio);
    CHECK(relativeError(*t.oddsRatio, r.at("or")) < 1e-2);
    CHECK(relativeError(*t.ciLow, r.at("low")) < 1e-2);
    CHECK(relativeError(*t.ciHigh, r.at("high")) < 1e-2);
    const auto tight = reference(std::string("fisher_tight_") + (label + 7));
    CHECK(relativeError(*t.oddsRatio, tight.at("or")) < 1e-9);
    CHECK(relativeError(*t.ciLow, tight.at("low")) < 1e-9);
    CHECK(relativeError(*t.ciHigh, tight.at("high")) < 1e-9);
  }
  // The tea-tasting p by hand: tables with the lady's margins as or less likely than 3 of 4
  // right: x = 0, 1, 3, 4 of choose(4, x) choose(4, 4 - x) / 70 = (1 + 16 + 16 + 1) / 70.
  CHECK(fisherExact(kTea).p == Approx(34.0 / 70.0).epsilon(1e-15));
  for (const auto& [label, table] : {std::pair<const char*, CountTable>{"fisher_job", kJob},
                                     {"fisher_3x2", byColumns(3, {3, 5, 1, 7, 2, 6})}}) {
    INFO(label);
    const FisherExactTest t = fisherExact(table);
    // R's FEXACT and our sum differ by 1e-12 on the 4 x 4 table; our own sum is the same to
    // 4e-14 whatever the order of the columns.
    CHECK(relativeError(t.p, reference(label).at("p")) < 2e-12);
    CHECK(!t.oddsRatio);
    CHECK(t.steps > 1);
  }
}

TEST_CASE("the two-proportion test matches R's prop.test", "[analysis][categorical]") {
  const struct {
    const char* label;
    std::size_t k1, n1, k2, n2;
    bool yates;
  } cases[] = {{"prop_smokers_yates", 83, 86, 90, 93, true},
               {"prop_smokers_plain", 83, 86, 90, 93, false},
               {"prop_display", 45, 60, 30, 60, true},
               {"prop_small_delta", 50, 100, 51, 100, true}};
  for (const auto& c : cases) {
    INFO(c.label);
    const auto r = reference(c.label);
    const TwoProportionTest t = twoProportionTest(c.k1, c.n1, c.k2, c.n2, c.yates);
    // R's statistic is 8e-30 where the exact value is 0: compare it absolutely.
    CHECK(std::abs(t.statistic - r.at("statistic")) <= 1e-13 * std::max(1.0, r.at("statistic")));
    CHECK(relativeError(t.p, r.at("p")) < 1e-13);
    CHECK(relativeError(t.ciLow, r.at("low")) < 1e-13);
    CHECK(relativeError(t.ciHigh, r.at("high")) < 1e-13);
  }
}

TEST_CASE("count tables the tests cannot take are refused by name", "[analysis][categorical]") {
  CHECK_THROWS_WITH(chiSquareIndependence({{1, 2, 3}}),
                    "chi-squared test: the table needs at least two rows and two columns, got "
                    "1 x 3");
  CHECK_THROWS_WITH(chiSquareIndependence({{1, 2}, {3}}),
                    "chi-squared test: row 2 has 1 counts where row 1 has 2");
  CHECK_THROWS_WITH(fisherExact({{1, 0}, {3, 0}}),
                    "Fisher's exact test: column 2 has no counts, so its expected counts are 0");
  CHECK_THROWS_WITH(twoProportionTest(5, 4, 1, 2),
                    "two-proportion test: successes exceed trials (5 of 4, 1 of 2)");
  CHECK_THROWS_WITH(twoProportionTest(0, 4, 0, 2),
                    "two-proportion test: every trial has the same outcome (0 of 6), so the "
                    "proportions cannot differ in the data");
  // A table whose margins admit too many tables to enumerate names the way out.
  CountTable big(7, std::vector<std::size_t>(7, 20));
  big[0][0] = 60;
  CHECK_THROWS_WITH(fisherExact(big),
                    Catch::Contains("needs more than 5000000 steps to enumerate; use the "
                                    "chi-squared test"));
}

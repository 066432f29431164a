// The one-way repeated-measures ANOVA against R 4.2.2: data/rm_anova.R wrote
// data/rm_anova_r.txt (aov with Error(), mauchly.test, anova.mlm's sphericity corrections).
#include "depthcue/analysis/rm_anova.hpp"
#include "depthcue/core/error.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

using namespace depthcue;
using namespace depthcue::analysis;

namespace {

const std::filesystem::path kFixture =
    std::filesystem::path(DEPTHCUE_SOURCE_DIR) / "tests/analysis/data/rm_anova_r.txt";

// label -> key -> value, from "label key value key value ..." lines.
std::map<std::string, std::map<std::string, double>> references() {
  std::map<std::string, std::map<std::string, double>> out;
  std::ifstream in(kFixture);
  for (std::string line; std::getline(in, line);) {
    std::istringstream fields(line);
    std::string label, key;
    fields >> label;
    if (label.find("_data") != std::string::npos) {
      continue;
    }
    double value = 0.0;
    while (fields >> key >> value) {
      out[label][key] = value;
    }
  }
  return out;
}

// The fixture's ten_by_four_data line: 40 values, subject by subject.
std::vector<std::vector<double>> tenByFour() {
  std::ifstream in(kFixture);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("ten_by_four_data ", 0) == 0) {
      std::istringstream fields(line.substr(17));
      std::vector<std::vector<double>> y(10, std::vector<double>(4));
      for (auto& row : y) {
        for (double& v : row) {
          fields >> v;
        }
      }
      return y;
    }
  }
  FAIL("no ten_by_four_data line");
  return {};
}

void checkAgainst(const RmAnova& r, const std::map<std::string, double>& ref) {
  CHECK(r.f == Approx(ref.at("F")).epsilon(1e-12));
  CHECK(r.df1 == ref.at("df1"));
  CHECK(r.df2 == ref.at("df2"));
  CHECK(r.p == Approx(ref.at("p")).epsilon(1e-10));
  CHECK(r.generalizedEta2 == Approx(ref.at("ges")).epsilon(1e-12));
  REQUIRE(r.ggEpsilon);
  CHECK(*r.ggEpsilon == Approx(ref.at("gg")).epsilon(1e-12));
  CHECK(*r.hfEpsilon == Approx(ref.at("hf")).epsilon(1e-12));
  // The corrected p-values are F tails at non-integer df: Boost's and R's agree to about
  // 1e-10 there (measured: 9e-11 relative for six_by_three's G-G p), where the epsilons
  // themselves agree to 1e-13.
  CHECK(*r.ggP == Approx(ref.at("gg_p")).epsilon(1e-9));
  CHECK(*r.hfP == Approx(ref.at("hf_p")).epsilon(1e-9));
  CHECK(*r.mauchlyW == Approx(ref.at("mauchly_w")).epsilon(1e-12));
  REQUIRE(r.mauchlyP);
  // Anderson's series with k − 1 throughout; R's mauchly.test has k in one term of its
  // second-order correction (see data/rm_anova.R), which matters only from k = 4 on.
  CHECK(*r.mauchlyP == Approx(ref.at("mauchly_p_anderson")).epsilon(1e-10));
  if (r.levels == 3) {
    CHECK(*r.mauchlyP == Approx(ref.at("mauchly_p")).epsilon(1e-10));
  } else {
    CHECK(std::abs(*r.mauchlyP - ref.at("mauchly_p")) < 1e-4);
  }
}

} // namespace

TEST_CASE("repeated-measures ANOVA and its sphericity corrections equal R's") {
  const auto ref = references();
  checkAgainst(
      rmAnova({{45, 50, 55}, {42, 42, 45}, {36, 41, 43}, {39, 35, 40}, {51, 55, 59}, {44, 49, 56}}),
      ref.at("six_by_three"));
  // Here Huynh-Feldt's epsilon exceeds 1 (1.19): reported as computed, capped for its p,
  // which then equals the uncorrected one.
  const RmAnova wide = rmAnova(tenByFour());
  checkAgainst(wide, ref.at("ten_by_four"));
  CHECK(*wide.hfEpsilon > 1.0);
  CHECK(*wide.hfP == Approx(wide.p).epsilon(1e-12));
}

TEST_CASE("repeated-measures ANOVA keeps its digits under a 1e9 offset") {
  std::vector<std::vector<double>> y = {{45, 50, 55}, {42, 42, 45}, {36, 41, 43},
                                        {39, 35, 40}, {51, 55, 59}, {44, 49, 56}};
  const RmAnova plain = rmAnova(y);
  for (auto& row : y) {
    for (double& v : row) {
      v += 1e9;
    }
  }
  const RmAnova offset = rmAnova(y);
  CHECK(offset.f == Approx(plain.f).epsilon(1e-9));
  CHECK(*offset.ggEpsilon == Approx(*plain.ggEpsilon).epsilon(1e-9));
}

TEST_CASE("two levels need no sphericity correction; degenerate data are refused") {
  const RmAnova two = rmAnova({{1, 2}, {2, 4}, {3, 3.5}});
  CHECK_FALSE(two.ggEpsilon);
  CHECK_FALSE(two.mauchlyW);
  // With two levels the RM F is the paired t squared: differences -1, -2, -0.5.
  CHECK(two.f == Approx(2.6457513110645907 * 2.6457513110645907).epsilon(1e-12));
  CHECK_THROWS_MATCHES(rmAnova({{1, 2, 3}}), DomainError,
                       Catch::Message("repeated-measures ANOVA: needs at least two subjects, got "
                                      "1"));
  CHECK_THROWS_MATCHES(rmAnova({{1, 2, 3}, {1, 2}}), DomainError,
                       Catch::Message("repeated-measures ANOVA: a subject has 2 values where the "
                                      "first has 3"));
  CHECK_THROWS_MATCHES(rmAnova({{1, 2, 3}, {2, 3, 4}}), DomainError,
                       Catch::Message("repeated-measures ANOVA: the error term is zero (every "
                                      "subject differs between levels by the same amounts), so F "
                                      "is undefined"));
}

TEST_CASE("repeated-measures edge cases: two subjects, as many subjects as levels, rounding") {
  // Two subjects: Σ has rank 1 and Huynh-Feldt's epsilon is undefined (R: NaN), not negative.
  const RmAnova two = rmAnova({{1, 2, 4}, {3, 3, 7}});
  CHECK(two.ggEpsilon);
  CHECK_FALSE(two.hfEpsilon);
  CHECK_FALSE(two.hfP);
  // Three subjects at three levels: n − 1 = k − 1 still gives Mauchly's p, as mauchly.test.
  const RmAnova square = rmAnova({{1, 2, 4}, {3, 3, 7}, {2, 5, 5}});
  CHECK(square.mauchlyP);
  // Exactly additive data leave an error term of rounding only: refused, not F = 1e29.
  CHECK_THROWS_AS(rmAnova({{10, 20, 35}, {11, 21, 36}, {12.5, 22.5, 37.5}}), DomainError);
}

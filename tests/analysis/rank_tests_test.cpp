// Rank tests against R 4.2.2's wilcox.test, kruskal.test and friedman.test on the data of
// their own help pages: data/rank_tests.R wrote data/rank_tests_r.txt.
#include "depthcue/analysis/rank_tests.hpp"
#include "depthcue/core/error.hpp"

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

using namespace depthcue;
using namespace depthcue::analysis;

namespace {

struct Reference {
  double statistic = 0.0, p = 0.0;
};

const std::filesystem::path kFixture =
    std::filesystem::path(DEPTHCUE_SOURCE_DIR) / "tests/analysis/data/rank_tests_r.txt";

std::map<std::string, Reference> references() {
  std::map<std::string, Reference> out;
  std::ifstream in(kFixture);
  std::string label, word;
  Reference r;
  for (std::string line; std::getline(in, line);) {
    std::istringstream fields(line);
    fields >> label >> word;
    if (word == "statistic") {
      fields >> r.statistic >> word >> r.p;
      out[label] = r;
    }
  }
  REQUIRE(out.size() == 7);
  return out;
}

// airquality's Ozone by Month (the fixture's last line, "month:value ...").
std::vector<std::vector<double>> ozoneByMonth() {
  std::ifstream in(kFixture);
  std::vector<std::vector<double>> months(5);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("airquality_ozone_by_month ", 0) != 0) {
      continue;
    }
    std::istringstream fields(line.substr(line.find(' ') + 1));
    for (std::string pair; fields >> pair;) {
      const std::size_t colon = pair.find(':');
      months[std::stoul(pair.substr(0, colon)) - 5].push_back(std::stod(pair.substr(colon + 1)));
    }
  }
  return months;
}

const std::vector<double> sleep1 = {0.7, -1.6, -0.2, -1.2, -0.1, 3.4, 3.7, 0.8, 0.0, 2.0};
const std::vector<double> sleep2 = {1.9, 0.8, 1.1, 0.1, -0.1, 4.4, 5.5, 1.6, 4.6, 3.4};
const std::vector<double> depressionX = {1.83, 0.50, 1.62, 2.48, 1.68, 1.88, 1.55, 3.06, 1.30};
const std::vector<double> depressionY = {0.878, 0.647, 0.598, 2.05, 1.06, 1.29, 1.06, 3.14, 1.29};

void checkAgainst(const RankTest& ours, const Reference& r) {
  CHECK(ours.statistic == Approx(r.statistic).epsilon(1e-13));
  CHECK(ours.p == Approx(r.p).epsilon(1e-12));
}

} // namespace

TEST_CASE("Wilcoxon tests equal R's wilcox.test, exact and normal with ties") {
  const auto ref = references();
  const RankTest sleepSum = wilcoxonRankSum(sleep1, sleep2);
  CHECK_FALSE(sleepSum.exact); // ties
  checkAgainst(sleepSum, ref.at("ranksum_sleep_ties_normal"));
  const RankTest sleepSigned = wilcoxonSignedRank(sleep1, sleep2);
  CHECK_FALSE(sleepSigned.exact);
  checkAgainst(sleepSigned, ref.at("signedrank_sleep_ties_normal"));
  const RankTest depression = wilcoxonSignedRank(depressionX, depressionY);
  CHECK(depression.exact);
  checkAgainst(depression, ref.at("signedrank_depression_exact"));
  const RankTest depressionSum = wilcoxonRankSum(depressionX, depressionY);
  CHECK_FALSE(depressionSum.exact); // 1.06 and 1.29 are tied in y
  checkAgainst(depressionSum, ref.at("ranksum_depression_ties_normal"));
  const RankTest permeability = wilcoxonRankSum(
      std::vector<double>{0.80, 0.83, 1.89, 1.04, 1.45, 1.38, 1.91, 1.64, 0.73, 1.46},
      std::vector<double>{1.15, 0.88, 0.90, 0.74, 1.21});
  CHECK(permeability.exact);
  checkAgainst(permeability, ref.at("ranksum_permeability_exact"));
}

TEST_CASE("Kruskal-Wallis and Friedman equal R's kruskal.test and friedman.test") {
  const auto ref = references();
  const RankTest kw = kruskalWallis(ozoneByMonth());
  CHECK(kw.df == 4.0);
  CHECK(kw.n == 116);
  checkAgainst(kw, ref.at("kruskal_airquality"));
  const std::vector<double> rt = {5.40, 5.50, 5.55, 5.85, 5.70, 5.75, 5.20, 5.60, 5.50, 5.55, 5.50,
                                  5.40, 5.90, 5.85, 5.70, 5.45, 5.55, 5.60, 5.40, 5.40, 5.35, 5.45,
                                  5.50, 5.35, 5.25, 5.15, 5.00, 5.85, 5.80, 5.70, 5.25, 5.20, 5.10,
                                  5.65, 5.55, 5.45, 5.60, 5.35, 5.45, 5.05, 5.00, 4.95, 5.50, 5.50,
                                  5.40, 5.45, 5.55, 5.50, 5.55, 5.55, 5.35, 5.45, 5.50, 5.55, 5.50,
                                  5.45, 5.25, 5.65, 5.60, 5.40, 5.70, 5.65, 5.55, 6.30, 6.30, 6.25};
  std::vector<std::vector<double>> blocks;
  for (std::size_t i = 0; i < rt.size(); i += 3) {
    blocks.push_back({rt[i], rt[i + 1], rt[i + 2]});
  }
  const RankTest f = friedman(blocks);
  CHECK(f.df == 2.0);
  CHECK(f.n == 22);
  checkAgainst(f, ref.at("friedman_rounding_times"));
}

TEST_CASE("midranks share tied ranks and rank tests refuse what they cannot test") {
  CHECK(midranks(std::vector<double>{3, 1, 3, 2}) == std::vector<double>{3.5, 1, 3.5, 2});
  CHECK_THROWS_MATCHES(
      wilcoxonSignedRank(std::vector<double>{1, 2}, std::vector<double>{1, 2}), DomainError,
      Catch::Message("Wilcoxon signed-rank test: every difference is zero, so the test is "
                     "undefined"));
  CHECK_THROWS_MATCHES(wilcoxonRankSum(std::vector<double>{}, std::vector<double>{1}), DomainError,
                       Catch::Message("Wilcoxon rank-sum test: each group needs at least one "
                                      "value"));
  CHECK_THROWS_MATCHES(kruskalWallis({{1, 1}, {1}}), DomainError,
                       Catch::Message("Kruskal-Wallis test: every value is tied, so the test is "
                                      "undefined"));
  CHECK_THROWS_MATCHES(friedman({{1, 2, 3}, {1, 2}}), DomainError,
                       Catch::Message("Friedman test: a block has 2 values where the first has "
                                      "3"));
}

TEST_CASE("rank tests at their edges: equal rank means, and all values tied at large n") {
  // Six identical groups: H is 0 (not -1e-14), p = 1 as R gives.
  std::vector<std::vector<double>> same(6);
  for (auto& g : same) {
    for (int v = 1; v <= 11; ++v) {
      g.push_back(v);
    }
  }
  const RankTest kw = kruskalWallis(same);
  CHECK(kw.statistic == 0.0);
  CHECK(kw.p == 1.0);
  // 200 000 tied values: n³ − n rounds, so "all tied" is judged on the values.
  const std::vector<double> tied(100000, 1.0);
  CHECK_THROWS_MATCHES(wilcoxonRankSum(tied, tied), DomainError,
                       Catch::Message("Wilcoxon rank-sum test: every value is tied, so the test "
                                      "is undefined"));
}

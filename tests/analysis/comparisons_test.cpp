// Pairwise comparisons and marginal means against R 4.2.2 (TukeyHSD, pairwise.t.test,
// p.adjust; Games-Howell and the marginal means from their definitions) on R's chickwts and
// warpbreaks: data/comparisons.R wrote data/comparisons_r.txt.
#include "depthcue/analysis/anova.hpp"
#include "depthcue/analysis/comparisons.hpp"
#include "depthcue/analysis/distributions.hpp"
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
    std::filesystem::path(DEPTHCUE_SOURCE_DIR) / "tests/analysis/data/comparisons_r.txt";

struct ReferencePair {
  std::string first, second;
  double difference = 0.0, ciLow = 0.0, ciHigh = 0.0, p = 0.0;
};

std::vector<std::string> fixtureLines(const std::string& label) {
  std::ifstream in(kFixture);
  REQUIRE(in);
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind(label + " ", 0) == 0) {
      out.push_back(line.substr(label.size() + 1));
    }
  }
  REQUIRE(!out.empty());
  return out;
}

std::vector<ReferencePair> referencePairs(const std::string& label) {
  std::vector<ReferencePair> out;
  for (const std::string& line : fixtureLines(label)) {
    std::istringstream fields(line);
    ReferencePair r;
    fields >> r.first >> r.second >> r.difference >> r.ciLow >> r.ciHigh >> r.p;
    out.push_back(r);
  }
  return out;
}

// "level:value ..." into groups in alphabetical order of level, as R's factor() orders them,
// each value plus `offset`.
std::vector<Group> fixtureGroups(const std::string& label, const std::vector<std::string>& order,
                                 double offset = 0.0) {
  std::map<std::string, std::vector<double>> byLevel;
  std::istringstream fields(fixtureLines(label).front());
  for (std::string pair; fields >> pair;) {
    const std::size_t colon = pair.find(':');
    byLevel[pair.substr(0, colon)].push_back(offset + std::stod(pair.substr(colon + 1)));
  }
  std::vector<Group> groups;
  for (const std::string& level : order) {
    groups.push_back(Group{level, byLevel.at(level)});
  }
  return groups;
}

const std::vector<std::string> kFeeds = {"casein",   "horsebean", "linseed",
                                         "meatmeal", "soybean",   "sunflower"};
const std::vector<std::string> kTensions = {"L", "M", "H"};

double relativeError(double value, double reference) {
  return std::abs(value - reference) / std::max(std::abs(reference), 1e-300);
}

// Our pairs are (i, j), i < j in group order, as R's are.
void checkPairs(const PairwiseComparisons& ours, const std::vector<Group>& groups,
                const std::vector<ReferencePair>& reference, double pTolerance, double ciTolerance,
                bool withIntervals) {
  REQUIRE(ours.pairs.size() == reference.size());
  for (std::size_t i = 0; i < reference.size(); ++i) {
    const PairComparison& c = ours.pairs[i];
    const ReferencePair& r = reference[i];
    INFO(r.first << " vs " << r.second);
    CHECK(groups[c.first].name == r.first);
    CHECK(groups[c.second].name == r.second);
    CHECK(relativeError(c.pAdjusted, r.p) < pTolerance);
    if (withIntervals) {
      CHECK(relativeError(c.difference, r.difference) < 1e-12);
      CHECK(relativeError(*c.ciLow, r.ciLow) < ciTolerance);
      CHECK(relativeError(*c.ciHigh, r.ciHigh) < ciTolerance);
    }
  }
}

} // namespace

TEST_CASE("Tukey HSD matches R's TukeyHSD on balanced and unbalanced data",
          "[analysis][comparisons]") {
  // p to R's ptukey, which keeps 8 digits at p = 1e-4 but only 4 to 5 at p = 1e-8 (the
  // studentized-range test checks ours there against 20-digit quadrature); intervals to R's
  // qtukey, which stops at 4 digits.
  const auto chicks = fixtureGroups("data_chickwts", kFeeds);
  const PairwiseComparisons tukey = pairwiseComparisons(chicks, PairwiseMethod::Tukey);
  checkPairs(tukey, chicks, referencePairs("tukey_chickwts"), 2e-4, 2e-4, true);
  REQUIRE(tukey.criticalQ);
  // The tables give q(0.95; 6, df) = 4.163 at df 60 and 4.096 at 120; df here is 65.
  CHECK(*tukey.criticalQ < 4.163);
  CHECK(*tukey.criticalQ > 4.096);
  const auto breaks = fixtureGroups("data_warpbreaks", kTensions);
  checkPairs(pairwiseComparisons(breaks, PairwiseMethod::Tukey), breaks,
             referencePairs("tukey_warpbreaks"), 1e-8, 2e-4, true);
}

TEST_CASE("Tukey intervals are exact where R's are 4-digit", "[analysis][comparisons]") {
  // Each interval's half-width is q_crit / sqrt 2 times the pair's SE, and the pair whose
  // statistic equals q_crit has p = 0.05 exactly: check that our q_crit sits there to 10 digits.
  const auto chicks = fixtureGroups("data_chickwts", kFeeds);
  const PairwiseComparisons tukey = pairwiseComparisons(chicks, PairwiseMethod::Tukey);
  for (const PairComparison& c : tukey.pairs) {
    const double half = (*c.ciHigh - *c.ciLow) / 2.0;
    CHECK(relativeError(half, *tukey.criticalQ / std::sqrt(2.0) * c.se) < 1e-14);
    CHECK(c.df == 65.0);
  }
  CHECK(relativeError(studentizedRangeUpperP(*tukey.criticalQ, 6, 65), 0.05) < 1e-10);
}

TEST_CASE("Games-Howell matches its definition in R", "[analysis][comparisons]") {
  const auto chicks = fixtureGroups("data_chickwts", kFeeds);
  // R's ptukey keeps only 5 to 6 digits at the smallest of these p (1e-5, df 18.4); the
  // studentized-range test checks ours there against 20-digit quadrature.
  checkPairs(pairwiseComparisons(chicks, PairwiseMethod::GamesHowell), chicks,
             referencePairs("gameshowell_chickwts"), 1e-5, 2e-4, true);
}

TEST_CASE("pairwise t-tests match R's pairwise.t.test under every adjustment",
          "[analysis][comparisons]") {
  const auto chicks = fixtureGroups("data_chickwts", kFeeds);
  const struct {
    const char* label;
    PairwiseMethod method;
    PAdjust adjust;
  } cases[] = {{"pooled_holm_chickwts", PairwiseMethod::PooledT, PAdjust::Holm},
               {"pooled_bonferroni_chickwts", PairwiseMethod::PooledT, PAdjust::Bonferroni},
               {"pooled_bh_chickwts", PairwiseMethod::PooledT, PAdjust::BenjaminiHochberg},
               {"pooled_none_chickwts", PairwiseMethod::PooledT, PAdjust::None},
               {"welch_holm_chickwts", PairwiseMethod::WelchT, PAdjust::Holm},
               {"welch_bh_chickwts", PairwiseMethod::WelchT, PAdjust::BenjaminiHochberg}};
  for (const auto& c : cases) {
    INFO(c.label);
    // R prints its matrix column by column; reorder to our (i, j) order by name.
    const auto reference = referencePairs(c.label);
    const PairwiseComparisons ours = pairwiseComparisons(chicks, c.method, c.adjust);
    std::vector<ReferencePair> ordered;
    for (const PairComparison& pair : ours.pairs) {
      for (const ReferencePair& r : reference) {
        if (r.first == chicks[pair.first].name && r.second == chicks[pair.second].name) {
          ordered.push_back(r);
        }
      }
    }
    checkPairs(ours, chicks, ordered, 1e-12, 0.0, false);
  }
}

TEST_CASE("p-value adjustment matches R's p.adjust with ties and p = 1",
          "[analysis][comparisons]") {
  const std::vector<double> p = {0.01, 0.04, 0.04, 0.2, 0.5, 1, 0.001, 0.03};
  const std::pair<const char*, PAdjust> methods[] = {{"padjust_holm", PAdjust::Holm},
                                                     {"padjust_bonferroni", PAdjust::Bonferroni},
                                                     {"padjust_BH", PAdjust::BenjaminiHochberg}};
  for (const auto& [label, method] : methods) {
    INFO(label);
    std::istringstream fields(fixtureLines(label).front());
    const std::vector<double> ours = adjustP(p, method);
    for (std::size_t i = 0; i < p.size(); ++i) {
      double reference = 0.0;
      fields >> reference;
      CHECK(relativeError(ours[i], reference) < 1e-15);
    }
  }
  CHECK(adjustP(p, PAdjust::None) == p);
  CHECK(adjustP(std::vector<double>{}, PAdjust::Holm).empty());
  CHECK_THROWS_WITH(adjustP(std::vector<double>{0.5, 1.5}, PAdjust::Holm),
                    "p-value adjustment: p must be in [0, 1], got 1.5");
}

TEST_CASE("estimated marginal means match the one-way model's", "[analysis][comparisons]") {
  const auto chicks = fixtureGroups("data_chickwts", kFeeds);
  const std::vector<MarginalMean> means = marginalMeans(chicks);
  const std::vector<std::string> lines = fixtureLines("emmean_chickwts");
  REQUIRE(means.size() == lines.size());
  for (std::size_t i = 0; i < lines.size(); ++i) {
    std::istringstream fields(lines[i]);
    std::string name;
    std::size_t n = 0;
    double mean = 0.0, se = 0.0, low = 0.0, high = 0.0;
    fields >> name >> n >> mean >> se >> low >> high;
    INFO(name);
    CHECK(means[i].name == name);
    CHECK(means[i].n == n);
    CHECK(relativeError(means[i].mean, mean) < 1e-14);
    CHECK(relativeError(means[i].se, se) < 1e-13);
    CHECK(relativeError(means[i].ciLow, low) < 1e-13);
    CHECK(relativeError(means[i].ciHigh, high) < 1e-13);
    CHECK(means[i].df == 65.0);
  }
}

TEST_CASE("comparisons keep their digits on 1e12-offset data", "[analysis][comparisons]") {
  // NIST-style stress: chickwts shifted by 1e12 (every value still an exact double). The
  // differences, SEs and p-values must be those of the unshifted data.
  const auto plain = fixtureGroups("data_chickwts", kFeeds);
  const auto shifted = fixtureGroups("data_chickwts", kFeeds, 1e12);
  for (const PairwiseMethod method : {PairwiseMethod::Tukey, PairwiseMethod::GamesHowell,
                                      PairwiseMethod::PooledT, PairwiseMethod::WelchT}) {
    INFO(pairwiseMethodName(method));
    const PairwiseComparisons a = pairwiseComparisons(plain, method);
    const PairwiseComparisons b = pairwiseComparisons(shifted, method);
    for (std::size_t i = 0; i < a.pairs.size(); ++i) {
      CHECK(relativeError(b.pairs[i].difference, a.pairs[i].difference) < 1e-12);
      CHECK(relativeError(b.pairs[i].se, a.pairs[i].se) < 1e-10);
      CHECK(relativeError(b.pairs[i].pAdjusted, a.pairs[i].pAdjusted) < 1e-8);
    }
  }
  const std::vector<MarginalMean> a = marginalMeans(plain), b = marginalMeans(shifted);
  for (std::size_t i = 0; i < a.size(); ++i) {
    CHECK(std::abs(b[i].mean - 1e12 - a[i].mean) <= 1.3e-4); // one ulp of 1e12
    CHECK(relativeError(b[i].se, a[i].se) < 1e-10);
  }
}

TEST_CASE("comparisons refuse data without a standard error", "[analysis][comparisons]") {
  const std::vector<Group> flat = {{"a", {1, 1}}, {"b", {2, 2}}};
  CHECK_THROWS_WITH(pairwiseComparisons(flat, PairwiseMethod::Tukey),
                    "pairwise comparisons (tukey): the pooled variance is zero: every group's "
                    "values are identical, so no difference has a standard error");
  const std::vector<Group> single = {{"a", {1, 2, 3}}, {"b", {5}}};
  CHECK_THROWS_WITH(pairwiseComparisons(single, PairwiseMethod::GamesHowell),
                    "pairwise comparisons (games-howell): group 'b' has a single value; each "
                    "group needs at least two for its own variance");
  // One constant group is a ceiling effect, not an error: the Welch df is the other's n - 1.
  const std::vector<Group> ceiling = {{"a", {1, 2, 4}}, {"b", {5, 5, 5, 5}}};
  const PairwiseComparisons gh = pairwiseComparisons(ceiling, PairwiseMethod::GamesHowell);
  CHECK(gh.pairs[0].df == Approx(2.0).epsilon(1e-14));
  CHECK(gh.pairs[0].se == Approx(std::sqrt(7.0 / 3.0 / 3.0)).epsilon(1e-14));
  const std::vector<Group> bothFlat = {{"a", {1, 1}}, {"b", {5, 5}}, {"c", {1, 2}}};
  CHECK_THROWS_WITH(pairwiseComparisons(bothFlat, PairwiseMethod::WelchT),
                    "pairwise comparisons (welch-t): group 'a' and group 'b' both have no "
                    "spread, so their difference has no standard error");
  CHECK_THROWS_WITH(pairwiseComparisons(single, PairwiseMethod::PooledT, PAdjust::Holm, 1.0),
                    "pairwise comparisons (pooled-t): confidence must be in (0, 1), got 1");
  CHECK(pairwiseMethodNamed("games-howell") == PairwiseMethod::GamesHowell);
  CHECK(!pairwiseMethodNamed("scheffe"));
  CHECK(pAdjustNamed("bh") == PAdjust::BenjaminiHochberg);
  CHECK(!pAdjustNamed("BH"));
}

TEST_CASE("eta^2 intervals invert the noncentral F as R's pf and uniroot do",
          "[analysis][comparisons][eta2-interval]") {
  for (const char* label : {"eta2ci_chickwts", "eta2ci_warpbreaks", "eta2ci_weak", "eta2ci_null"}) {
    INFO(label);
    std::istringstream fields(fixtureLines(label).front());
    double f = 0, df1 = 0, df2 = 0, ncpLow = 0, ncpHigh = 0, low = 0, high = 0;
    fields >> f >> df1 >> df2 >> ncpLow >> ncpHigh >> low >> high;
    const EtaSquaredInterval ours = etaSquaredInterval(f, df1, df2);
    // R's noncentral pf (pnbeta) stops its series at an error of 1e-9 in the probability,
    // which moves lambda by about 1e-8 of itself here.
    CHECK(std::abs(ours.ncpLow - ncpLow) <= 5e-8 * std::max(1.0, ncpLow));
    CHECK(std::abs(ours.ncpHigh - ncpHigh) <= 5e-8 * std::max(1.0, ncpHigh));
    CHECK(std::abs(ours.low - low) <= 5e-9);
    CHECK(std::abs(ours.high - high) <= 5e-9);
  }
  // The interval of the chickwts ANOVA holds its sample eta^2 (0.542).
  const EtaSquaredInterval chicks = etaSquaredInterval(15.364799774712539, 5, 65);
  CHECK(chicks.low < 0.542);
  CHECK(chicks.high > 0.542);
  CHECK_THROWS_WITH(etaSquaredInterval(-1, 2, 10),
                    "eta^2 interval at F(2, 10) = -1: F must be finite and >= 0");
  CHECK_THROWS_WITH(etaSquaredInterval(2, 2, 10, 0.0),
                    "eta^2 interval at F(2, 10) = 2: confidence must be in (0, 1), got 0");
}

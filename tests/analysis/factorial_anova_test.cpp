// The factorial ANOVA against R 4.2.2's afex::aov_car / car::Anova (Type II and III):
// data/factorial_anova.R wrote data/factorial_anova_r.txt, each dataset's units and every
// effect's numbers.
#include "depthcue/analysis/anova.hpp"
#include "depthcue/analysis/factorial_anova.hpp"
#include "depthcue/analysis/rm_anova.hpp"
#include "depthcue/core/error.hpp"

#include <algorithm>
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
    std::filesystem::path(DEPTHCUE_SOURCE_DIR) / "tests/analysis/data/factorial_anova_r.txt";

struct Reference {
  double df1, df2, ss, ssError, f, p, ges, pes;
  std::optional<double> gg, ggP, hf, hfP, w, wPCar, wPAnderson;
};

struct Dataset {
  FactorialDesign design;
  FactorialData data;
  // type (2 or 3) -> effect name -> numbers
  std::map<int, std::map<std::string, Reference>> effects;
};

std::optional<double> optionalField(std::istringstream& in) {
  std::string text;
  in >> text;
  if (text == "NA") {
    return std::nullopt;
  }
  return std::stod(text);
}

void parseFactors(std::istringstream& in, std::vector<std::string>& names,
                  std::vector<std::size_t>& levels, const std::string& stop) {
  for (std::string word; in >> word && word != stop;) {
    const std::size_t colon = word.find(':');
    if (colon == std::string::npos || colon + 1 == word.size()) {
      continue; // "within :" with no factors
    }
    names.push_back(word.substr(0, colon));
    levels.push_back(std::stoul(word.substr(colon + 1)));
  }
}

std::map<std::string, Dataset> datasets() {
  std::map<std::string, Dataset> out;
  std::ifstream in(kFixture);
  REQUIRE(in);
  Dataset* current = nullptr;
  for (std::string line; std::getline(in, line);) {
    std::istringstream fields(line);
    std::string kind;
    fields >> kind;
    if (kind == "dataset") {
      std::string label, word;
      fields >> label >> word; // "between"
      current = &out[label];
      parseFactors(fields, current->design.betweenNames, current->design.betweenLevels, "within");
      parseFactors(fields, current->design.withinNames, current->design.withinLevels, "");
    } else if (kind == "unit") {
      std::vector<std::size_t> between(current->design.betweenLevels.size());
      for (std::size_t& level : between) {
        fields >> level;
      }
      std::vector<double> values;
      for (double v = 0.0; fields >> v;) {
        values.push_back(v);
      }
      current->data.between.push_back(between);
      current->data.values.push_back(values);
    } else if (kind == "effect") {
      std::string label, name;
      int type = 0;
      fields >> label >> type >> name;
      Reference r{};
      fields >> r.df1 >> r.df2 >> r.ss >> r.ssError >> r.f >> r.p >> r.ges >> r.pes;
      r.gg = optionalField(fields);
      r.ggP = optionalField(fields);
      r.hf = optionalField(fields);
      r.hfP = optionalField(fields);
      r.w = optionalField(fields);
      r.wPCar = optionalField(fields);
      r.wPAnderson = optionalField(fields);
      out.at(label).effects[type][name] = r;
    }
  }
  return out;
}

void checkDataset(const Dataset& set, int typeNumber) {
  const SumOfSquaresType type = typeNumber == 2 ? SumOfSquaresType::II : SumOfSquaresType::III;
  const FactorialAnova a = factorialAnova(set.design, set.data, type);
  const auto& refs = set.effects.at(typeNumber);
  REQUIRE(a.effects.size() == refs.size());
  for (const FactorialEffect& e : a.effects) {
    const std::string name = effectName(e, set.design);
    INFO(name << " type " << typeNumber);
    const Reference& r = refs.at(name);
    CHECK(e.df1 == r.df1);
    CHECK(e.df2 == r.df2);
    CHECK(e.ss == Approx(r.ss).epsilon(1e-11));
    CHECK(e.ssError == Approx(r.ssError).epsilon(1e-12));
    CHECK(e.f == Approx(r.f).epsilon(1e-11));
    CHECK(e.p == Approx(r.p).epsilon(1e-9));
    CHECK(e.generalizedEta2 == Approx(r.ges).epsilon(1e-11));
    CHECK(e.partialEta2 == Approx(r.pes).epsilon(1e-11));
    REQUIRE(e.ggEpsilon.has_value() == r.gg.has_value());
    if (r.gg) {
      CHECK(*e.ggEpsilon == Approx(*r.gg).epsilon(1e-11));
      // F tails at non-integer df: Boost's and R's agree to about 1e-10 there.
      CHECK(*e.ggP == Approx(*r.ggP).epsilon(1e-9));
      CHECK(*e.hfEpsilon == Approx(*r.hf).epsilon(1e-11));
      CHECK(*e.hfP == Approx(*r.hfP).epsilon(1e-9));
      CHECK(*e.mauchlyW == Approx(*r.w).epsilon(1e-10));
      REQUIRE(e.mauchlyP);
      CHECK(*e.mauchlyP == Approx(*r.wPAnderson).epsilon(1e-10));
      // car's own p differs only through its second-order term: by 1.7e-3 for obk's
      // phase:hour (8 contrasts of 15 cells), by nothing where d_T ≤ 2.
      CHECK(std::abs(*e.mauchlyP - *r.wPCar) < 2e-3);
    }
  }
}

} // namespace

TEST_CASE("mixed ANOVA (2 between x 2 within, unbalanced) equals afex and car, Type II and III") {
  const auto sets = datasets();
  const Dataset& obk = sets.at("obk");
  REQUIRE(obk.data.values.size() == 16);
  checkDataset(obk, 3);
  checkDataset(obk, 2);
}

TEST_CASE("between-subjects factorial ANOVA (Moore, unbalanced) equals car, Type II and III") {
  const auto sets = datasets();
  const Dataset& moore = sets.at("moore");
  REQUIRE(moore.data.values.size() == 45);
  checkDataset(moore, 3);
  checkDataset(moore, 2);
  // Partial omega^2 from its textbook formula on car's sums of squares.
  const FactorialAnova a = factorialAnova(moore.design, moore.data, SumOfSquaresType::III);
  for (const FactorialEffect& e : a.effects) {
    REQUIRE(e.partialOmega2);
    const double ms = e.ssError / e.df2;
    CHECK(*e.partialOmega2 == Approx((e.ss - e.df1 * ms) / (e.ss + (45.0 - e.df1) * ms)));
    REQUIRE(e.partialEta2Interval);
    CHECK(e.partialEta2Interval->low <= e.partialEta2);
  }
}

TEST_CASE("three between factors with a within factor equal afex, Type II and III") {
  const auto sets = datasets();
  const Dataset& set = sets.at("three_between");
  checkDataset(set, 3);
  checkDataset(set, 2);
}

TEST_CASE("with balanced between cells Type II and Type III agree") {
  // obk's first twelve subjects, four per treatment, two of each gender: balanced.
  const Dataset obk = datasets().at("obk");
  FactorialData balanced;
  std::map<std::pair<std::size_t, std::size_t>, int> count;
  for (std::size_t u = 0; u < obk.data.values.size(); ++u) {
    const auto key = std::make_pair(obk.data.between[u][0], obk.data.between[u][1]);
    if (count[key]++ < 2) {
      balanced.between.push_back(obk.data.between[u]);
      balanced.values.push_back(obk.data.values[u]);
    }
  }
  REQUIRE(balanced.values.size() == 12);
  const FactorialAnova two = factorialAnova(obk.design, balanced, SumOfSquaresType::II);
  const FactorialAnova three = factorialAnova(obk.design, balanced, SumOfSquaresType::III);
  REQUIRE(two.effects.size() == three.effects.size());
  for (std::size_t i = 0; i < two.effects.size(); ++i) {
    CHECK(two.effects[i].ss == Approx(three.effects[i].ss).epsilon(1e-12).margin(1e-12));
  }
}

TEST_CASE("the factorial ANOVA reduces to the one-way and the one-way repeated-measures ANOVA") {
  const std::vector<std::vector<double>> y = {{45, 50, 55}, {42, 42, 45}, {36, 41, 43},
                                              {39, 35, 40}, {51, 55, 59}, {44, 49, 56}};
  const RmAnova rm = rmAnova(y);
  const FactorialAnova within =
      factorialAnova({{}, {"cond"}, {}, {3}}, {std::vector<std::vector<std::size_t>>(6), y},
                     SumOfSquaresType::III);
  REQUIRE(within.effects.size() == 1);
  const FactorialEffect& e = within.effects[0];
  CHECK(e.f == Approx(rm.f).epsilon(1e-13));
  CHECK(e.ss == Approx(rm.ssCondition).epsilon(1e-13));
  CHECK(within.ssBetweenError == Approx(rm.ssSubjects).epsilon(1e-13));
  CHECK(e.generalizedEta2 == Approx(rm.generalizedEta2).epsilon(1e-13));
  CHECK(*e.ggEpsilon == Approx(*rm.ggEpsilon).epsilon(1e-13));
  CHECK(*e.hfEpsilon == Approx(*rm.hfEpsilon).epsilon(1e-13));
  CHECK(*e.mauchlyP == Approx(*rm.mauchlyP).epsilon(1e-13));

  // One between factor, unequal groups: the one-way ANOVA.
  const std::vector<Group> groups = {
      {"a", {3.1, 4.2, 5.0}}, {"b", {6.5, 7.1}}, {"c", {2.2, 2.9, 3.3, 4.4}}};
  FactorialData data;
  for (std::size_t g = 0; g < groups.size(); ++g) {
    for (const double v : groups[g].values) {
      data.between.push_back({g});
      data.values.push_back({v});
    }
  }
  const FactorialAnova between = factorialAnova({{"g"}, {}, {3}, {}}, data, SumOfSquaresType::II);
  const OneWayAnova oneWay = oneWayAnova(groups);
  REQUIRE(between.effects.size() == 1);
  CHECK(between.effects[0].f == Approx(oneWay.f).epsilon(1e-13));
  CHECK(between.effects[0].ss == Approx(oneWay.ssBetween).epsilon(1e-13));
  CHECK(*between.effects[0].partialOmega2 == Approx(oneWay.omega2).epsilon(1e-12));
}

TEST_CASE("the factorial ANOVA keeps every digit under a 1e12 offset") {
  // obk's values are small integers, so 1e12 + value is exact: a stable computation gives the
  // same numbers; normal equations on raw values would keep about four digits.
  Dataset obk = datasets().at("obk");
  const FactorialAnova plain = factorialAnova(obk.design, obk.data, SumOfSquaresType::III);
  for (auto& unit : obk.data.values) {
    for (double& v : unit) {
      v += 1e12;
    }
  }
  const FactorialAnova offset = factorialAnova(obk.design, obk.data, SumOfSquaresType::III);
  for (std::size_t i = 0; i < plain.effects.size(); ++i) {
    CHECK(offset.effects[i].f == Approx(plain.effects[i].f).epsilon(1e-12));
  }
}

TEST_CASE("factorial ANOVA refuses designs it cannot test, naming why") {
  const FactorialDesign design{{"a", "b"}, {}, {2, 2}, {}};
  // Cell a = 2, b = 2 is empty.
  const FactorialData missingCell{{{0, 0}, {0, 0}, {0, 1}, {0, 1}, {1, 0}, {1, 0}},
                                  {{1}, {2}, {3}, {4}, {5}, {7}}};
  CHECK_THROWS_MATCHES(factorialAnova(design, missingCell, SumOfSquaresType::III), DomainError,
                       Catch::Message("factorial ANOVA: the between cell a = level 2, b = level 2 "
                                      "has no units"));
  const FactorialData fourUnits{{{0, 0}, {0, 1}, {1, 0}, {1, 1}}, {{1}, {2}, {3}, {4}}};
  CHECK_THROWS_MATCHES(factorialAnova(design, fourUnits, SumOfSquaresType::III), DomainError,
                       Catch::Message("factorial ANOVA: 4 units leave no residual degrees of "
                                      "freedom for 4 between-model parameters"));
  CHECK_THROWS_MATCHES(
      factorialAnova({{"a"}, {}, {1}, {}}, {{{0}, {0}}, {{1}, {2}}}, SumOfSquaresType::III),
      DomainError,
      Catch::Message("factorial ANOVA: factor 'a' has 1 level; a factor needs at "
                     "least two"));
  // Every subject differs between the within levels by the same amounts.
  CHECK_THROWS_MATCHES(
      factorialAnova({{}, {"w"}, {}, {3}}, {{{}, {}, {}}, {{1, 2, 4}, {2, 3, 5}, {7, 8, 10}}},
                     SumOfSquaresType::III),
      DomainError,
      Catch::Message("factorial ANOVA: the error term of w is zero (the data have no residual "
                     "variation there), so F is undefined"));
  CHECK_THROWS_MATCHES(
      factorialAnova({{}, {"w"}, {}, {2}}, {{{}, {}}, {{1, 2}, {2, NAN}}}, SumOfSquaresType::III),
      DomainError,
      Catch::Message("factorial ANOVA: unit 2 has a value that is not finite "
                     "(nan)"));
}

namespace {

// factorial_means_r.txt: "mean" and "pair" lines of emmeans on the same datasets.
struct EmmReference {
  std::vector<std::vector<double>> means; // per level: emmean SE df lower upper
  std::map<std::string, std::vector<std::vector<double>>> pairs; // adjust -> estimate SE df t p
};

std::map<std::string, EmmReference> emmReferences() {
  std::map<std::string, EmmReference> out;
  std::ifstream in(std::filesystem::path(DEPTHCUE_SOURCE_DIR) /
                   "tests/analysis/data/factorial_means_r.txt");
  REQUIRE(in);
  for (std::string line; std::getline(in, line);) {
    std::istringstream fields(line);
    std::string kind, label, factor, name;
    fields >> kind >> label >> factor;
    std::vector<double> numbers;
    std::string adjust;
    if (kind == "pair") {
      fields >> adjust;
    }
    fields >> name;
    for (double v = 0.0; fields >> v;) {
      numbers.push_back(v);
    }
    EmmReference& ref = out[label + " " + factor];
    if (kind == "mean") {
      ref.means.push_back(numbers);
    } else {
      ref.pairs[adjust].push_back(numbers);
    }
  }
  return out;
}

void checkMeans(const Dataset& set, const std::string& label, const std::string& factor,
                const EmmReference& ref) {
  const auto& names = set.design.withinNames;
  const bool within = std::find(names.begin(), names.end(), factor) != names.end();
  const auto& pool = within ? names : set.design.betweenNames;
  const auto index =
      static_cast<std::size_t>(std::find(pool.begin(), pool.end(), factor) - pool.begin());
  const std::map<std::string, EmmAdjust> adjusts = {{"tukey", EmmAdjust::Tukey},
                                                    {"holm", EmmAdjust::Holm},
                                                    {"bonferroni", EmmAdjust::Bonferroni},
                                                    {"BH", EmmAdjust::BenjaminiHochberg},
                                                    {"none", EmmAdjust::None}};
  for (const auto& [adjust, pairs] : ref.pairs) {
    const FactorialMeans m =
        factorialMeans(set.design, set.data, within, index, adjusts.at(adjust));
    INFO(label << " " << factor << " " << adjust);
    REQUIRE(m.levels.size() == ref.means.size());
    for (std::size_t i = 0; i < m.levels.size(); ++i) {
      CHECK(m.levels[i].mean == Approx(ref.means[i][0]).epsilon(1e-13));
      CHECK(m.levels[i].se == Approx(ref.means[i][1]).epsilon(1e-12));
      CHECK(m.levels[i].df == ref.means[i][2]);
      CHECK(m.levels[i].ciLow == Approx(ref.means[i][3]).epsilon(1e-12));
      CHECK(m.levels[i].ciHigh == Approx(ref.means[i][4]).epsilon(1e-12));
    }
    REQUIRE(m.pairs.size() == pairs.size());
    for (std::size_t i = 0; i < pairs.size(); ++i) {
      CHECK(m.pairs[i].estimate == Approx(pairs[i][0]).epsilon(1e-12));
      CHECK(m.pairs[i].se == Approx(pairs[i][1]).epsilon(1e-12));
      CHECK(m.pairs[i].t == Approx(pairs[i][3]).epsilon(1e-12));
      // R's ptukey loses digits in the tail (6e-5 relative at p = 1.4e-5 here; ours holds
      // 1e-12 against 20-digit quadrature, studentized_range_test.cpp); its t tails and
      // p.adjust keep all of theirs.
      CHECK(m.pairs[i].pAdjusted == Approx(pairs[i][4]).epsilon(adjust == "tukey" ? 1e-4 : 1e-12));
    }
  }
}

} // namespace

TEST_CASE("estimated marginal means and pairwise comparisons equal emmeans on afex's model") {
  const auto sets = datasets();
  const auto refs = emmReferences();
  for (const char* factor : {"phase", "hour", "treatment", "gender"}) {
    checkMeans(sets.at("obk"), "obk", factor, refs.at(std::string("obk ") + factor));
  }
  checkMeans(sets.at("moore"), "moore", "fcategory", refs.at("moore fcategory"));
}

TEST_CASE("estimated marginal means keep their digits under a 1e12 offset") {
  // obk's values are small integers, so 1e12 + value is exact; the means move by 1e12 (to the
  // ulp there, 1.2e-4) and the SEs and t do not move at all.
  Dataset obk = datasets().at("obk");
  const FactorialMeans plain = factorialMeans(obk.design, obk.data, true, 0, EmmAdjust::Tukey);
  for (auto& unit : obk.data.values) {
    for (double& v : unit) {
      v += 1e12;
    }
  }
  const FactorialMeans offset = factorialMeans(obk.design, obk.data, true, 0, EmmAdjust::Tukey);
  for (std::size_t i = 0; i < plain.levels.size(); ++i) {
    CHECK(offset.levels[i].mean - 1e12 == Approx(plain.levels[i].mean).margin(2.5e-4));
    CHECK(offset.levels[i].se == Approx(plain.levels[i].se).epsilon(1e-12));
  }
  for (std::size_t i = 0; i < plain.pairs.size(); ++i) {
    CHECK(offset.pairs[i].t == Approx(plain.pairs[i].t).epsilon(1e-12));
  }
}

TEST_CASE("the factorial ANOVA takes data spanning 1e155 without overflow") {
  // Moore's conformity scores times 1e150: the squares would pass 1e308; F, p and the effect
  // sizes are ratios and do not change, the sums of squares scale by 1e300.
  Dataset moore = datasets().at("moore");
  const FactorialAnova plain = factorialAnova(moore.design, moore.data, SumOfSquaresType::III);
  for (auto& unit : moore.data.values) {
    for (double& v : unit) {
      v *= 1e150;
    }
  }
  const FactorialAnova huge = factorialAnova(moore.design, moore.data, SumOfSquaresType::III);
  for (std::size_t i = 0; i < plain.effects.size(); ++i) {
    CHECK(huge.effects[i].f == Approx(plain.effects[i].f).epsilon(1e-12));
    CHECK(huge.effects[i].partialEta2 == Approx(plain.effects[i].partialEta2).epsilon(1e-12));
    CHECK(huge.effects[i].ss / 1e300 == Approx(plain.effects[i].ss).epsilon(1e-12));
  }
}

// Likelihood-ratio tests of psychometric functions across groups, against R 4.2.2's glm on
// the same counts (with guess and lapse 0 each model is a binomial GLM; see
// data/psychometric_comparison.R).
#include "depthcue/analysis/psychometric.hpp"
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

const std::filesystem::path kFixture = std::filesystem::path(DEPTHCUE_SOURCE_DIR) /
                                       "tests/analysis/data/psychometric_comparison_r.txt";

struct Case {
  std::vector<std::vector<LevelCount>> groups;
  std::map<std::string, double> result;
};

std::map<std::string, Case> cases() {
  std::map<std::string, Case> out;
  std::ifstream in(kFixture);
  REQUIRE(in);
  for (std::string line; std::getline(in, line);) {
    std::istringstream fields(line);
    std::string kind, label;
    fields >> kind >> label;
    if (kind == "group") {
      std::size_t g = 0;
      LevelCount c;
      fields >> g >> c.level >> c.correct >> c.total;
      auto& groups = out[label].groups;
      groups.resize(std::max(groups.size(), g + 1));
      groups[g].push_back(c);
    } else if (kind == "result") {
      std::string key;
      double value = 0.0;
      while (fields >> key >> value) {
        out[label].result[key] = value;
      }
    }
  }
  return out;
}

void check(const Case& c, PsychometricShape shape) {
  PsychometricOptions o;
  o.shape = shape;
  o.guess = 0.0;
  o.lapse = 0.0;
  const PsychometricComparison r = comparePsychometric(c.groups, o);
  // glm's IRLS to 1e-14 and optimize to 1e-12: the maxima agree to about 1e-10 relative.
  CHECK(r.logLikSeparate == Approx(c.result.at("separate")).epsilon(1e-10));
  CHECK(r.logLikEqualThreshold == Approx(c.result.at("threshold")).epsilon(1e-10));
  CHECK(r.logLikEqualSlope == Approx(c.result.at("slope")).epsilon(1e-10));
  CHECK(r.logLikIdentical == Approx(c.result.at("identical")).epsilon(1e-10));
  CHECK(r.commonThreshold == Approx(c.result.at("common_threshold")).epsilon(1e-6));
  const double k = static_cast<double>(c.groups.size());
  CHECK(r.equalThreshold.df == k - 1.0);
  CHECK(r.identical.df == 2.0 * (k - 1.0));
  CHECK(r.equalThreshold.chiSquare ==
        Approx(2.0 * (c.result.at("separate") - c.result.at("threshold"))).epsilon(1e-8));
}

} // namespace

TEST_CASE("equal thresholds and slopes across groups: likelihood ratios as R's glm, Gauss") {
  check(cases().at("gauss"), PsychometricShape::Gauss);
}

TEST_CASE("equal thresholds and slopes across groups: logistic and Weibull as glm") {
  const auto all = cases();
  check(all.at("logistic"), PsychometricShape::Logistic);
  check(all.at("weibull"), PsychometricShape::Weibull);
}

TEST_CASE("psychometric comparison refuses free asymptotes and a single group") {
  const auto all = cases();
  PsychometricOptions o;
  o.guess = 0.0;
  CHECK_THROWS_MATCHES(comparePsychometric(std::span(all.at("gauss").groups).first(1), o),
                       DomainError,
                       Catch::Message("psychometric comparison: needs at least two groups, got "
                                      "1"));
  o.lapseFree = true;
  CHECK_THROWS_MATCHES(comparePsychometric(all.at("gauss").groups, o), DomainError,
                       Catch::Message("psychometric comparison: the guess and lapse rates must "
                                      "be fixed (the tests compare thresholds and slopes at the "
                                      "same asymptotes)"));
  // A separable group has no converged fit to compare with.
  std::vector<std::vector<LevelCount>> separable = {{{1, 0, 10}, {2, 0, 10}, {3, 10, 10}},
                                                    {{1, 2, 10}, {2, 5, 10}, {3, 8, 10}}};
  o.lapseFree = false;
  CHECK_THROWS_WITH(comparePsychometric(separable, o),
                    Catch::StartsWith("psychometric comparison: group 1: its own fit did not "
                                      "converge"));
}

TEST_CASE("psychometric comparison keeps its digits with levels offset by 1e6") {
  // Levels 1e6 + 5 ... 1e6 + 60 are exact; the likelihoods cannot change and the common
  // threshold moves by 1e6.
  Case c = cases().at("gauss");
  PsychometricOptions o;
  o.guess = 0.0;
  const PsychometricComparison plain = comparePsychometric(c.groups, o);
  for (auto& group : c.groups) {
    for (LevelCount& count : group) {
      count.level += 1e6;
    }
  }
  const PsychometricComparison shifted = comparePsychometric(c.groups, o);
  CHECK(shifted.logLikEqualThreshold == Approx(plain.logLikEqualThreshold).epsilon(1e-9));
  CHECK(shifted.logLikEqualSlope == Approx(plain.logLikEqualSlope).epsilon(1e-9));
  CHECK(shifted.logLikIdentical == Approx(plain.logLikIdentical).epsilon(1e-9));
  CHECK(shifted.commonThreshold - 1e6 == Approx(plain.commonThreshold).epsilon(1e-6));
}

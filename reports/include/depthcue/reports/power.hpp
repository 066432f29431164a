#pragma once

// The answers of `depthcue stats power` and `stats binomial`: the power of a balanced one-way
// ANOVA or the n per group it needs, and the exact binomial test, with their text.

#include "depthcue/analysis/tests.hpp"
#include "depthcue/reports/json_layout.hpp"

#include <cstddef>
#include <optional>
#include <string>

namespace depthcue::reports {

// Cohen's f taken from an observed one-way ANOVA's F(df1, df2).
struct AnovaEffect {
  double f = 0.0, df1 = 0.0, df2 = 0.0;
  double eta2 = 0.0; // partial eta^2 = F df1 / (F df1 + df2)
  double cohenF = 0.0;
};
// Throws DomainError for an F or df the formula does not admit.
AnovaEffect effectFromAnova(double f, double df1, double df2);

struct PowerReport {
  double cohenF = 0.0;
  std::optional<AnovaEffect> from; // set when the effect came from an observed ANOVA
  std::size_t groups = 0;
  double alpha = 0.05;
  std::optional<double> wantedPower; // set: the n per group for this power was asked for
  std::size_t perGroup = 0;
  double power = 0.0; // at perGroup
};

// The power of `groups` groups of `perGroup`, or the smallest n per group reaching
// `wantedPower`; DomainError for what analysis::anovaPower / anovaSampleSize refuse.
PowerReport powerAtN(double cohenF, double alpha, std::size_t groups, std::size_t perGroup);
PowerReport nForPower(double cohenF, double alpha, std::size_t groups, double wantedPower);

// "effect: ...", "design: ..." and the answer, one line each; power to 7 significant digits
// (as R prints it).
std::string powerText(const PowerReport& report);
// The same numbers at full precision (`depthcue stats power --format json`; keys in
// docs/analyze-json.md).
Json toJson(const PowerReport& report);

struct BinomialReport {
  std::string alternative; // as the user named it: two-sided, greater, less
  double confidence = 0.95;
  analysis::BinomialTest test;
};
// The test, the p-value (17 digits) and the interval (7 significant digits, as R prints it).
std::string binomialText(const BinomialReport& report);
Json toJson(const BinomialReport& report);

} // namespace depthcue::reports

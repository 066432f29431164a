#pragma once

// The one-way analysis of `depthcue analyze --dv COLUMN --factor COLUMN`: group descriptives,
// the ANOVA table and, when asked, Welch's ANOVA and the Levene and Brown-Forsythe tests.

#include "depthcue/analysis/anova.hpp"
#include "depthcue/analysis/comparisons.hpp"
#include "depthcue/analysis/descriptives.hpp"
#include "depthcue/analysis/variance_tests.hpp"
#include "depthcue/reports/format.hpp"
#include "depthcue/reports/json_layout.hpp"
#include "depthcue/reports/row_source.hpp"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace depthcue::reports {

// The tests beyond the ANOVA.
struct TestChoice {
  bool welch = false, levene = false, brownForsythe = false;
  bool all = false; // with 'all', a test the data do not admit is noted instead of failing
  // Comparisons of every pair of levels (with the estimated marginal means), when asked; the
  // adjustment applies to the t methods.
  std::optional<analysis::PairwiseMethod> postHoc;
  analysis::PAdjust adjust = analysis::PAdjust::Holm;
};

// "anova", "welch", "levene", "brown-forsythe" or "all"; nullopt for anything else.
std::optional<TestChoice> testChoiceNamed(std::string_view name);

struct OneWayReport {
  std::string dv, factor;
  RowSource source;
  std::size_t excludedMissing = 0;                 // rows whose dv or factor cell is empty or NA
  std::vector<analysis::GroupDescriptives> groups; // in order of first appearance
  analysis::OneWayAnova anova;
  std::optional<analysis::WelchAnova> welch;
  std::optional<analysis::VarianceTest> levene, brownForsythe;
  // The 95 % interval of the population eta^2; empty when F is infinite (no residual spread).
  std::optional<analysis::EtaSquaredInterval> eta2Interval;
  std::vector<analysis::MarginalMean> marginalMeans; // with a post-hoc choice
  std::optional<analysis::PairwiseComparisons> comparisons;
  std::vector<std::string> notes; // why a test of 'all' was not computed
};

// Groups the `dv` values of the selected rows by `factor`. Throws InputError for unknown
// columns, no rows, a non-numeric dv cell (located in its file and line), a level left
// without values or fewer than two levels; DomainError when the data admit no ANOVA (or a
// chosen test, unless choice.all).
OneWayReport oneWayReport(const results::Table& table, const std::string& dv,
                          const std::string& factor, const std::vector<results::RowFilter>& filters,
                          const TestChoice& choice);

// The keys of docs/analyze-json.md, in its order.
Json toJson(const OneWayReport& report);
std::string render(const OneWayReport& report, Format format);

} // namespace depthcue::reports

#pragma once

// The psychometric fits of `depthcue analyze --fit psychometric`: one maximum-likelihood fit
// per --by group, to trial rows (level, 0/1 correct) or count rows (level, correct, total).

#include "depthcue/analysis/psychometric.hpp"
#include "depthcue/analysis/rm_anova.hpp"
#include "depthcue/analysis/t_tests.hpp"
#include "depthcue/reports/format.hpp"
#include "depthcue/reports/json_layout.hpp"
#include "depthcue/reports/row_source.hpp"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace depthcue::reports {

// "gauss", "logistic", "weibull".
std::string_view shapeName(analysis::PsychometricShape shape);
std::optional<analysis::PsychometricShape> shapeNamed(std::string_view name);

struct FitRequest {
  std::string level, correct;
  std::optional<std::string> total; // with it, `correct` counts the correct trials of a row
  std::optional<std::string> by;
  analysis::PsychometricOptions options;
  // Likelihood-ratio tests of equal thresholds, equal slopes and identical functions across
  // the --by groups (analysis::comparePsychometric); needs --by and fixed asymptotes.
  bool compare = false;
  // --per-subject COLUMN (with --by): one fit per subject and group, then the thresholds
  // compared across the groups within subjects: a paired t-test for two groups, the one-way
  // repeated-measures ANOVA for more.
  std::optional<std::string> perSubject;
};

// The per-subject thresholds and their within-subject test.
struct SubjectThresholds {
  std::vector<std::string> groups;   // the --by levels, in report order
  std::vector<std::string> subjects; // those with a converged fit and a threshold in every group
  std::vector<std::vector<double>> thresholds; // [subject][group]
  std::vector<std::string> excluded;           // "S03 (group 'b': no trials)" and the like
  std::optional<analysis::TTestResult> paired; // two groups
  std::optional<analysis::RmAnova> rm;         // three or more
};

struct GroupFit {
  std::string group; // the --by level, or "all"
  analysis::PsychometricFit fit;
  std::vector<analysis::LevelCount> counts; // the data fitted (for plots)
};

struct FitReport {
  FitRequest request;
  RowSource source;
  std::size_t excludedMissing = 0; // rows with an empty or NA level, correct, total or group
  std::vector<GroupFit> fits;      // in order of first appearance
  std::optional<analysis::PsychometricComparison> comparison;
  std::optional<SubjectThresholds> perSubject;
};

// Fits every group of the selected rows. Throws InputError for unknown columns, no rows, a
// cell that is not a 0/1 answer or a whole count (located in its file and line) or a group
// left without trials, or --compare without --by; DomainError "group 'a': ..." when a
// group's data admit no fit (with --compare: no converged fit).
FitReport fitReport(const results::Table& table, const FitRequest& request,
                    const std::vector<results::RowFilter>& filters);

// The keys of docs/analyze-json.md, in its order.
Json toJson(const FitReport& report);
std::string render(const FitReport& report, Format format);

} // namespace depthcue::reports

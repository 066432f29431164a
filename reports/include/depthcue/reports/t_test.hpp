#pragma once

// `depthcue analyze FILE... --t-test one-sample|paired|student|welch`: a t-test of the --dv
// column with its effect sizes (analysis/t_tests.hpp), from pooled result rows.
//
// one-sample: every kept value against --mu. student / welch: the two levels of --factor, in
// order of first appearance (first − second). paired: the two levels of --factor within each
// --subject; a subject's trials at one level are averaged first (said in the output), and a
// subject without both levels is an error naming it.

#include "depthcue/analysis/t_tests.hpp"
#include "depthcue/reports/format.hpp"
#include "depthcue/reports/json_layout.hpp"
#include "depthcue/reports/row_source.hpp"
#include "depthcue/results/table.hpp"

#include <optional>
#include <string>
#include <vector>

namespace depthcue::reports {

std::optional<analysis::TTestKind> tTestKindNamed(std::string_view name);
std::string_view tTestKindName(analysis::TTestKind kind); // "one-sample", "paired", ...

struct TTestRequest {
  analysis::TTestKind kind = analysis::TTestKind::Welch;
  std::string dv;
  std::optional<std::string> factor;  // two-sample and paired
  std::optional<std::string> subject; // paired
  double mu = 0.0;                    // one-sample
  double confidence = 0.95;
};

struct TTestReport {
  TTestRequest request;
  RowSource source;
  std::size_t excludedMissing = 0;
  std::vector<std::string> levels; // the factor's two levels (first − second)
  std::size_t aggregatedRows = 0;  // paired: rows averaged into the subjects' cell means
  analysis::TTestResult result;
};

// Throws InputError for unknown columns, a factor without exactly two levels, a paired
// subject missing a level (naming the subject and level), and the analysis's DomainErrors.
TTestReport tTestReport(const results::Table& table, const TTestRequest& request,
                        const std::vector<results::RowFilter>& filters);

Json toJson(const TTestReport& report);
std::string render(const TTestReport& report, Format format);
// The APA-style line, e.g. "t(17.78) = -1.86, p = .079, d = -0.83 [-1.74, 0.10]".
std::string apaLine(const TTestReport& report);

} // namespace depthcue::reports

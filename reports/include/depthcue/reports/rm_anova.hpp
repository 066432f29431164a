#pragma once

// `depthcue analyze FILE... --dv COLUMN --within COLUMN --subject COLUMN`: the one-way
// repeated-measures ANOVA (analysis/rm_anova.hpp) on each subject's mean of --dv at each
// level of the within-subject factor.

#include "depthcue/analysis/rm_anova.hpp"
#include "depthcue/reports/format.hpp"
#include "depthcue/reports/json_layout.hpp"
#include "depthcue/reports/row_source.hpp"
#include "depthcue/results/table.hpp"

#include <string>
#include <vector>

namespace depthcue::reports {

struct RmAnovaRequest {
  std::string dv, within, subject;
};

struct RmAnovaReport {
  RmAnovaRequest request;
  RowSource source;
  std::size_t excludedMissing = 0;
  std::vector<std::string> levels;
  std::size_t aggregatedRows = 0; // rows averaged into subject means (0: one row each)
  analysis::RmAnova anova;
};

// Throws InputError for unknown columns, fewer than two levels, a subject missing a level
// (naming both), and the analysis's DomainErrors.
RmAnovaReport rmAnovaReport(const results::Table& table, const RmAnovaRequest& request,
                            const std::vector<results::RowFilter>& filters);

Json toJson(const RmAnovaReport& report);
std::string render(const RmAnovaReport& report, Format format);
// "F(2, 10) = 12.53, p = .002, generalized eta^2 = .17".
std::string apaLine(const RmAnovaReport& report);

} // namespace depthcue::reports

#pragma once

// `depthcue analyze FILE... --crosstab ROWS,COLUMNS`: the counts of the selected rows by the
// levels of two columns, Pearson's chi-squared test of independence, Fisher's exact test
// and, for a 2 x 2 table, the difference of the two rows' proportions of the last column
// level (prop.test's interval) - e.g. correct (0, 1) by display.

#include "depthcue/analysis/categorical.hpp"
#include "depthcue/reports/format.hpp"
#include "depthcue/reports/json_layout.hpp"
#include "depthcue/reports/row_source.hpp"
#include "depthcue/results/table.hpp"

#include <optional>
#include <string>
#include <vector>

namespace depthcue::reports {

struct CrosstabRequest {
  std::string rows, columns; // the two columns whose levels index the table
  bool yates = true;         // Yates's continuity correction of 2 x 2 tables
};

struct CrosstabReport {
  CrosstabRequest request;
  RowSource source;
  std::size_t excludedMissing = 0;
  // Levels sorted numerically when every level is a finite number (as R's table() sorts a
  // numeric column), otherwise by their bytes (R's table() uses the locale's collation).
  std::vector<std::string> rowLevels, columnLevels;
  analysis::CountTable counts;
  analysis::ChiSquareTest chiSquare;
  std::optional<analysis::FisherExactTest> fisher;
  std::string fisherNote; // why Fisher's test was not computed (too many tables to enumerate)
  std::optional<analysis::TwoProportionTest> proportions; // 2 x 2 only
  bool tabulated = false; // the counts were given (depthcue stats crosstab), not counted
};

// Throws InputError for unknown columns, fewer than two levels of either column, and the
// analysis's DomainErrors (a level left without counts cannot happen: every level has a row).
CrosstabReport crosstabReport(const results::Table& table, const CrosstabRequest& request,
                              const std::vector<results::RowFilter>& filters);

// The same tests on counts already tabulated (`depthcue stats crosstab`): rows and columns
// named by `rowLevels` and `columnLevels`. Throws DomainError for a table smaller than 2 x 2,
// ragged rows or names that do not fit, and the analysis's DomainErrors (an empty row or
// column, no counts).
CrosstabReport crosstabFromCounts(const analysis::CountTable& counts,
                                  std::vector<std::string> rowLevels,
                                  std::vector<std::string> columnLevels, bool yates);

Json toJson(const CrosstabReport& report);
std::string render(const CrosstabReport& report, Format format);

} // namespace depthcue::reports

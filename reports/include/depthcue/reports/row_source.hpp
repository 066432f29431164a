#pragma once

// What every report over result files says about its input: the files pooled, the --where
// filters and how many rows they kept.

// format.hpp before json_layout.hpp: Format::Json is declared before the type Json, so the
// enumerator does not shadow it (-Wshadow).
#include "depthcue/reports/format.hpp"
#include "depthcue/reports/json_layout.hpp"
#include "depthcue/results/row_selection.hpp"
#include "depthcue/results/table.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace depthcue::reports {

struct RowSource {
  std::vector<std::string> files;
  std::vector<results::RowFilter> filters;
  std::size_t rows = 0; // rows kept by the filters, before missing values are excluded
};

// The rows of `table` that satisfy every filter, recorded in `source`. Throws InputError
// located in the file ("a.csv: no data rows") for a table without rows, and InputError
// "no rows match --where g=z" when the filters keep none.
std::vector<std::size_t> selectRows(const results::Table& table,
                                    const std::vector<results::RowFilter>& filters,
                                    RowSource& source);

// "g=z, method=xray" (both sides escaped, so the text stays one line).
std::string filterText(const std::vector<results::RowFilter>& filters);

// The filters as JSON, [{"column": "g", "value": "z"}, ...]: every report's "where" key.
Json whereJson(const std::vector<results::RowFilter>& filters);

// "22 rows from 1 file".
std::string rowsFromFiles(const RowSource& source);

// "Excluded for missing values (empty or NA): 3 rows", the last line of a text report.
std::string excludedLine(std::size_t excludedMissing);

} // namespace depthcue::reports

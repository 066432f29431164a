#pragma once

#include "depthcue/results/table.hpp"

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace depthcue::results {

// One COLUMN=VALUE condition: the row's cell must equal VALUE exactly.
struct RowFilter {
  std::string column;
  std::string value;
};

// Parses "COLUMN=VALUE" (split at the first '='; VALUE may be empty or contain '=').
// Throws UsageError "--where 'x': expected COLUMN=VALUE" when there is no '=' or no column.
RowFilter parseRowFilter(std::string_view text);

// Indices of the rows that satisfy every filter (all rows when there is none), in order.
// An unknown column throws InputError naming the files.
std::vector<std::size_t> selectRows(const Table& table, const std::vector<RowFilter>& filters);

// Rows of one level of a factor.
struct RowGroup {
  std::string level;
  std::vector<std::size_t> rows;
};

struct Grouping {
  std::vector<RowGroup> groups;     // in order of first appearance
  std::vector<std::size_t> missing; // rows whose factor cell is missing (empty or NA)
};

// Splits `rows` by the value of `column`.
Grouping groupRows(const Table& table, const std::vector<std::size_t>& rows, std::size_t column);

// The numeric values of `column` in `rows`; missing cells are skipped and counted, never read
// as 0; a non-numeric cell throws InputError naming file:line and the column.
struct NumericColumn {
  std::vector<double> values;
  std::vector<std::size_t> rows; // the row of each value
  std::size_t missing = 0;
};
NumericColumn numericColumn(const Table& table, const std::vector<std::size_t>& rows,
                            std::size_t column);

} // namespace depthcue::results

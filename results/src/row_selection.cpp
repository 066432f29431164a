#include "depthcue/results/row_selection.hpp"

#include "depthcue/core/error.hpp"
#include "depthcue/core/quoted_text.hpp"

#include <fmt/format.h>
#include <unordered_map>

namespace depthcue::results {

RowFilter parseRowFilter(std::string_view text) {
  const std::size_t equals = text.find('=');
  if (equals == std::string_view::npos || equals == 0) {
    throw UsageError(fmt::format("--where {}: expected COLUMN=VALUE", quotedText(text)));
  }
  return RowFilter{std::string(text.substr(0, equals)), std::string(text.substr(equals + 1))};
}

std::vector<std::size_t> selectRows(const Table& table, const std::vector<RowFilter>& filters) {
  std::vector<std::pair<std::size_t, std::string_view>> tests;
  for (const RowFilter& f : filters) {
    tests.emplace_back(table.columnIndex(f.column), f.value);
  }
  std::vector<std::size_t> rows;
  rows.reserve(table.rowCount());
  for (std::size_t r = 0; r < table.rowCount(); ++r) {
    bool keep = true;
    for (const auto& [column, value] : tests) {
      if (table.cell(r, column) != value) {
        keep = false;
        break;
      }
    }
    if (keep) {
      rows.push_back(r);
    }
  }
  return rows;
}

Grouping groupRows(const Table& table, const std::vector<std::size_t>& rows, std::size_t column) {
  Grouping grouping;
  // Cells are views into buffers the table keeps, so they are stable keys.
  std::unordered_map<std::string_view, std::size_t> index;
  for (std::size_t r : rows) {
    const std::string_view level = table.cell(r, column);
    if (isMissing(level)) {
      grouping.missing.push_back(r);
      continue;
    }
    auto [it, inserted] = index.try_emplace(level, grouping.groups.size());
    if (inserted) {
      grouping.groups.push_back(RowGroup{std::string(level), {}});
    }
    grouping.groups[it->second].rows.push_back(r);
  }
  return grouping;
}

NumericColumn numericColumn(const Table& table, const std::vector<std::size_t>& rows,
                            std::size_t column) {
  NumericColumn result;
  result.values.reserve(rows.size());
  result.rows.reserve(rows.size());
  for (std::size_t r : rows) {
    if (auto value = table.number(r, column)) {
      result.values.push_back(*value);
      result.rows.push_back(r);
    } else {
      ++result.missing;
    }
  }
  return result;
}

} // namespace depthcue::results

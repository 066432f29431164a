#include "depthcue/reports/row_source.hpp"

#include "depthcue/core/error.hpp"
#include "depthcue/core/quoted_text.hpp"
#include "depthcue/reports/format.hpp"

#include <fmt/format.h>

namespace depthcue::reports {

std::vector<std::size_t> selectRows(const results::Table& table,
                                    const std::vector<results::RowFilter>& filters,
                                    RowSource& source) {
  source.files = table.files();
  source.filters = filters;
  std::vector<std::size_t> rows = results::selectRows(table, filters);
  if (rows.empty()) {
    if (filters.empty()) {
      throw InputError("no data rows", SourceLocation{table.files().front(), 0, 0, {}});
    }
    throw InputError(fmt::format("no rows match --where {}", filterText(filters)));
  }
  source.rows = rows.size();
  return rows;
}

std::string filterText(const std::vector<results::RowFilter>& filters) {
  std::string text;
  for (const auto& f : filters) {
    text += fmt::format("{}{}={}", text.empty() ? "" : ", ", escapedText(f.column),
                        escapedText(f.value));
  }
  return text;
}

std::string rowsFromFiles(const RowSource& source) {
  return fmt::format("{} from {}", counted(source.rows, "row"),
                     counted(source.files.size(), "file"));
}

std::string excludedLine(std::size_t excludedMissing) {
  return fmt::format("Excluded for missing values (empty or NA): {}",
                     counted(excludedMissing, "row"));
}

Json whereJson(const std::vector<results::RowFilter>& filters) {
  Json where = Json::array();
  for (const results::RowFilter& f : filters) {
    where.push_back(Json{{"column", f.column}, {"value", f.value}});
  }
  return where;
}

} // namespace depthcue::reports

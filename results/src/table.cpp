#include "depthcue/results/table.hpp"

#include "depthcue/core/error.hpp"
#include "depthcue/core/parse_number.hpp"
#include "depthcue/core/quoted_text.hpp"

#include <fmt/format.h>

namespace depthcue::results {

namespace {

std::string joinedFiles(const std::vector<std::string>& files) {
  std::string text;
  for (std::size_t i = 0; i < files.size() && i < 3; ++i) {
    text += i == 0 ? files[i] : ", " + files[i];
  }
  if (files.size() > 3) {
    text += fmt::format(" and {} more", files.size() - 3);
  }
  return text;
}

} // namespace

std::optional<std::size_t> Table::findColumn(std::string_view name) const {
  for (std::size_t i = 0; i < columns_.size(); ++i) {
    if (columns_[i] == name) {
      return i;
    }
  }
  return std::nullopt;
}

std::size_t Table::columnIndex(std::string_view name) const {
  if (auto index = findColumn(name)) {
    return *index;
  }
  std::string known;
  for (const std::string& c : columns_) {
    if (!known.empty()) {
      known += ", ";
    }
    known += escapedText(c);
  }
  // Not located: the column is missing from every file, at no one place.
  throw InputError(fmt::format("unknown column {} in {} (columns: {})", quotedText(name),
                               joinedFiles(files_), known));
}

std::string Table::location(std::size_t row) const {
  return sourceLocation(row).text();
}

SourceLocation Table::sourceLocation(std::size_t row, std::string field) const {
  const RowOrigin& o = origins_[row];
  return SourceLocation{files_[o.file], static_cast<int>(o.line), 0, std::move(field)};
}

std::optional<double> Table::number(std::size_t row, std::size_t column) const {
  const std::string_view text = cell(row, column);
  if (isMissing(text)) {
    return std::nullopt;
  }
  if (auto value = parseNumber(text)) {
    return value;
  }
  throw InputError(fmt::format("{} is not a number", quotedText(text)),
                   sourceLocation(row, fmt::format("column {}", quotedText(columns_[column]))));
}

bool isMissing(std::string_view cell) {
  return cell.empty() || cell == "NA";
}

std::optional<double> parseNumber(std::string_view cell) {
  return depthcue::parseDouble(cell);
}

} // namespace depthcue::results

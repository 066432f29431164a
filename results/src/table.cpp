#include "depthcue/results/table.hpp"

#include "depthcue/core/error.hpp"
#include "depthcue/core/parse_number.hpp"
#include "depthcue/core/quoted_text.hpp"

#include <fmt/format.h>

namespace depthcue::results {

namespace {

// How much of a bad cell a message quotes.
constexpr std::size_t kQuotedCellBytes = 40;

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
  // Blanks around a number are read past, as R and pandas read " 1"; a cell of blanks alone
  // is empty.
  const std::string_view raw = cell(row, column);
  const std::string_view text = trimBlanks(raw);
  if (isMissing(text)) {
    return std::nullopt;
  }
  if (auto value = parseNumber(text)) {
    return value;
  }
  // The cell cut short: a damaged file's megabyte field must not become a megabyte message.
  throw InputError(
      fmt::format("{} {}", quotedShortText(raw, kQuotedCellBytes), notADoubleReason(text)),
      sourceLocation(row, fmt::format("column {}", quotedText(columns_[column]))));
}

std::string_view trimBlanks(std::string_view cell) {
  const std::size_t first = cell.find_first_not_of(" \t");
  if (first == std::string_view::npos) {
    return {};
  }
  return cell.substr(first, cell.find_last_not_of(" \t") - first + 1);
}

bool isMissing(std::string_view cell) {
  return cell.empty() || cell == "NA";
}

std::optional<double> parseNumber(std::string_view cell) {
  return depthcue::parseDouble(cell);
}

} // namespace depthcue::results

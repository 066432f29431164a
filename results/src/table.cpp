#include "depthcue/results/table.hpp"

#include "depthcue/core/error.hpp"

#include <charconv>
#include <cmath>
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
    known += known.empty() ? c : ", " + c;
  }
  throw InputError(
      fmt::format("unknown column '{}' in {} (columns: {})", name, joinedFiles(files_), known));
}

std::string Table::location(std::size_t row) const {
  const RowOrigin& o = origins_[row];
  return fmt::format("{}:{}", files_[o.file], o.line);
}

std::optional<double> Table::number(std::size_t row, std::size_t column) const {
  const std::string_view text = cell(row, column);
  if (isMissing(text)) {
    return std::nullopt;
  }
  if (auto value = parseNumber(text)) {
    return value;
  }
  throw InputError(
      fmt::format("{}: column '{}': '{}' is not a number", location(row), columns_[column], text));
}

bool isMissing(std::string_view cell) {
  return cell.empty() || cell == "NA";
}

std::optional<double> parseNumber(std::string_view cell) {
  const char* begin = cell.data();
  const char* end = cell.data() + cell.size();
  if (begin != end && *begin == '+') {
    ++begin; // from_chars rejects a leading '+', which spreadsheets do write
  }
  if (begin == end) {
    return std::nullopt;
  }
  double value = 0.0;
  const auto [ptr, ec] = std::from_chars(begin, end, value);
  if (ec != std::errc{} || ptr != end || !std::isfinite(value)) {
    return std::nullopt;
  }
  return value;
}

} // namespace depthcue::results

#pragma once

#include "depthcue/core/error.hpp"

#include <cstddef>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace depthcue::results {

// Where a row came from: the index of its file in Table::files() and the 1-based line on which
// its record starts (a quoted field may span several lines).
struct RowOrigin {
  std::size_t file;
  std::size_t line;
};

// A CSV table, possibly pooled from many files with the same header. Cells are views into the
// file contents that the table owns, so reading a large file does not allocate per field.
// Copies are cheap: the buffers are shared and never modified after reading.
class Table {
public:
  const std::vector<std::string>& columns() const { return columns_; }
  std::size_t columnCount() const { return columns_.size(); }
  std::size_t rowCount() const { return origins_.size(); }
  // The files the rows came from, in the order they were read.
  const std::vector<std::string>& files() const { return files_; }

  std::optional<std::size_t> findColumn(std::string_view name) const;
  // Throws InputError "unknown column 'x' in a.csv (columns: a, b, c)".
  std::size_t columnIndex(std::string_view name) const;

  std::string_view cell(std::size_t row, std::size_t column) const {
    return cells_[row * columns_.size() + column];
  }
  const RowOrigin& origin(std::size_t row) const { return origins_[row]; }
  // "file:line" of a row, the prefix of every message about it.
  std::string location(std::size_t row) const;
  // The same place for an Error, with the field (e.g. "column 'rt'") the message is about.
  SourceLocation sourceLocation(std::size_t row, std::string field = {}) const;

  // The cell as a number, blanks (spaces, tabs) around it read past; nullopt when missing
  // (empty, blanks only, or NA). Throws InputError "a.csv:12: column 'rt': 'abc' is not a
  // number" (the cell cut to 60 bytes) or "... '1e400' is out of double range (...)".
  std::optional<double> number(std::size_t row, std::size_t column) const;

  // The buffers the cells point into (pooling shares them).
  const std::vector<std::shared_ptr<const std::string>>& buffers() const { return buffers_; }

  // Building (used by the CSV reader and by pooling).
  struct Builder;

private:
  friend struct Builder;
  std::vector<std::string> columns_;
  std::vector<std::string> files_;
  std::vector<std::shared_ptr<const std::string>> buffers_; // keep the cells' bytes alive
  std::vector<std::string_view> cells_;                     // row-major
  std::vector<RowOrigin> origins_;
};

// Appends rows to a table; the CSV reader and the pooling code are its only users.
struct Table::Builder {
  Table& table;
  void setColumns(std::vector<std::string> columns) { table.columns_ = std::move(columns); }
  std::size_t addFile(std::string name) {
    table.files_.push_back(std::move(name));
    return table.files_.size() - 1;
  }
  void keep(std::shared_ptr<const std::string> buffer) {
    table.buffers_.push_back(std::move(buffer));
  }
  std::vector<std::string_view>& cells() { return table.cells_; }
  std::vector<RowOrigin>& origins() { return table.origins_; }
};

// True for the spellings of a missing value: an empty cell or NA.
bool isMissing(std::string_view cell);

// The cell without the spaces and tabs around it.
std::string_view trimBlanks(std::string_view cell);

// Parses a whole cell as a finite number (std::from_chars; a leading '+' is accepted).
std::optional<double> parseNumber(std::string_view cell);

} // namespace depthcue::results

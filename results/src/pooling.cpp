#include "depthcue/results/pooling.hpp"

#include "depthcue/core/error.hpp"
#include "depthcue/core/quoted_text.hpp"
#include "depthcue/results/csv_reader.hpp"

#include <algorithm>
#include <fmt/format.h>

namespace depthcue::results {

namespace {

// Why `other`'s header differs from `first`'s, or empty when it holds the same names, as many.
std::string headerDifference(const std::vector<std::string>& first,
                             const std::vector<std::string>& other) {
  std::vector<std::string> parts;
  for (const std::string& name : first) {
    if (std::find(other.begin(), other.end(), name) == other.end()) {
      parts.push_back(fmt::format("missing column {}", quotedText(name)));
    }
  }
  for (const std::string& name : other) {
    if (std::find(first.begin(), first.end(), name) == first.end()) {
      parts.push_back(fmt::format("extra column {}", quotedText(name)));
    }
  }
  // Same names but a different count: one header repeats a name the other holds once.
  if (parts.empty() && first.size() != other.size()) {
    parts.push_back(fmt::format("{} columns instead of {}", other.size(), first.size()));
  }
  std::string text;
  for (const std::string& p : parts) {
    text += text.empty() ? p : ", " + p;
  }
  return text;
}

// About the header (line 1) of `file`.
InputError headerError(const std::string& file, const std::string& first,
                       const std::string& difference) {
  return InputError(fmt::format("header differs from {}: {}", first, difference),
                    SourceLocation{file, 1, 0, {}});
}

} // namespace

Table poolTables(std::span<const Table> tables) {
  if (tables.empty()) {
    throw UsageError("no result files given");
  }
  if (tables.size() == 1) {
    return tables.front();
  }
  const Table& first = tables.front();
  const std::vector<std::string>& columns = first.columns();
  std::size_t totalRows = 0;
  for (const Table& t : tables) {
    const std::string difference = headerDifference(columns, t.columns());
    if (!difference.empty()) {
      throw headerError(t.files().front(), first.files().front(), difference);
    }
    totalRows += t.rowCount();
  }

  Table pooled;
  Table::Builder build{pooled};
  build.setColumns(columns);
  build.cells().reserve(totalRows * columns.size());
  build.origins().reserve(totalRows);
  std::vector<std::size_t> order(columns.size());
  for (const Table& t : tables) {
    // Cells are views into the source tables' buffers, which the pooled table keeps alive.
    for (std::size_t c = 0; c < columns.size(); ++c) {
      order[c] = *t.findColumn(columns[c]);
    }
    const std::size_t fileOffset = pooled.files().size();
    for (const std::string& f : t.files()) {
      build.addFile(f);
    }
    for (std::size_t r = 0; r < t.rowCount(); ++r) {
      for (std::size_t c = 0; c < columns.size(); ++c) {
        build.cells().push_back(t.cell(r, order[c]));
      }
      const RowOrigin& o = t.origin(r);
      build.origins().push_back(RowOrigin{o.file + fileOffset, o.line});
    }
    for (const auto& buffer : t.buffers()) {
      build.keep(buffer);
    }
  }
  return pooled;
}

Table poolCsvFiles(std::span<const std::string> paths) {
  std::vector<Table> tables;
  tables.reserve(paths.size());
  for (const std::string& path : paths) {
    tables.push_back(readCsvFile(path));
    // Check each header as soon as it is read, so a mismatch is reported before more reading.
    if (tables.size() > 1) {
      const std::string difference =
          headerDifference(tables.front().columns(), tables.back().columns());
      if (!difference.empty()) {
        throw headerError(path, paths.front(), difference);
      }
    }
  }
  return poolTables(tables);
}

} // namespace depthcue::results

#include "depthcue/results/csv_reader.hpp"

#include "depthcue/core/error.hpp"
#include "depthcue/core/input_file.hpp"
#include "depthcue/core/quoted_text.hpp"

#include <algorithm>
#include <cstring>
#include <fmt/format.h>
#include <memory>
#include <unordered_map>

namespace depthcue::results {

namespace {

// Splits a buffer into records. Quoted fields are unescaped in place (the unescaped text is
// never longer than the quoted one), so every cell is a view into the buffer.
class RecordParser {
public:
  RecordParser(std::string& buffer, const std::string& fileName)
      : data_(buffer.data()), size_(buffer.size()), file_(fileName) {
    if (size_ >= 3 && std::memcmp(data_, "\xEF\xBB\xBF", 3) == 0) {
      pos_ = 3;
    }
  }

  bool atEnd() const { return pos_ >= size_; }
  // True when nothing but line breaks is left: blank lines that end the file.
  bool onlyLineBreaksLeft() const {
    return std::all_of(data_ + pos_, data_ + size_, [](char c) { return c == '\n' || c == '\r'; });
  }
  std::size_t recordLine() const { return recordLine_; }
  // The record's place, for an Error about it.
  SourceLocation recordPlace(std::string field = {}) const {
    return SourceLocation{file_, static_cast<int>(recordLine_), 0, std::move(field)};
  }
  const std::string& file() const { return file_; }

  // Appends the next record's fields to `cells` and returns how many there were; call only
  // when !atEnd(). `header` (null while reading the header) names fields in messages.
  std::size_t next(std::vector<std::string_view>& cells, const std::vector<std::string>* header) {
    recordLine_ = line_;
    std::size_t fieldCount = 0;
    for (;;) {
      ++fieldCount;
      if (pos_ < size_ && data_[pos_] == '"') {
        cells.push_back(quotedField(fieldCount, header));
        if (pos_ < size_ && data_[pos_] != ',' && data_[pos_] != '\n' && data_[pos_] != '\r') {
          fail(fieldCount, header, "text after the closing quote");
        }
      } else {
        cells.push_back(unquotedField(fieldCount, header));
      }
      if (pos_ >= size_) {
        return fieldCount;
      }
      const char c = data_[pos_];
      if (c == ',') {
        ++pos_;
        continue;
      }
      // LF, CRLF or a lone CR (old Mac files, as R and pandas read them) ends the record.
      pos_ += c == '\r' && pos_ + 1 < size_ && data_[pos_ + 1] == '\n' ? 2 : 1;
      ++line_;
      return fieldCount;
    }
  }

  [[noreturn]] void fail(std::size_t field, const std::vector<std::string>* header,
                         std::string_view what) const {
    std::string name = fmt::format("field {}", field);
    if (header != nullptr && field <= header->size()) {
      name += fmt::format(" ({})", quotedText((*header)[field - 1]));
    }
    throw InputError(std::string(what), recordPlace(std::move(name)));
  }

private:
  std::string_view unquotedField(std::size_t field, const std::vector<std::string>* header) {
    const std::size_t start = pos_;
    while (pos_ < size_) {
      const char c = data_[pos_];
      if (c == ',' || c == '\n' || c == '\r') {
        break;
      }
      if (c == '"') {
        fail(field, header,
             "'\"' inside an unquoted field (quote the whole field and double its quotes)");
      }
      ++pos_;
    }
    return {data_ + start, pos_ - start};
  }

  std::string_view quotedField(std::size_t field, const std::vector<std::string>* header) {
    char* const begin = data_ + pos_; // the unescaped text overwrites the opening quote onwards
    char* write = begin;
    ++pos_;
    for (;;) {
      const void* found = std::memchr(data_ + pos_, '"', size_ - pos_);
      if (found == nullptr) {
        fail(field, header, "quoted field is not closed before the end of the file");
      }
      const char* quote = static_cast<const char*>(found);
      const std::size_t length = static_cast<std::size_t>(quote - (data_ + pos_));
      line_ += lineBreaks(data_ + pos_, length);
      std::memmove(write, data_ + pos_, length);
      write += length;
      pos_ += length + 1;
      if (pos_ < size_ && data_[pos_] == '"') {
        *write++ = '"'; // a doubled quote stands for one
        ++pos_;
        continue;
      }
      return {begin, static_cast<std::size_t>(write - begin)};
    }
  }

  // Line breaks in a quoted field's text: LF, CRLF and lone CR each count once.
  static std::size_t lineBreaks(const char* text, std::size_t length) {
    std::size_t count = 0;
    for (std::size_t i = 0; i < length; ++i) {
      count +=
          text[i] == '\n' || (text[i] == '\r' && (i + 1 == length || text[i + 1] != '\n')) ? 1 : 0;
    }
    return count;
  }

  char* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
  std::size_t line_ = 1;
  std::size_t recordLine_ = 1;
  const std::string& file_;
};

} // namespace

Table parseCsv(std::string text, std::string fileName) {
  auto buffer = std::make_shared<std::string>(std::move(text));
  Table table;
  Table::Builder build{table};
  const std::size_t fileIndex = build.addFile(fileName);
  RecordParser parser(*buffer, fileName);
  if (parser.atEnd()) {
    throw InputError("empty file: expected a header row", SourceLocation{fileName, 1, 0, {}});
  }

  std::vector<std::string_view> headerCells;
  parser.next(headerCells, nullptr);
  std::vector<std::string> columns;
  // Each name's field number, to find a duplicate in one look-up (the views point into the
  // buffer, which outlives the map).
  std::unordered_map<std::string_view, std::size_t> fieldOfName;
  fieldOfName.reserve(headerCells.size());
  for (std::size_t i = 0; i < headerCells.size(); ++i) {
    const std::string_view name = headerCells[i];
    if (name.empty()) {
      throw InputError(fmt::format("header field {} is empty: every column needs a name", i + 1),
                       parser.recordPlace());
    }
    const auto [found, added] = fieldOfName.emplace(name, i + 1);
    if (!added) {
      throw InputError(
          fmt::format("duplicate column name {} (also field {})", quotedText(name), found->second),
          parser.recordPlace(fmt::format("header field {}", i + 1)));
    }
    columns.emplace_back(name);
  }
  const std::size_t width = columns.size();
  build.setColumns(columns);

  // One view per cell, allocated as rows are read: the arrays grow geometrically, and a
  // reservation from the file's line breaks times the header's width would trust the file
  // (a wide header over many blank lines asked for terabytes).
  std::vector<std::string_view>& cells = build.cells();
  while (!parser.atEnd()) {
    const std::size_t count = parser.next(cells, &columns);
    if (count != width) {
      if (count == 1 && cells.back().empty()) {
        // Blank lines at the end of the file (editors and spreadsheets leave them) end the
        // table; a blank line with rows after it is an error. With a single column an empty
        // line is an empty (missing) cell and never comes here.
        if (parser.atEnd() || parser.onlyLineBreaksLeft()) {
          cells.pop_back();
          break;
        }
        throw InputError(fmt::format("empty line: the header has {} fields", width),
                         parser.recordPlace());
      }
      throw InputError(
          fmt::format("row has {} field{}, the header has {}", count, count == 1 ? "" : "s", width),
          parser.recordPlace());
    }
    build.origins().push_back(RowOrigin{fileIndex, parser.recordLine()});
  }
  build.keep(std::move(buffer));
  return table;
}

Table readCsvFile(const std::filesystem::path& path) {
  const std::string name = path.string();
  return parseCsv(readTextInput(path, SourceLocation{name, 0, 0, {}}), name);
}

} // namespace depthcue::results

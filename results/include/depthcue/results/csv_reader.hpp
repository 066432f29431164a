#pragma once

#include "depthcue/results/table.hpp"

#include <filesystem>
#include <string>

namespace depthcue::results {

// RFC 4180 CSV: the first record is the header; fields separated by ',', records by LF or
// CRLF; a field may be quoted ("...") to hold commas, line breaks and doubled quotes ("").
// A UTF-8 byte-order mark at the start is skipped; the last record may or may not end with a
// line break. Anything else (an unterminated quote, a quote inside an unquoted field, text
// after a closing quote, a row whose field count differs from the header's, an empty file, an
// empty or duplicate column name) throws InputError "file:line: ..." with the line on which the
// record starts.

// Parses `text` (taken over by the table) as the contents of `fileName`.
Table parseCsv(std::string text, std::string fileName);

// Reads and parses one file; IoError when it cannot be read.
Table readCsvFile(const std::filesystem::path& path);

} // namespace depthcue::results

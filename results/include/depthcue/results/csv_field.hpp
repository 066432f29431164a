#pragma once

#include <span>
#include <string>
#include <string_view>

namespace depthcue::results {

// Appends `field` to `out` as RFC 4180 wants it: unchanged when it holds no comma, quote, CR
// or LF, otherwise quoted with inner quotes doubled. The CSV writers share it, so whatever
// depthcue writes the reader reads back unchanged.
void appendCsvField(std::string& out, std::string_view field);

// One record: the fields joined by ',' and terminated by "\n".
std::string csvRecord(std::span<const std::string> fields);

} // namespace depthcue::results

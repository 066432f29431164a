#pragma once

// The four forms a report is rendered in, and the number spellings they share.

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace depthcue::reports {

enum class Format { Text, Json, Csv, Markdown };

// "text", "json", "csv" or "markdown"; nullopt for anything else.
std::optional<Format> parseFormat(std::string_view name);

// Human-readable: 6 significant digits, as a statistics package prints a table; "Inf" for
// infinity and "NA" for an undefined quantity.
std::string human(double x);
std::string human(const std::optional<double>& x);
// The same with `digits` significant digits.
std::string human(double x, int digits);
std::string human(const std::optional<double>& x, int digits);
// The fewest significant digits, at least `least` and at most 17, at which the values that
// differ also print differently: group means of 1e12 + 0.1 and 1e12 + 0.3 need 14, where 6
// would print both as 1e+12.
int distinguishingDigits(std::span<const double> values, int least = 6);
// APA style: `decimals` decimals without the leading zero of a value bounded by 1 (".17",
// "-.83"); a p-value as "p = .002" or "p < .001".
std::string apaNumber(double x, int decimals);
std::string apaP(double p);

// A p-value: 5 significant digits, "< 2.2e-16" below the double resolution R reports.
std::string humanP(double p);

// CSV cells: 17 significant digits (round trip), "inf" for infinity and empty for undefined
// (depthcue's reader reads an empty cell as missing).
std::string exactCsv(double x);
std::string exactCsv(const std::optional<double>& x);

// "1 row", "2 rows": `count` and the noun, plural unless the count is one.
std::string counted(std::size_t count, std::string_view noun);

// Tables as rows of cells, the first row the header.
using Rows = std::vector<std::vector<std::string>>;

// A text table: the first column left-aligned, the others right-aligned, two spaces apart.
std::string textTable(const Rows& rows);
// A markdown table: the first row is the header, the first column left-aligned.
std::string markdownTable(const Rows& rows);
// `text` in a markdown table cell or paragraph: '|' escaped, line breaks as spaces.
std::string markdownCell(std::string_view text);

} // namespace depthcue::reports

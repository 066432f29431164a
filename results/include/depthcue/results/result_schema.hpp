#pragma once

// The columns of a session's result CSV, in one place (docs/results-format.md explains them
// for readers of the files). One row per trial, long format. A missing value is an empty cell,
// never 0. The condition columns (one per factor of the protocol, named after the factor) sit
// between `stimulus_digest` and `stimulus_level`.

#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace depthcue::results {

struct ResultColumn {
  std::string_view name;
  std::string_view unit; // empty when the value has none
  std::string_view description;
};

// The columns before the condition columns, in file order.
std::span<const ResultColumn> leadingResultColumns();
// The columns after the condition columns, in file order.
std::span<const ResultColumn> trailingResultColumns();

// The whole header for a protocol whose factors are `factorNames` (in protocol order). Throws
// InputError "factor 'trial' has the name of a result column; rename the factor" when a
// factor would shadow a fixed column, and for an empty or duplicate factor name.
std::vector<std::string> resultHeader(std::span<const std::string> factorNames);

// Index of a fixed column in a header built by resultHeader; StateError when it has none.
std::size_t columnPosition(std::span<const std::string> header, std::string_view name);

// Index of column `name` in the header of `file`, a session file read back; InputError
// "FILE:1: no column 'NAME'; not a depthcue session file" when it has none.
std::size_t columnPosition(std::string_view file, std::span<const std::string> header,
                           std::string_view name);

// The schema version written into every sidecar ("results_format").
inline constexpr int kResultFormatVersion = 2; // 2: the timing columns onset_s ... rotation_ms

} // namespace depthcue::results

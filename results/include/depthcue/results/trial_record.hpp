#pragma once

// One row of a session's result CSV as typed data (the columns: result_schema.hpp). The session
// writes it, resume and `depthcue render --trial` read it; both directions go by column name
// against the file's header, never by position. A missing value is an empty optional (an empty
// cell in the file), never 0.

#include <cstddef>
#include <initializer_list>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace depthcue::results {

struct TrialRecord {
  std::string session;
  std::string subject;
  std::string protocol; // file name
  std::string protocolSha256;
  std::string display;
  std::string displayKind;
  std::string experiment;
  int block = 0;
  std::size_t trial = 0;
  bool practice = false;
  // Decimal, as deriveTrialSeed gave it: kept as text since a seed uses all 64 bits, wider than
  // core's parseInteger, and is only ever compared.
  std::string trialSeed;
  std::string stimulusDigest;
  // The condition columns: (factor name, level), in protocol order.
  std::vector<std::pair<std::string, std::string>> conditions;
  std::optional<double> stimulusLevel;
  std::string adaptive;
  std::string adaptiveState;
  std::string expected;
  std::string response;
  std::optional<bool> correct;
  std::optional<double> errorSize;
  std::optional<double> reactionTimeMs;
  double exposureMs = 0.0;
  int framesShown = 0;
  std::optional<int> framesDropped;
  std::optional<double> onsetS;
  std::optional<double> responseS;
  std::vector<double> flipTimesMs; // every exposure flip after the first, from the first
  std::optional<int> earlyResponses;
  std::optional<double> rotationDeg;
  std::optional<double> rotationMs;
  double renderMs = 0.0;
  std::string startedUtc;
};

// The cells of `record` in the order of `header` (a header built by resultHeader). Throws
// StateError when the header names a condition the record lacks.
std::vector<std::string> toRow(const TrialRecord& record, std::span<const std::string> header);

// The record of `row`, a row of `file` read back at line `line` (the header is line 1), by the
// names in `header`: every column the header holds is read, the ones it lacks keep their
// defaults, and every column that is not a fixed one is a condition. InputError
// "FILE:LINE: column 'NAME': 'x' is not a number" (or "... a whole number", "... 0 or 1")
// when a cell is bad.
TrialRecord fromRow(std::span<const std::string> header, std::span<const std::string> row,
                    std::string_view file, std::size_t line);

// Every row of a session file read back (readSessionFile), as records.
struct SessionFileContents;
std::vector<TrialRecord> recordsOf(std::string_view file, const SessionFileContents& contents);

// InputError "FILE:1: no column 'NAME'; not a depthcue session file" for the first of `names`
// that `header` lacks (a reader that needs them before it relies on a record's fields).
void requireColumns(std::string_view file, std::span<const std::string> header,
                    std::initializer_list<std::string_view> names);

} // namespace depthcue::results

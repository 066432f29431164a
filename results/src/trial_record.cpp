#include "depthcue/results/trial_record.hpp"

#include "depthcue/core/error.hpp"
#include "depthcue/core/parse_number.hpp"
#include "depthcue/core/quoted_text.hpp"
#include "depthcue/core/text.hpp"
#include "depthcue/results/result_schema.hpp"
#include "depthcue/results/session_writer.hpp"

#include <algorithm>
#include <array>
#include <fmt/format.h>
#include <utility>
#include <variant>

namespace depthcue::results {

namespace {

// Where a field lives in the record; the kind of member says how its cell is written and read.
using Member =
    std::variant<std::string TrialRecord::*, int TrialRecord::*, std::size_t TrialRecord::*,
                 bool TrialRecord::*, double TrialRecord::*, std::optional<bool> TrialRecord::*,
                 std::optional<int> TrialRecord::*, std::optional<double> TrialRecord::*,
                 std::vector<double> TrialRecord::*>;

// Decimals of a number's cell; kExact: 17 significant digits, so it reads back exactly.
constexpr int kExact = -1;

struct Field {
  std::string_view column;
  Member member;
  int decimals = kExact;
};

// One entry per fixed column of result_schema.cpp (the record's test checks that none is left
// out); the clock stamps keep microseconds, flip offsets and render times thousandths.
const std::array kFields = {
    Field{"session", &TrialRecord::session},
    Field{"subject", &TrialRecord::subject},
    Field{"protocol", &TrialRecord::protocol},
    Field{"protocol_sha256", &TrialRecord::protocolSha256},
    Field{"display", &TrialRecord::display},
    Field{"display_kind", &TrialRecord::displayKind},
    Field{"experiment", &TrialRecord::experiment},
    Field{"block", &TrialRecord::block},
    Field{"trial", &TrialRecord::trial},
    Field{"practice", &TrialRecord::practice},
    Field{"trial_seed", &TrialRecord::trialSeed},
    Field{"stimulus_digest", &TrialRecord::stimulusDigest},
    Field{"stimulus_level", &TrialRecord::stimulusLevel},
    Field{"adaptive", &TrialRecord::adaptive},
    Field{"adaptive_state", &TrialRecord::adaptiveState},
    Field{"expected", &TrialRecord::expected},
    Field{"response", &TrialRecord::response},
    Field{"correct", &TrialRecord::correct},
    Field{"error_size", &TrialRecord::errorSize},
    Field{"reaction_time_ms", &TrialRecord::reactionTimeMs},
    Field{"exposure_ms", &TrialRecord::exposureMs},
    Field{"frames_shown", &TrialRecord::framesShown},
    Field{"frames_dropped", &TrialRecord::framesDropped},
    Field{"onset_s", &TrialRecord::onsetS, 6},
    Field{"response_s", &TrialRecord::responseS, 6},
    Field{"flip_times_ms", &TrialRecord::flipTimesMs, 3},
    Field{"early_responses", &TrialRecord::earlyResponses},
    Field{"rotation_deg", &TrialRecord::rotationDeg},
    Field{"rotation_ms", &TrialRecord::rotationMs},
    Field{"render_ms", &TrialRecord::renderMs, 3},
    Field{"started_utc", &TrialRecord::startedUtc},
};

const Field* fieldNamed(std::string_view column) {
  const auto it = std::find_if(kFields.begin(), kFields.end(),
                               [&](const Field& f) { return f.column == column; });
  return it == kFields.end() ? nullptr : &*it;
}

std::string number(double value, int decimals) {
  return decimals == kExact ? fmt::format("{:.17g}", value)
                            : fmt::format("{:.{}f}", value, decimals);
}

// The cell of one field: an empty optional is an empty cell.
struct CellWriter {
  const TrialRecord& record;
  int decimals;

  std::string operator()(std::string TrialRecord::*m) const { return record.*m; }
  std::string operator()(int TrialRecord::*m) const { return std::to_string(record.*m); }
  std::string operator()(std::size_t TrialRecord::*m) const { return std::to_string(record.*m); }
  std::string operator()(bool TrialRecord::*m) const { return record.*m ? "1" : "0"; }
  std::string operator()(double TrialRecord::*m) const { return number(record.*m, decimals); }
  std::string operator()(std::optional<bool> TrialRecord::*m) const {
    return (record.*m) ? (*(record.*m) ? "1" : "0") : "";
  }
  std::string operator()(std::optional<int> TrialRecord::*m) const {
    return (record.*m) ? std::to_string(*(record.*m)) : "";
  }
  std::string operator()(std::optional<double> TrialRecord::*m) const {
    return (record.*m) ? number(*(record.*m), decimals) : "";
  }
  std::string operator()(std::vector<double> TrialRecord::*m) const {
    std::string out;
    for (const double value : record.*m) {
      if (!out.empty()) {
        out += ' ';
      }
      out += number(value, decimals);
    }
    return out;
  }
};

// Reads one cell into its field; InputError at the cell's file, line and column when it is not
// what the field holds.
struct CellReader {
  TrialRecord& record;
  const std::string& cell;
  const SourceLocation& where;

  [[noreturn]] void bad(std::string_view what) const {
    throw InputError(fmt::format("{} is not {}", quotedText(cell), what), where);
  }
  template <typename Integer>
  Integer integer() const {
    const std::optional<long long> value = parseInteger(cell);
    if (!value || !std::in_range<Integer>(*value)) {
      bad("a whole number");
    }
    return static_cast<Integer>(*value);
  }
  double real() const {
    const std::optional<double> value = parseDouble(cell);
    if (!value) {
      bad("a number");
    }
    return *value;
  }
  bool flag() const {
    if (cell != "0" && cell != "1") {
      bad("0 or 1");
    }
    return cell == "1";
  }

  void operator()(std::string TrialRecord::*m) const { record.*m = cell; }
  void operator()(int TrialRecord::*m) const { record.*m = integer<int>(); }
  void operator()(std::size_t TrialRecord::*m) const { record.*m = integer<std::size_t>(); }
  void operator()(bool TrialRecord::*m) const { record.*m = flag(); }
  void operator()(double TrialRecord::*m) const { record.*m = real(); }
  void operator()(std::optional<bool> TrialRecord::*m) const {
    record.*m = cell.empty() ? std::nullopt : std::optional<bool>(flag());
  }
  void operator()(std::optional<int> TrialRecord::*m) const {
    record.*m = cell.empty() ? std::nullopt : std::optional<int>(integer<int>());
  }
  void operator()(std::optional<double> TrialRecord::*m) const {
    record.*m = cell.empty() ? std::nullopt : std::optional<double>(real());
  }
  void operator()(std::vector<double> TrialRecord::*m) const {
    std::vector<double> values;
    for (const std::string_view word : splitWords(cell)) {
      const std::optional<double> value = parseDouble(word);
      if (!value) {
        bad("a list of numbers");
      }
      values.push_back(*value);
    }
    record.*m = std::move(values);
  }
};

} // namespace

std::vector<std::string> toRow(const TrialRecord& record, std::span<const std::string> header) {
  std::vector<std::string> row;
  row.reserve(header.size());
  for (const std::string& column : header) {
    if (const Field* field = fieldNamed(column)) {
      row.push_back(std::visit(CellWriter{record, field->decimals}, field->member));
      continue;
    }
    const auto condition =
        std::find_if(record.conditions.begin(), record.conditions.end(),
                     [&](const auto& factorLevel) { return factorLevel.first == column; });
    if (condition == record.conditions.end()) {
      throw StateError("results::toRow",
                       fmt::format("the record has no level for factor column '{}'", column));
    }
    row.push_back(condition->second);
  }
  return row;
}

TrialRecord fromRow(std::span<const std::string> header, std::span<const std::string> row,
                    std::string_view file, std::size_t line) {
  requireState(row.size() == header.size(), "results::fromRow",
               "the row has another field count than the header");
  TrialRecord record;
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (const Field* field = fieldNamed(header[i])) {
      const SourceLocation where{std::string(file), static_cast<int>(line), 0,
                                 fmt::format("column '{}'", header[i])};
      std::visit(CellReader{record, row[i], where}, field->member);
    } else {
      record.conditions.emplace_back(header[i], row[i]);
    }
  }
  return record;
}

std::vector<TrialRecord> recordsOf(std::string_view file, const SessionFileContents& contents) {
  std::vector<TrialRecord> records;
  records.reserve(contents.rows.size());
  for (std::size_t r = 0; r < contents.rows.size(); ++r) {
    records.push_back(fromRow(contents.header, contents.rows[r], file, r + 2));
  }
  return records;
}

void requireColumns(std::string_view file, std::span<const std::string> header,
                    std::initializer_list<std::string_view> names) {
  for (const std::string_view name : names) {
    columnPosition(file, header, name); // throws for a missing one
  }
}

} // namespace depthcue::results

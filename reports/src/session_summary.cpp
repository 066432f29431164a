#include "depthcue/reports/session_summary.hpp"

#include "depthcue/analysis/descriptives.hpp"
#include "depthcue/reports/format.hpp"
#include "depthcue/results/csv_field.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <map>

namespace depthcue::reports {

namespace {

using analysis::median;
using results::Table;

// Main-trial answers and reaction times of one cell of a summary.
struct Tally {
  double correct = 0.0;
  std::size_t answers = 0;
  std::vector<double> rtsMs;

  std::optional<double> proportionCorrect() const {
    return answers > 0 ? std::optional(correct / static_cast<double>(answers)) : std::nullopt;
  }
};

// Tallies the main (non-practice) rows of `pooled` under the key `keyOf(row)` gives.
template <typename Key, typename KeyOf>
std::map<Key, Tally> tallyMainTrials(const Table& pooled, KeyOf&& keyOf) {
  const std::size_t cPractice = pooled.columnIndex("practice");
  const std::size_t cCorrect = pooled.columnIndex("correct");
  const std::size_t cRt = pooled.columnIndex("reaction_time_ms");
  std::map<Key, Tally> tallies;
  for (std::size_t r = 0; r < pooled.rowCount(); ++r) {
    if (pooled.cell(r, cPractice) == "1") {
      continue;
    }
    Tally& tally = tallies[keyOf(r)];
    if (const auto c = pooled.number(r, cCorrect)) {
      tally.correct += *c;
      ++tally.answers;
    }
    if (const auto rt = pooled.number(r, cRt)) {
      tally.rtsMs.push_back(*rt);
    }
  }
  return tallies;
}

} // namespace

std::vector<ConditionSummary> conditionSummaries(const Table& pooled) {
  const std::size_t cKind = pooled.columnIndex("display_kind");
  const std::size_t cLevel = pooled.columnIndex("stimulus_level");
  using Key = std::pair<std::string, std::optional<double>>;
  const auto tallies = tallyMainTrials<Key>(pooled, [&](std::size_t r) {
    return Key{std::string(pooled.cell(r, cKind)), pooled.number(r, cLevel)};
  });
  std::vector<ConditionSummary> out;
  for (const auto& [key, tally] : tallies) {
    out.push_back(ConditionSummary{key.first, key.second, tally.answers, tally.proportionCorrect(),
                                   median(tally.rtsMs)});
  }
  return out;
}

std::vector<SessionScore> sessionScores(const Table& pooled) {
  const std::size_t cSession = pooled.columnIndex("session");
  const std::size_t cSubject = pooled.columnIndex("subject");
  const std::size_t cKind = pooled.columnIndex("display_kind");
  // Keyed by display and session: one subject's sessions on two displays share a name.
  using Key = std::pair<std::string, std::string>;
  std::map<Key, std::string> subjects;
  const auto tallies = tallyMainTrials<Key>(pooled, [&](std::size_t r) {
    Key key{std::string(pooled.cell(r, cKind)), std::string(pooled.cell(r, cSession))};
    subjects[key] = pooled.cell(r, cSubject);
    return key;
  });
  std::vector<SessionScore> out;
  for (const auto& [key, tally] : tallies) {
    out.push_back(SessionScore{key.second, subjects.at(key), key.first, tally.proportionCorrect(),
                               median(tally.rtsMs)});
  }
  return out;
}

std::string conditionText(std::span<const ConditionSummary> conditions) {
  std::string out = "per condition (main trials, all subjects):\n";
  out += fmt::format("  {:<14} {:>10} {:>7} {:>10} {:>14}\n", "display", "level", "trials",
                     "correct", "median rt ms");
  for (const ConditionSummary& c : conditions) {
    const std::string level = c.level ? fmt::format("{:.6g}", *c.level) : std::string("-");
    const std::string rt = c.medianRtMs ? fmt::format("{:.1f}", *c.medianRtMs) : std::string("NA");
    out += fmt::format("  {:<14} {:>10} {:>7} {:>9.1f}% {:>14}\n", c.displayKind, level, c.trials,
                       100.0 * c.proportionCorrect.value_or(0.0), rt);
  }
  return out;
}

std::string sessionScoresCsv(std::span<const SessionScore> scores) {
  const std::vector<std::string> header = {"session", "subject", "display_kind",
                                           "proportion_correct", "median_rt_ms"};
  std::string csv = results::csvRecord(header);
  for (const SessionScore& s : scores) {
    const std::vector<std::string> row = {s.session, s.subject, s.displayKind,
                                          exactCsv(s.proportionCorrect), exactCsv(s.medianRtMs)};
    csv += results::csvRecord(row);
  }
  return csv;
}

} // namespace depthcue::reports

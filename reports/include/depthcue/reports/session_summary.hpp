#pragma once

// Summaries of pooled session files (result-schema columns session, subject, display_kind,
// practice, stimulus_level, correct, reaction_time_ms), over the main trials only: per
// display and condition, and one score per session as a study analyses them.

#include "depthcue/results/table.hpp"

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace depthcue::reports {

struct ConditionSummary {
  std::string displayKind;
  std::optional<double> level; // the stimulus level; empty where the cell is missing
  std::size_t trials = 0;      // main trials with a correct value
  std::optional<double> proportionCorrect;
  std::optional<double> medianRtMs;
};

struct SessionScore {
  std::string session, subject, displayKind;
  std::optional<double> proportionCorrect;
  std::optional<double> medianRtMs;
};

// Sorted by display kind, then level (missing first).
std::vector<ConditionSummary> conditionSummaries(const results::Table& pooled);
// Sorted by display kind, then session.
std::vector<SessionScore> sessionScores(const results::Table& pooled);

// "per condition (main trials, all subjects):" and a fixed-width table.
std::string conditionText(std::span<const ConditionSummary> conditions);
// A CSV table with the columns session, subject, display_kind, proportion_correct,
// median_rt_ms (17 digits; an empty cell where undefined), for `analyze`.
std::string sessionScoresCsv(std::span<const SessionScore> scores);

} // namespace depthcue::reports

#pragma once

// `depthcue analyze FILE... --adaptive`: every adaptive track of every session in the pooled
// result files, replayed from its rows' levels and answers alone and checked against the
// adaptive_state each row stored, summarised as at the session's end (adaptive_summary.hpp),
// then the thresholds' group statistics per --by group and track id.
//
// A session's tracks need its protocol's definitions: the rows name it by protocol_sha256, and
// it is taken from the --protocol files (matched by SHA-256) or else from the path its file's
// sidecar records.

#include "depthcue/experiments/adaptive_summary.hpp"
#include "depthcue/reports/format.hpp"
#include "depthcue/reports/json_layout.hpp"
#include "depthcue/reports/row_source.hpp"
#include "depthcue/results/table.hpp"

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace depthcue::experiments {

struct AdaptiveRequest {
  std::vector<std::string> by; // columns that group the tracks; constant within a track
  std::vector<std::filesystem::path> protocols;
};

// One track of one session, replayed.
struct ReplayedTrack {
  std::string session, subject;
  std::vector<std::string> groupValues; // of request.by
  TrackSummary summary;
  // The sequence, for the plots: trial index, level and answer per trial, and whether that
  // trial's answer made a reversal (whose level is the trial's level).
  std::vector<std::size_t> trialIndex;
  std::vector<double> levels;
  std::vector<bool> correct;
  std::vector<bool> reversal;
  // QUEST: the posterior after the last trial over its log10 grid.
  std::vector<double> gridLog10, posterior;
};

// The thresholds of one --by group and track id. Log-scale tracks (QUEST, log staircases) are
// pooled in log10: the mean is the geometric mean, sd in log10, the interval back-transformed.
struct GroupThresholds {
  std::vector<std::string> groupValues;
  std::string track;
  bool logScale = false;
  std::size_t sessions = 0;            // tracks with an estimate
  std::size_t withoutEstimate = 0;     // staircases with fewer than k reversals
  std::optional<double> mean, sd;      // sd needs two estimates
  std::optional<double> ciLow, ciHigh; // 95 %, Student t on n − 1
};

struct AdaptiveReport {
  AdaptiveRequest request;
  reports::RowSource source;
  std::vector<ReplayedTrack> tracks; // sessions in order of first row, tracks in protocol order
  std::vector<GroupThresholds> groups;
};

// Throws InputError located at the row for a track that is not the protocol's, a level that
// is not the one the replayed track hands out, an answer that is not 0/1, an adaptive_state
// that differs from the replay, a --by value that changes within a track or a --where that
// keeps part of one; and for rows whose protocol is not found.
AdaptiveReport adaptiveReport(const results::Table& table, const AdaptiveRequest& request,
                              const std::vector<results::RowFilter>& filters);

reports::Json toJson(const AdaptiveReport& report);
std::string render(const AdaptiveReport& report, reports::Format format);

} // namespace depthcue::experiments

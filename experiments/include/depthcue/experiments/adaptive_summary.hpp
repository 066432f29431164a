#pragma once

// What an adaptive track says at the end of a session: its threshold estimate and how sure it
// is, and whether it ran to its stop rule or was cut short. One summary per track, the same
// whether it comes from a session's live tracks or from tracks replayed from result rows
// (`depthcue analyze --adaptive`).
//
// Staircase: the mean of the last K reversal levels (K = the protocol's thresholdReversals),
// on the staircase's own scale (log: the geometric mean), with the sample SD of those K
// levels (log: in log10 units); no estimate while there are fewer than K reversals. The
// convergence point is the level the sequence has moved to after its last trial (the level a
// next trial would get).
// QUEST: the posterior mean of log10 T (the final estimate, 10^mean), its SD, the mode and
// the 2.5 / 97.5 % quantiles (a 95 % credible interval), in log10 and in the parameter's
// units.

#include "depthcue/experiments/adaptive_tracks.hpp"

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace depthcue::experiments {

struct StaircaseEstimate {
  int k = 0; // reversals the threshold averages (thresholdReversals)
  bool logScale = false;
  std::vector<double> reversalLevels; // every reversal, in order
  std::optional<double> mean;         // of the last k; nullopt with fewer than k reversals
  std::optional<double> sd;           // sample SD of the last k (log scale: log10); k >= 2
  double convergenceLevel = 0.0;      // the level after the last trial
};

struct QuestEstimate {
  double meanLog10 = 0.0, sdLog10 = 0.0, modeLog10 = 0.0;
  double lowLog10 = 0.0, highLog10 = 0.0; // 2.5 % and 97.5 % posterior quantiles
};

struct TrackSummary {
  std::string id, parameter;
  int trials = 0, maxTrials = 0;
  bool finished = false; // its stop rule was met; otherwise the session cut it short
  std::string stopRule;  // what ended it, or "cut short after N of M trials"
  std::optional<StaircaseEstimate> staircase;
  std::optional<QuestEstimate> quest;

  // The threshold in the parameter's units (staircase mean / 10^posterior mean); nullopt for
  // a staircase with fewer than k reversals.
  std::optional<double> estimate() const;
  // Whether thresholds of this track are pooled in log10 (QUEST, log-scale staircases).
  bool logScale() const;
  std::string_view procedure() const; // "staircase" or "quest"
};

TrackSummary summarizeTrack(const AdaptiveTracks& tracks, std::size_t track);
std::vector<TrackSummary> summarizeTracks(const AdaptiveTracks& tracks);

// One line per track, for the command line and the console, e.g.
//   track q (QUEST, depthMm): threshold 24.3568, 95 % credible interval [19.602, 30.0589];
//   log10 1.38662 (SD 0.0471073, interval [1.2923, 1.47797]), mode 24.3272; finished: 40 of
//   40 trials
std::string trackSummaryLine(const TrackSummary& summary);
// The summary as one JSON object on one line (keys snake_case, numbers {:.17g}, null where
// undefined), for the session's sidecar; the keys are those of docs/results-format.md.
std::string trackSummaryJson(const TrackSummary& summary);

} // namespace depthcue::experiments

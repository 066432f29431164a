#include "depthcue/experiments/adaptive_summary.hpp"

#include "depthcue/analysis/descriptives.hpp"
#include "depthcue/core/json_text.hpp"
#include "depthcue/reports/format.hpp"

#include <cmath>
#include <fmt/format.h>

namespace depthcue::experiments {

namespace {

using reports::human;

StaircaseEstimate staircaseEstimate(const Staircase& s) {
  const protocols::StaircaseDefinition& d = s.definition();
  StaircaseEstimate e;
  e.k = d.thresholdReversals;
  e.logScale = d.scale == protocols::StepScale::Log10;
  e.reversalLevels = s.reversalLevels();
  e.convergenceLevel = s.level();
  // The staircase's own threshold (nullopt before k reversals); the SD is of the same k
  // levels on the same scale, from the one-way report's descriptives.
  e.mean = s.threshold();
  const auto k = static_cast<std::size_t>(e.k);
  if (!e.mean || k < 2) {
    return e;
  }
  std::vector<double> last;
  for (std::size_t i = e.reversalLevels.size() - k; i < e.reversalLevels.size(); ++i) {
    last.push_back(e.logScale ? std::log10(e.reversalLevels[i]) : e.reversalLevels[i]);
  }
  e.sd = analysis::describe({"", std::move(last)}).sd;
  return e;
}

QuestEstimate questEstimate(const Quest& q) {
  QuestEstimate e;
  e.meanLog10 = q.meanLog10();
  e.sdLog10 = q.sdLog10();
  e.modeLog10 = q.modeLog10();
  e.lowLog10 = q.quantileLog10(0.025);
  e.highLog10 = q.quantileLog10(0.975);
  return e;
}

std::string stopRule(const AdaptiveTracks& tracks, std::size_t track, int trials, int maxTrials) {
  if (!tracks.finished(track)) {
    return fmt::format("cut short after {} of {} trials", trials, maxTrials);
  }
  if (const Staircase* s = tracks.staircase(track)) {
    const auto& stop = s->definition().stopReversals;
    if (stop && s->reversals() >= *stop) {
      return fmt::format("finished: {} reversals after {} trials", s->reversals(), trials);
    }
  }
  return fmt::format("finished: {} of {} trials", trials, maxTrials);
}

std::string jsonNumber(const std::optional<double>& x) {
  return x && std::isfinite(*x) ? fmt::format("{:.17g}", *x) : std::string("null");
}

double power10(double log10Value) {
  return std::pow(10.0, log10Value);
}

} // namespace

std::optional<double> TrackSummary::estimate() const {
  if (quest) {
    return power10(quest->meanLog10);
  }
  return staircase ? staircase->mean : std::nullopt;
}

bool TrackSummary::logScale() const {
  return quest.has_value() || (staircase && staircase->logScale);
}

std::string_view TrackSummary::procedure() const {
  return quest ? "quest" : "staircase";
}

TrackSummary summarizeTrack(const AdaptiveTracks& tracks, std::size_t track) {
  TrackSummary s;
  s.id = tracks.id(track);
  s.parameter = tracks.parameter(track);
  s.trials = tracks.trials(track);
  if (const Staircase* staircase = tracks.staircase(track)) {
    s.maxTrials = staircase->definition().maxTrials;
    s.staircase = staircaseEstimate(*staircase);
  } else {
    const Quest& quest = *tracks.quest(track);
    s.maxTrials = quest.definition().maxTrials;
    s.quest = questEstimate(quest);
  }
  s.finished = tracks.finished(track);
  s.stopRule = stopRule(tracks, track, s.trials, s.maxTrials);
  return s;
}

std::vector<TrackSummary> summarizeTracks(const AdaptiveTracks& tracks) {
  std::vector<TrackSummary> out;
  for (std::size_t i = 0; i < tracks.size(); ++i) {
    out.push_back(summarizeTrack(tracks, i));
  }
  return out;
}

std::string trackSummaryLine(const TrackSummary& s) {
  std::string line;
  if (const auto& q = s.quest) {
    line = fmt::format("track {} (QUEST, {}): threshold {}, 95 % credible interval [{}, {}]; "
                       "log10 {} (SD {}, interval [{}, {}]), mode {}",
                       s.id, s.parameter, human(power10(q->meanLog10)), human(power10(q->lowLog10)),
                       human(power10(q->highLog10)), human(q->meanLog10), human(q->sdLog10),
                       human(q->lowLog10), human(q->highLog10), human(power10(q->modeLog10)));
  } else {
    const StaircaseEstimate& e = *s.staircase;
    const auto count = e.reversalLevels.size();
    if (e.mean) {
      line = fmt::format("track {} (staircase, {}): threshold {}, {}mean of the last {} of {} "
                         "reversals (SD {}{})",
                         s.id, s.parameter, human(*e.mean), e.logScale ? "geometric " : "", e.k,
                         count, human(e.sd), e.logScale ? " log10" : "");
    } else {
      line = fmt::format("track {} (staircase, {}): no threshold: {} reversal{} of the {} it "
                         "averages",
                         s.id, s.parameter, count, count == 1 ? "" : "s", e.k);
    }
    line += fmt::format("; converged to {}", human(e.convergenceLevel));
  }
  return line + "; " + s.stopRule;
}

std::string trackSummaryJson(const TrackSummary& s) {
  std::string out =
      fmt::format("{{\"id\": {}, \"parameter\": {}, \"procedure\": \"{}\", \"trials\": {}, "
                  "\"max_trials\": {}, \"finished\": {}, \"stop\": {}, \"estimate\": {}",
                  jsonString(s.id), jsonString(s.parameter), s.procedure(), s.trials, s.maxTrials,
                  s.finished ? "true" : "false", jsonString(s.stopRule), jsonNumber(s.estimate()));
  if (const auto& q = s.quest) {
    out += fmt::format(", \"mean_log10\": {}, \"sd_log10\": {}, \"mode_log10\": {}, "
                       "\"ci95_low_log10\": {}, \"ci95_high_log10\": {}, \"mode\": {}, "
                       "\"ci95_low\": {}, \"ci95_high\": {}",
                       jsonNumber(q->meanLog10), jsonNumber(q->sdLog10), jsonNumber(q->modeLog10),
                       jsonNumber(q->lowLog10), jsonNumber(q->highLog10),
                       jsonNumber(power10(q->modeLog10)), jsonNumber(power10(q->lowLog10)),
                       jsonNumber(power10(q->highLog10)));
  } else {
    const StaircaseEstimate& e = *s.staircase;
    std::string levels;
    for (std::size_t i = 0; i < e.reversalLevels.size(); ++i) {
      levels += fmt::format("{}{:.17g}", i == 0 ? "" : ", ", e.reversalLevels[i]);
    }
    out +=
        fmt::format(", \"scale\": \"{}\", \"k\": {}, \"reversals\": {}, \"sd\": {}, "
                    "\"sd_units\": \"{}\", \"convergence_level\": {}, \"reversal_levels\": [{}]",
                    e.logScale ? "log" : "linear", e.k, e.reversalLevels.size(), jsonNumber(e.sd),
                    e.logScale ? "log10" : "level", jsonNumber(e.convergenceLevel), levels);
  }
  return out + "}";
}

} // namespace depthcue::experiments

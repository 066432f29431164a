#include "depthcue/experiments/adaptive_report.hpp"

#include "depthcue/analysis/descriptives.hpp"
#include "depthcue/core/error.hpp"
#include "depthcue/core/quoted_text.hpp"
#include "depthcue/protocols/protocol.hpp"
#include "depthcue/results/csv_field.hpp"
#include "depthcue/results/provenance.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <map>
#include <memory>
#include <set>

namespace depthcue::experiments {

namespace fs = std::filesystem;
using reports::exactCsv;
using reports::human;
using reports::Json;
using reports::Rows;

namespace {

// The protocols a report may use, loaded once each and found by SHA-256.
class ProtocolShelf {
public:
  explicit ProtocolShelf(const std::vector<fs::path>& given) {
    for (const fs::path& path : given) {
      add(path);
    }
  }

  // The protocol of `sha256` for the rows of `resultsFile`: a --protocol file, else the one
  // its sidecar names.
  const protocols::Protocol& find(const std::string& sha256, const results::Table& table,
                                  std::size_t row) {
    if (const auto it = bySha_.find(sha256); it != bySha_.end()) {
      return *it->second;
    }
    const std::string& file = table.files()[table.origin(row).file];
    std::string tried;
    const auto kept = results::readKeptProvenance(results::sidecarPath(file));
    if (kept && !kept->protocolPath.empty()) {
      const fs::path path = kept->protocolPath;
      std::error_code ec;
      if (fs::is_regular_file(path, ec)) {
        const protocols::Protocol& p = add(path);
        if (p.sha256() == sha256) {
          return p;
        }
        tried = fmt::format(" (its sidecar names {}, whose SHA-256 is {})",
                            quotedText(path.string()), p.sha256());
      } else {
        tried =
            fmt::format(" (its sidecar names {}, which is not there)", quotedText(path.string()));
      }
    }
    throw InputError(fmt::format("no protocol with SHA-256 {} was given{}; name it with "
                                 "--protocol FILE",
                                 sha256, tried),
                     table.sourceLocation(row, "column 'protocol_sha256'"));
  }

private:
  const protocols::Protocol& add(const fs::path& path) {
    auto p = std::make_shared<const protocols::Protocol>(protocols::loadProtocol(path));
    kept_.push_back(p);
    bySha_.emplace(p->sha256(), p); // the first of two identical files wins; they are equal
    return *p;
  }

  std::vector<std::shared_ptr<const protocols::Protocol>> kept_;
  std::map<std::string, std::shared_ptr<const protocols::Protocol>> bySha_;
};

struct Columns {
  std::size_t session, subject, protocolSha, trial, adaptive, level, correct, state;
  std::vector<std::size_t> by;

  Columns(const results::Table& t, const std::vector<std::string>& byNames)
      : session(t.columnIndex("session")), subject(t.columnIndex("subject")),
        protocolSha(t.columnIndex("protocol_sha256")), trial(t.columnIndex("trial")),
        adaptive(t.columnIndex("adaptive")), level(t.columnIndex("stimulus_level")),
        correct(t.columnIndex("correct")), state(t.columnIndex("adaptive_state")) {
    for (const std::string& name : byNames) {
      by.push_back(t.columnIndex(name));
    }
  }
};

// The rows of one session file's session, in file order.
struct SessionRows {
  std::size_t file = 0;
  std::string session;
  std::vector<std::size_t> rows;
};

std::vector<SessionRows> sessionsOf(const results::Table& t, const Columns& c) {
  std::vector<SessionRows> sessions;
  std::map<std::pair<std::size_t, std::string>, std::size_t> index;
  for (std::size_t r = 0; r < t.rowCount(); ++r) {
    const auto key = std::pair{t.origin(r).file, std::string(t.cell(r, c.session))};
    auto [it, added] = index.emplace(key, sessions.size());
    if (added) {
      sessions.push_back({key.first, key.second, {}});
    }
    sessions[it->second].rows.push_back(r);
  }
  return sessions;
}

// Replays one session's tracks; the rows of each track in `trackRows`.
std::vector<ReplayedTrack> replaySession(const results::Table& t, const Columns& c,
                                         const SessionRows& session,
                                         const protocols::Protocol& protocol,
                                         std::vector<std::vector<std::size_t>>& trackRows) {
  AdaptiveTracks tracks(protocol);
  std::vector<ReplayedTrack> replayed(tracks.size());
  trackRows.assign(tracks.size(), {});
  const std::size_t first = session.rows.front();
  for (ReplayedTrack& r : replayed) {
    r.session = session.session;
    r.subject = std::string(t.cell(first, c.subject));
  }
  for (const std::size_t row : session.rows) {
    const std::string_view id = t.cell(row, c.adaptive);
    if (id.empty()) {
      continue;
    }
    std::size_t k = 0;
    while (k < tracks.size() && tracks.id(k) != id) {
      ++k;
    }
    if (k == tracks.size()) {
      throw InputError(fmt::format("{} is not a track of protocol {}", quotedShortText(id),
                                   quotedText(protocol.sourceName())),
                       t.sourceLocation(row, "column 'adaptive'"));
    }
    if (tracks.finished(k)) {
      throw InputError(fmt::format("track '{}' had already finished: a replay takes no more "
                                   "trials",
                                   tracks.id(k)),
                       t.sourceLocation(row, "column 'adaptive'"));
    }
    const std::optional<double> level = t.number(row, c.level);
    if (!level || *level != tracks.level(k)) {
      throw InputError(fmt::format("{} is not the level track '{}' hands out here ({:.17g}) "
                                   "when its earlier rows are replayed",
                                   level ? fmt::format("{:.17g}", *level) : std::string("empty"),
                                   tracks.id(k), tracks.level(k)),
                       t.sourceLocation(row, "column 'stimulus_level'"));
    }
    const std::string_view answer = t.cell(row, c.correct);
    if (answer != "0" && answer != "1") {
      throw InputError(
          fmt::format("{} is not an answer of an adaptive trial (0 or 1)", quotedShortText(answer)),
          t.sourceLocation(row, "column 'correct'"));
    }
    const int reversalsBefore =
        tracks.staircase(k) != nullptr ? tracks.staircase(k)->reversals() : 0;
    tracks.record(k, answer == "1");
    if (tracks.serialize() != t.cell(row, c.state)) {
      throw InputError("differs from the state replaying the rows' levels and answers gives "
                       "(the file was edited, or written by another procedure)",
                       t.sourceLocation(row, "column 'adaptive_state'"));
    }
    ReplayedTrack& r = replayed[k];
    const std::optional<double> trial = t.number(row, c.trial);
    if (!trial || *trial < 0.0 || *trial != std::floor(*trial) || *trial > 1e15) {
      throw InputError(fmt::format("{} is not a trial number (a whole number >= 0)",
                                   quotedShortText(t.cell(row, c.trial))),
                       t.sourceLocation(row, "column 'trial'"));
    }
    r.trialIndex.push_back(static_cast<std::size_t>(*trial));
    r.levels.push_back(*level);
    r.correct.push_back(answer == "1");
    r.reversal.push_back(tracks.staircase(k) != nullptr &&
                         tracks.staircase(k)->reversals() > reversalsBefore);
    trackRows[k].push_back(row);
  }
  for (std::size_t k = 0; k < tracks.size(); ++k) {
    replayed[k].summary = summarizeTrack(tracks, k);
    if (const Quest* q = tracks.quest(k)) {
      replayed[k].gridLog10 = q->gridLog10();
      replayed[k].posterior = q->posterior();
    }
  }
  return replayed;
}

// The --by values of a track's rows, which must not change within it.
std::vector<std::string> groupValues(const results::Table& t, const Columns& c,
                                     const std::vector<std::string>& names,
                                     const std::vector<std::size_t>& rows,
                                     const std::string& track) {
  std::vector<std::string> values;
  for (std::size_t b = 0; b < c.by.size(); ++b) {
    const std::string_view v = t.cell(rows.front(), c.by[b]);
    for (const std::size_t row : rows) {
      if (t.cell(row, c.by[b]) != v) {
        throw InputError(fmt::format("--by {}: {} changes within track '{}' (its first row has "
                                     "{}); a track's rows form one group",
                                     names[b], quotedShortText(t.cell(row, c.by[b])), track,
                                     quotedShortText(v)),
                         t.sourceLocation(row, fmt::format("column '{}'", names[b])));
      }
    }
    values.emplace_back(v);
  }
  return values;
}

GroupThresholds groupStatistics(std::vector<double> estimates, bool logScale) {
  GroupThresholds g;
  g.logScale = logScale;
  g.sessions = estimates.size();
  if (estimates.empty()) {
    return g;
  }
  for (double& e : estimates) {
    e = logScale ? std::log10(e) : e;
  }
  // The one-way report's descriptives: mean, SD and the Student-t interval of the mean.
  const analysis::GroupDescriptives d = analysis::describe({"", std::move(estimates)});
  const auto back = [logScale](double x) { return logScale ? std::pow(10.0, x) : x; };
  g.mean = back(d.mean);
  g.sd = d.sd;
  if (d.ciLow) {
    g.ciLow = back(*d.ciLow);
    g.ciHigh = back(*d.ciHigh);
  }
  return g;
}

std::vector<GroupThresholds> groupThresholds(const std::vector<ReplayedTrack>& tracks) {
  std::vector<GroupThresholds> groups;
  std::vector<std::pair<std::vector<std::string>, std::string>> keys;
  std::vector<std::vector<double>> estimates;
  std::vector<std::size_t> without;
  std::vector<bool> logScale;
  for (const ReplayedTrack& t : tracks) {
    const auto key = std::pair{t.groupValues, t.summary.id};
    auto it = std::find(keys.begin(), keys.end(), key);
    if (it == keys.end()) {
      keys.push_back(key);
      estimates.emplace_back();
      without.push_back(0);
      logScale.push_back(t.summary.logScale());
      it = keys.end() - 1;
    }
    const auto i = static_cast<std::size_t>(it - keys.begin());
    if (const auto e = t.summary.estimate()) {
      estimates[i].push_back(*e);
    } else {
      ++without[i];
    }
  }
  for (std::size_t i = 0; i < keys.size(); ++i) {
    GroupThresholds g = groupStatistics(estimates[i], logScale[i]);
    g.groupValues = keys[i].first;
    g.track = keys[i].second;
    g.withoutEstimate = without[i];
    groups.push_back(std::move(g));
  }
  return groups;
}

} // namespace

AdaptiveReport adaptiveReport(const results::Table& table, const AdaptiveRequest& request,
                              const std::vector<results::RowFilter>& filters) {
  AdaptiveReport report;
  report.request = request;
  const std::vector<std::size_t> kept = reports::selectRows(table, filters, report.source);
  const std::set<std::size_t> keptRows(kept.begin(), kept.end());
  const Columns c(table, request.by);
  ProtocolShelf shelf(request.protocols);
  for (const SessionRows& session : sessionsOf(table, c)) {
    const bool adaptive = std::any_of(session.rows.begin(), session.rows.end(), [&](std::size_t r) {
      return !table.cell(r, c.adaptive).empty();
    });
    // A session --where leaves out entirely is not replayed: its protocol need not be found
    // nor its rows be sound.
    const bool anyKept = std::any_of(session.rows.begin(), session.rows.end(),
                                     [&](std::size_t r) { return keptRows.count(r) > 0; });
    if (!adaptive || !anyKept) {
      continue;
    }
    const std::size_t first = session.rows.front();
    const protocols::Protocol& protocol =
        shelf.find(std::string(table.cell(first, c.protocolSha)), table, first);
    std::vector<std::vector<std::size_t>> trackRows;
    std::vector<ReplayedTrack> replayed = replaySession(table, c, session, protocol, trackRows);
    for (std::size_t k = 0; k < replayed.size(); ++k) {
      const std::vector<std::size_t>& rows = trackRows[k];
      if (rows.empty()) {
        continue; // a track without trials in this file says nothing
      }
      const auto in = std::count_if(rows.begin(), rows.end(),
                                    [&](std::size_t r) { return keptRows.count(r) > 0; });
      if (in == 0) {
        continue;
      }
      if (static_cast<std::size_t>(in) != rows.size()) {
        const auto out = *std::find_if(rows.begin(), rows.end(),
                                       [&](std::size_t r) { return keptRows.count(r) == 0; });
        throw InputError(fmt::format("--where {} keeps some rows of track '{}' of session {} "
                                     "but not this one; a track is kept or left out whole",
                                     reports::filterText(filters), replayed[k].summary.id,
                                     quotedShortText(session.session)),
                         table.sourceLocation(out));
      }
      replayed[k].groupValues = groupValues(table, c, request.by, rows, replayed[k].summary.id);
      report.tracks.push_back(std::move(replayed[k]));
    }
  }
  if (report.tracks.empty()) {
    throw InputError("no adaptive trials in the selected rows (column 'adaptive' is empty "
                     "throughout)");
  }
  report.groups = groupThresholds(report.tracks);
  return report;
}

namespace {

std::string groupLabel(const std::vector<std::string>& values) {
  std::string label;
  for (const std::string& v : values) {
    label += (label.empty() ? "" : ", ") + v;
  }
  return label.empty() ? std::string("all") : label;
}

Rows trackRows(const AdaptiveReport& r) {
  Rows rows;
  std::vector<std::string> header;
  for (const std::string& b : r.request.by) {
    header.push_back(b);
  }
  for (const char* h : {"session", "track", "procedure", "trials", "finished", "threshold", "sd",
                        "cred95 low", "cred95 high", "reversals", "k", "converged"}) {
    header.emplace_back(h);
  }
  rows.push_back(header);
  for (const ReplayedTrack& t : r.tracks) {
    std::vector<std::string> row = t.groupValues;
    const TrackSummary& s = t.summary;
    row.push_back(t.session);
    row.push_back(s.id);
    row.emplace_back(s.procedure());
    row.push_back(fmt::format("{}/{}", s.trials, s.maxTrials));
    row.push_back(s.finished ? "yes" : "cut short");
    row.push_back(human(s.estimate()));
    if (s.quest) {
      row.push_back(human(s.quest->sdLog10) + " log10");
      row.push_back(human(std::pow(10.0, s.quest->lowLog10)));
      row.push_back(human(std::pow(10.0, s.quest->highLog10)));
      row.insert(row.end(), {"", "", ""});
    } else {
      const StaircaseEstimate& e = *s.staircase;
      row.push_back(human(e.sd) + (e.logScale && e.sd ? " log10" : ""));
      row.insert(row.end(), {"", ""});
      row.push_back(std::to_string(e.reversalLevels.size()));
      row.push_back(std::to_string(e.k));
      row.push_back(human(e.convergenceLevel));
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

Rows groupRows(const AdaptiveReport& r) {
  Rows rows = {{"group", "track", "n", "no estimate", "mean", "sd", "95% CI low", "95% CI high"}};
  for (const GroupThresholds& g : r.groups) {
    rows.push_back({groupLabel(g.groupValues), g.track, std::to_string(g.sessions),
                    std::to_string(g.withoutEstimate),
                    human(g.mean) + (g.logScale && g.mean ? " (geometric)" : ""),
                    human(g.sd) + (g.logScale && g.sd ? " log10" : ""), human(g.ciLow),
                    human(g.ciHigh)});
  }
  return rows;
}

std::string notes(const AdaptiveReport& r) {
  std::string out;
  for (const ReplayedTrack& t : r.tracks) {
    const TrackSummary& s = t.summary;
    if (s.staircase && !s.staircase->mean) {
      out += fmt::format("{} track {}: {} reversal(s), fewer than the {} its threshold averages: "
                         "no estimate\n",
                         t.session, s.id, s.staircase->reversalLevels.size(), s.staircase->k);
    }
    if (!s.finished) {
      out += fmt::format("{} track {}: {}\n", t.session, s.id, s.stopRule);
    }
  }
  return out;
}

std::string tables(const AdaptiveReport& r, std::string (*table)(const Rows&)) {
  std::string heading =
      fmt::format("adaptive tracks: {} from {}, replayed from their levels and "
                  "answers (each row's adaptive_state checked)",
                  reports::counted(r.tracks.size(), "track"), reports::rowsFromFiles(r.source));
  if (!r.request.by.empty()) {
    heading += fmt::format("; groups by {}", groupLabel(r.request.by));
  }
  if (!r.source.filters.empty()) {
    heading += fmt::format("; where {}", reports::filterText(r.source.filters));
  }
  std::string out = fmt::format("{}\n\n{}\nThresholds per group and track (log-scale tracks "
                                "pooled in log10; 95% CI: Student t):\n{}",
                                heading, table(trackRows(r)), table(groupRows(r)));
  if (const std::string text = notes(r); !text.empty()) {
    out += "\n" + text;
  }
  return out;
}

std::string csv(const AdaptiveReport& r) {
  std::vector<std::string> header = r.request.by;
  for (const char* h :
       {"session", "subject", "track", "parameter", "procedure", "trials", "max_trials", "finished",
        "estimate", "mean_log10", "sd_log10", "mode_log10", "ci95_low_log10", "ci95_high_log10",
        "scale", "k", "reversals", "sd", "convergence_level"}) {
    header.emplace_back(h);
  }
  std::string out = results::csvRecord(header);
  for (const ReplayedTrack& t : r.tracks) {
    const TrackSummary& s = t.summary;
    std::vector<std::string> row = t.groupValues;
    for (const std::string& v :
         {t.session, t.subject, s.id, s.parameter, std::string(s.procedure()),
          std::to_string(s.trials), std::to_string(s.maxTrials),
          std::string(s.finished ? "1" : "0"), exactCsv(s.estimate())}) {
      row.push_back(v);
    }
    if (const auto& q = s.quest) {
      for (const double v : {q->meanLog10, q->sdLog10, q->modeLog10, q->lowLog10, q->highLog10}) {
        row.push_back(exactCsv(v));
      }
      row.insert(row.end(), {"", "", "", "", ""});
    } else {
      const StaircaseEstimate& e = *s.staircase;
      row.insert(row.end(), {"", "", "", "", ""});
      row.push_back(e.logScale ? "log" : "linear");
      row.push_back(std::to_string(e.k));
      row.push_back(std::to_string(e.reversalLevels.size()));
      row.push_back(exactCsv(e.sd));
      row.push_back(exactCsv(e.convergenceLevel));
    }
    out += results::csvRecord(row);
  }
  return out;
}

Json trackJson(const ReplayedTrack& t, const std::vector<std::string>& by) {
  const TrackSummary& s = t.summary;
  Json group = Json::object();
  for (std::size_t b = 0; b < by.size(); ++b) {
    group[by[b]] = t.groupValues[b];
  }
  Json j = {{"group", group},
            {"session", t.session},
            {"subject", t.subject},
            {"id", s.id},
            {"parameter", s.parameter},
            {"procedure", s.procedure()},
            {"trials", s.trials},
            {"max_trials", s.maxTrials},
            {"finished", s.finished},
            {"stop", s.stopRule},
            {"estimate", reports::orNull(s.estimate())}};
  if (const auto& q = s.quest) {
    j["mean_log10"] = q->meanLog10;
    j["sd_log10"] = q->sdLog10;
    j["mode_log10"] = q->modeLog10;
    j["ci95_low_log10"] = q->lowLog10;
    j["ci95_high_log10"] = q->highLog10;
  } else {
    const StaircaseEstimate& e = *s.staircase;
    j["scale"] = e.logScale ? "log" : "linear";
    j["k"] = e.k;
    j["reversals"] = e.reversalLevels.size();
    j["sd"] = reports::orNull(e.sd);
    j["convergence_level"] = e.convergenceLevel;
    j["reversal_levels"] = e.reversalLevels;
  }
  return j;
}

} // namespace

Json toJson(const AdaptiveReport& r) {
  Json tracks = Json::array();
  for (const ReplayedTrack& t : r.tracks) {
    tracks.push_back(trackJson(t, r.request.by));
  }
  Json groups = Json::array();
  for (const GroupThresholds& g : r.groups) {
    Json group = Json::object();
    for (std::size_t b = 0; b < r.request.by.size(); ++b) {
      group[r.request.by[b]] = g.groupValues[b];
    }
    groups.push_back(Json{{"group", group},
                          {"track", g.track},
                          {"scale", g.logScale ? "log10" : "linear"},
                          {"n", g.sessions},
                          {"without_estimate", g.withoutEstimate},
                          {"mean", reports::orNull(g.mean)},
                          {"sd", reports::orNull(g.sd)},
                          {"ci95", g.ciLow ? Json::array({*g.ciLow, *g.ciHigh}) : Json(nullptr)}});
  }
  return Json{{"analysis", "adaptive"},  {"by", r.request.by},
              {"files", r.source.files}, {"where", reports::whereJson(r.source.filters)},
              {"rows", r.source.rows},   {"tracks", tracks},
              {"groups", groups}};
}

std::string render(const AdaptiveReport& report, reports::Format format) {
  switch (format) {
  case reports::Format::Json:
    return reports::jsonText(toJson(report), {"tracks", "groups"});
  case reports::Format::Csv:
    return csv(report);
  case reports::Format::Markdown:
    return tables(report, reports::markdownTable);
  case reports::Format::Text:
    break;
  }
  return tables(report, reports::textTable);
}

} // namespace depthcue::experiments

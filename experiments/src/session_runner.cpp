#include "depthcue/experiments/session_runner.hpp"

#include "depthcue/core/error.hpp"
#include "depthcue/core/quoted_text.hpp"
#include "depthcue/experiments/adaptive_tracks.hpp"
#include "depthcue/experiments/session.hpp"
#include "depthcue/results/provenance.hpp"
#include "depthcue/results/result_schema.hpp"
#include "depthcue/results/session_writer.hpp"
#include "depthcue/stimuli/digest.hpp"

#include <charconv>
#include <fmt/format.h>
#include <stdexcept>

namespace depthcue::experiments {

namespace fs = std::filesystem;

namespace {

std::string sanitise(std::string_view text) {
  std::string out;
  for (const char c : text) {
    const bool ok = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
                    c == '.' || c == '_' || c == '-';
    out += ok ? c : '_';
  }
  return out;
}

std::string optionalNumber(const std::optional<double>& value) {
  return value ? fmt::format("{:.17g}", *value) : std::string();
}

std::optional<std::size_t> parseIndex(std::string_view text) {
  std::size_t value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size()) {
    return std::nullopt;
  }
  return value;
}

// What a resumed file tells the runner: where to go on, and the adaptive state.
struct ResumePoint {
  std::optional<std::size_t> lastTrial;
  std::string adaptiveState;
  std::size_t adaptiveStateLine = 0; // the file line it came from (header: line 1)
  std::string firstStartedUtc;       // the first row's started_utc ("" without rows)
};

ResumePoint checkResumedRows(const fs::path& file, const results::SessionFileContents& contents,
                             const protocols::Protocol& protocol, const TrialPlan& plan,
                             const std::string& subject) {
  const auto& header = contents.header;
  const auto col = [&](std::string_view name) { return results::columnPosition(header, name); };
  const std::size_t cSubject = col("subject");
  const std::size_t cSha = col("protocol_sha256");
  const std::size_t cDisplay = col("display");
  const std::size_t cTrial = col("trial");
  const std::size_t cSeed = col("trial_seed");
  const std::size_t cState = col("adaptive_state");
  const std::size_t cStarted = col("started_utc");
  ResumePoint point;
  if (!contents.rows.empty()) {
    point.firstStartedUtc = contents.rows.front()[cStarted];
  }
  for (std::size_t r = 0; r < contents.rows.size(); ++r) {
    const auto& row = contents.rows[r];
    const std::string where = fmt::format("{}:{}", file.string(), r + 2);
    if (row[cSubject] != subject) {
      throw InputError(fmt::format("{}: the session is subject {}, not {}", where,
                                   quotedText(row[cSubject]), quotedText(subject)));
    }
    if (row[cSha] != protocol.sha256()) {
      throw InputError(fmt::format(
          "{}: written by a protocol with SHA-256 {}; this protocol's is {} (resume with the "
          "protocol file the session started with)",
          where, row[cSha], protocol.sha256()));
    }
    if (row[cDisplay] != protocol.display().name()) {
      throw InputError(fmt::format("{}: the session ran on display {}, not '{}'", where,
                                   quotedText(row[cDisplay]), protocol.display().name()));
    }
    const auto index = parseIndex(row[cTrial]);
    if (!index || *index >= plan.trials.size() || (point.lastTrial && *index <= *point.lastTrial)) {
      throw InputError(fmt::format("{}: column 'trial': {} is not the next trial of this "
                                   "session's plan",
                                   where, quotedText(row[cTrial])));
    }
    if (row[cSeed] != std::to_string(plan.trials[*index].seed)) {
      throw InputError(fmt::format("{}: column 'trial_seed': {} differs from the plan's seed {} "
                                   "for trial {}",
                                   where, quotedText(row[cSeed]), plan.trials[*index].seed,
                                   *index));
    }
    point.lastTrial = index;
    if (!row[cState].empty()) {
      point.adaptiveState = row[cState];
      point.adaptiveStateLine = r + 2;
    }
  }
  return point;
}

// The sidecar names the display file's SHA-256 and the refresh rate the session ran at; a
// display file edited in place keeps its name, so the name check alone would let a resumed
// session go on with other stimuli.
void checkResumedDisplay(const fs::path& sidecar, const results::KeptProvenance& kept,
                         const protocols::Protocol& protocol, double refreshHz) {
  if (kept.displaySha256 && *kept.displaySha256 != protocol.displaySha256()) {
    throw InputError(fmt::format("{}:{}: the session ran on a display file with SHA-256 {}; {} "
                                 "has {} (resume with the display file the session started with)",
                                 sidecar.string(), kept.displaySha256Line, *kept.displaySha256,
                                 protocol.displayFile().string(), protocol.displaySha256()));
  }
  if (kept.refreshHz && *kept.refreshHz != refreshHz) {
    throw InputError(fmt::format("{}:{}: the session ran at {:.17g} Hz; this display runs at "
                                 "{:.17g} Hz",
                                 sidecar.string(), kept.refreshHzLine, *kept.refreshHz, refreshHz));
  }
}

std::string optionalInteger(const std::optional<int>& value) {
  return value ? std::to_string(*value) : std::string();
}

std::string flipOffsetsMs(const std::vector<double>& flipTimesS) {
  std::string out;
  for (std::size_t i = 1; i < flipTimesS.size(); ++i) {
    out += fmt::format("{}{:.3f}", i > 1 ? " " : "", (flipTimesS[i] - flipTimesS[0]) * 1000.0);
  }
  return out;
}

} // namespace

std::string sessionStem(const protocols::Protocol& protocol, const std::string& subjectId) {
  return sanitise(fs::path(protocol.sourceName()).stem().string()) + "_" + sanitise(subjectId);
}

std::string sanitisedFileName(std::string_view text) {
  return sanitise(text);
}

RegeneratedTrial regenerateTrial(const Controller& controller, const TrialPlan& plan,
                                 const PlannedTrial& trial, std::optional<double> adaptiveLevel) {
  RegeneratedTrial out;
  out.spec = controller.specify(plan, trial, adaptiveLevel);
  out.prepared = controller.prepare(out.spec);
  out.digest = stimuli::digestHex(stimuli::sceneDigest(out.prepared.scene));
  return out;
}

struct SessionRunner::State {
  const protocols::Protocol& protocol;
  const Controller& controller;
  SessionOptions options;
  TrialPlan plan;
  std::vector<std::string> header;
  AdaptiveTracks tracks;
  std::optional<results::SessionWriter> writer;
  ResumePoint resumeAt;
  results::Provenance provenance;
  SessionResult result;
  std::string session;

  // Where next() stands: screens shown, the trial it is at, and the trial awaiting record().
  bool instructionsDone = false;
  bool inPractice = false;
  bool breakShownFor = false; // the break screen before trial `cursor`
  std::size_t cursor = 0;     // index into plan.trials
  std::optional<RegeneratedTrial> pending;
  RegeneratedTrial lastShown; // what the last RecordedTrial points into
  Answer lastAnswer;
  Score lastScore;
  bool endShown = false;
  bool finished = false;

  State(const protocols::Protocol& p, const Controller& c, const SessionOptions& o)
      : protocol(p), controller(c), options(o),
        plan(planTrials(p, subjectNumberFromId(o.subjectId))), tracks(p) {}

  void finish(std::string_view status) {
    provenance.status = std::string(status);
    provenance.endedUtc = results::utcNow();
    provenance.trialsCompleted = writer->rowsWritten();
    results::writeProvenance(result.sidecarFile, provenance);
    finished = true;
  }
};

SessionRunner::SessionRunner(const protocols::Protocol& protocol, const Controller& controller,
                             const SessionOptions& options, const SessionEnvironment& environment)
    : state_(std::make_unique<State>(protocol, controller, options)) {
  State& s = *state_;
  std::vector<std::string> factorNames;
  for (const protocols::Factor& f : protocol.factors()) {
    factorNames.push_back(f.name);
  }
  s.header = results::resultHeader(factorNames);
  const protocols::DisplayDescription& display = protocol.display();
  results::Provenance& provenance = s.provenance;
  provenance.startedUtc = results::utcNow();
  results::SessionFileContents resumed;
  if (options.resumeFile) {
    // Every check comes before anything opens the file for writing: a refused resume leaves
    // the file as it was, torn tail included.
    const fs::path& file = *options.resumeFile;
    resumed = results::readSessionFile(file);
    results::checkSessionHeader(file, resumed, s.header);
    s.resumeAt = checkResumedRows(file, resumed, protocol, s.plan, options.subjectId);
    if (!s.resumeAt.adaptiveState.empty()) {
      try {
        s.tracks.restore(s.resumeAt.adaptiveState);
      } catch (const InputError& e) {
        std::string_view what(e.what());
        constexpr std::string_view kPrefix = "adaptive state: ";
        if (what.substr(0, kPrefix.size()) == kPrefix) {
          what.remove_prefix(kPrefix.size());
        }
        throw InputError(fmt::format("{}:{}: column 'adaptive_state': {}", file.string(),
                                     s.resumeAt.adaptiveStateLine, what));
      }
    }
    s.result.rowsResumed = resumed.rows.size();
    s.result.tornBytesDropped = resumed.tornBytes;
    const fs::path sidecar = results::sidecarPath(file);
    if (auto kept = results::readKeptProvenance(sidecar)) {
      checkResumedDisplay(sidecar, *kept, protocol, s.plan.exposure.refreshHz);
      provenance.startedUtc = kept->startedUtc;
      provenance.resumedUtc = kept->resumedUtc;
    } else if (!s.resumeAt.firstStartedUtc.empty()) {
      // No sidecar (lost, or killed before it was written): the session began with its first
      // trial, whose start the file holds.
      provenance.startedUtc = s.resumeAt.firstStartedUtc;
    }
    provenance.resumedUtc.push_back(results::utcNow());
    s.writer.emplace(results::SessionWriter::resumeChecked(file, s.header, resumed));
  } else {
    s.writer.emplace(results::SessionWriter::createUnique(
        options.outDir, sessionStem(protocol, options.subjectId), s.header));
  }
  s.result.resultsFile = s.writer->path();
  s.result.sidecarFile = results::sidecarPath(s.writer->path());
  s.session = s.writer->path().stem().string();
  s.result.glRenderer = environment.glRenderer;
  provenance.session = s.session;
  provenance.subject = options.subjectId;
  provenance.resultsFile = s.writer->path().filename().string();
  provenance.depthcueVersion = options.depthcueVersion;
  provenance.gitSha = options.gitSha;
  provenance.protocolPath = protocol.sourceName();
  provenance.protocolSha256 = protocol.sha256();
  provenance.experiment = controller.info().id;
  provenance.displayPath = protocol.displayFile().string();
  provenance.displaySha256 = protocol.displaySha256();
  provenance.displayName = display.name();
  provenance.displayKind = std::string(protocols::displayKindName(display.kind()));
  provenance.glVendor = environment.glVendor;
  provenance.glRenderer = environment.glRenderer;
  provenance.glVersion = environment.glVersion;
  provenance.refreshHz = s.plan.exposure.refreshHz;
  provenance.clock = environment.clock;
  provenance.measuredRefreshHz = environment.measuredRefreshHz;
  provenance.vblankTiming = environment.vblankTiming;
  provenance.screen = environment.screen;
  provenance.warnings = environment.warnings;
  provenance.sessionSeed = s.plan.sessionSeed;
  provenance.observer = environment.observer;
  provenance.host = results::hostName();
  provenance.status = "running";
  provenance.trialsPlanned = s.plan.trials.size();
  provenance.trialsCompleted = s.writer->rowsWritten();
  results::writeProvenance(s.result.sidecarFile, provenance);
  s.inPractice = !s.plan.trials.empty() && s.plan.trials.front().practice;
}

SessionRunner::~SessionRunner() = default;

SessionStep SessionRunner::next() {
  State& s = *state_;
  if (s.pending) {
    throw std::logic_error("SessionRunner::next: the trial handed out last has no answer yet "
                           "(call record() or abort() first)");
  }
  if (s.finished) {
    return SessionStep{};
  }
  const protocols::Screens& screens = s.protocol.screens();
  const auto screen = [](ScreenKind kind, const std::string& text) {
    SessionStep step;
    step.kind = SessionStep::Kind::Screen;
    step.screen = kind;
    step.text = text;
    return step;
  };
  if (!s.instructionsDone) {
    s.instructionsDone = true;
    if (screens.instructions) {
      return screen(ScreenKind::Instructions, *screens.instructions);
    }
  }
  for (; s.cursor < s.plan.trials.size(); ++s.cursor) {
    const PlannedTrial& trial = s.plan.trials[s.cursor];
    if (s.resumeAt.lastTrial && trial.index <= *s.resumeAt.lastTrial) {
      s.inPractice = trial.practice;
      continue;
    }
    if (trial.track && s.tracks.finished(*trial.track)) {
      ++s.result.skippedTrials;
      continue;
    }
    if (s.inPractice && !trial.practice) {
      s.inPractice = false;
      if (screens.afterPractice) {
        return screen(ScreenKind::AfterPractice, *screens.afterPractice);
      }
    }
    if (trial.breakBefore && s.protocol.breaks() && !s.breakShownFor) {
      s.breakShownFor = true;
      return screen(ScreenKind::Break, s.protocol.breaks()->text);
    }
    const std::optional<double> level =
        trial.track ? std::optional<double>(s.tracks.level(*trial.track)) : std::nullopt;
    s.pending = regenerateTrial(s.controller, s.plan, trial, level);
    SessionStep step;
    step.kind = SessionStep::Kind::Trial;
    step.planned = &trial;
    step.trial = *s.pending;
    return step;
  }
  // Every trial is recorded: the session is complete from here, whatever happens on the end
  // screen (an abort there loses nothing and leaves nothing to resume).
  if (!s.endShown) {
    s.endShown = true;
    s.finish("complete");
    if (screens.end) {
      return screen(ScreenKind::End, *screens.end);
    }
  }
  return SessionStep{};
}

RecordedTrial SessionRunner::record(const Answer& answer, const Presentation& presentation) {
  State& s = *state_;
  if (!s.pending) {
    throw std::logic_error("SessionRunner::record: no trial is waiting for an answer (call "
                           "next() for one)");
  }
  const PlannedTrial& trial = s.plan.trials[s.cursor];
  const RegeneratedTrial& shown = *s.pending;
  const protocols::DisplayDescription& display = s.protocol.display();
  Score score;
  if (s.controller.asksForAnswer()) {
    score = s.controller.score(shown.prepared, answer);
  }
  std::string adaptiveState;
  if (trial.track) {
    s.tracks.record(*trial.track, score.correct.value_or(false));
    adaptiveState = s.tracks.serialize();
  }
  std::vector<std::string> row;
  row.reserve(s.header.size());
  row.push_back(s.session);
  row.push_back(s.options.subjectId);
  row.push_back(fs::path(s.protocol.sourceName()).filename().string());
  row.push_back(s.protocol.sha256());
  row.push_back(display.name());
  row.emplace_back(protocols::displayKindName(display.kind()));
  row.emplace_back(s.controller.info().id);
  row.push_back(std::to_string(trial.block));
  row.push_back(std::to_string(trial.index));
  row.emplace_back(trial.practice ? "1" : "0");
  row.push_back(std::to_string(trial.seed));
  row.push_back(shown.digest);
  for (const std::string& factorLevel : s.plan.conditions[trial.condition].levels) {
    row.push_back(factorLevel);
  }
  row.push_back(optionalNumber(shown.prepared.stimulusLevel));
  row.push_back(shown.spec.adaptive);
  row.push_back(adaptiveState);
  row.push_back(shown.prepared.expected);
  row.push_back(answer.response);
  row.emplace_back(score.correct ? (*score.correct ? "1" : "0") : "");
  row.push_back(optionalNumber(score.errorSize));
  row.push_back(optionalNumber(answer.reactionTimeMs));
  row.push_back(fmt::format("{:.17g}", presentation.exposureMs));
  row.push_back(std::to_string(presentation.framesShown));
  // A virtual clock has no deadline to miss, so there is nothing to count: missing, not 0.
  row.push_back(optionalInteger(presentation.framesDropped));
  row.push_back(presentation.onsetS ? fmt::format("{:.6f}", *presentation.onsetS) : "");
  row.push_back(answer.responseS ? fmt::format("{:.6f}", *answer.responseS) : "");
  row.push_back(presentation.onsetS ? flipOffsetsMs(presentation.flipTimesS) : "");
  row.push_back(optionalInteger(answer.earlyResponses));
  row.push_back(optionalNumber(answer.rotationDeg));
  row.push_back(optionalNumber(answer.rotationMs));
  row.push_back(fmt::format("{:.3f}", presentation.renderMs));
  row.push_back(presentation.startedUtc);
  s.writer->appendRow(row); // synced before the next trial starts
  ++s.result.rowsWritten;

  RecordedTrial recorded;
  recorded.trialIndex = trial.index;
  recorded.plannedTrials = s.plan.trials.size();
  recorded.rowsInFile = s.result.rowsResumed + s.result.rowsWritten;
  recorded.presentation = &presentation;
  // The answer and score live on in the state until the next trial.
  s.lastAnswer = answer;
  s.lastScore = score;
  recorded.answer = &s.lastAnswer;
  recorded.score = &s.lastScore;
  s.lastShown = std::move(*s.pending);
  recorded.spec = &s.lastShown.spec;
  recorded.prepared = &s.lastShown.prepared;
  recorded.digest = &s.lastShown.digest;
  s.pending.reset();
  s.breakShownFor = false;
  ++s.cursor;
  return recorded;
}

void SessionRunner::abort() {
  State& s = *state_;
  if (s.finished) {
    return;
  }
  s.pending.reset();
  s.result.aborted = true;
  s.finish("aborted");
}

const TrialPlan& SessionRunner::plan() const {
  return state_->plan;
}

const SessionResult& SessionRunner::result() const {
  return state_->result;
}

bool SessionRunner::finished() const {
  return state_->finished;
}

std::size_t SessionRunner::trialsDone() const {
  return state_->result.rowsResumed + state_->result.rowsWritten;
}

const std::filesystem::path& SessionRunner::resultsFile() const {
  return state_->result.resultsFile;
}

std::string SessionRunner::adaptiveState() const {
  return state_->tracks.serialize();
}

} // namespace depthcue::experiments

#include "depthcue/experiments/session_runner.hpp"

#include "depthcue/core/error.hpp"
#include "depthcue/experiments/adaptive_summary.hpp"
#include "depthcue/experiments/adaptive_tracks.hpp"
#include "depthcue/experiments/session.hpp"
#include "depthcue/experiments/session_setup.hpp"
#include "depthcue/results/provenance.hpp"
#include "depthcue/results/result_schema.hpp"
#include "depthcue/results/resume.hpp"
#include "depthcue/results/session_lock.hpp"
#include "depthcue/results/session_writer.hpp"
#include "depthcue/results/trial_record.hpp"
#include "depthcue/stimuli/digest.hpp"

#include <fmt/format.h>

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

// The resume checks of results::checkResume need the plan's seeds and the display as data.
results::ResumeExpectation resumeExpectation(const protocols::Protocol& protocol,
                                             const TrialPlan& plan, const std::string& subject,
                                             std::vector<std::string> header) {
  results::ResumeExpectation expected;
  expected.header = std::move(header);
  expected.subject = subject;
  expected.protocolSha256 = protocol.sha256();
  expected.displayName = protocol.display().name();
  expected.displayFile = protocol.displayFile().string();
  expected.displaySha256 = protocol.displaySha256();
  expected.refreshHz = plan.exposure.refreshHz;
  for (const PlannedTrial& trial : plan.trials) {
    expected.plannedSeeds.push_back(std::to_string(trial.seed));
  }
  return expected;
}

// Flip stamps (seconds on the session clock) as the record's offsets from the first, in ms.
std::vector<double> flipOffsetsMs(const std::vector<double>& flipTimesS) {
  std::vector<double> offsets;
  for (std::size_t i = 1; i < flipTimesS.size(); ++i) {
    offsets.push_back((flipTimesS[i] - flipTimesS[0]) * 1000.0);
  }
  return offsets;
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
  std::optional<std::size_t> resumedLastTrial; // the last trial a resumed file holds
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
    // Each track's estimate as the session leaves it, finished or cut short.
    result.tracks = summarizeTracks(tracks);
    provenance.adaptiveTracks.clear();
    for (const TrackSummary& t : result.tracks) {
      provenance.adaptiveTracks.push_back(trackSummaryJson(t));
    }
    provenance.status = std::string(status);
    provenance.endedUtc = results::utcNow();
    provenance.trialsCompleted = writer->rowsWritten();
    results::writeProvenance(result.sidecarFile, provenance);
    finished = true;
    // The file is complete or aborted: closed now, and its lock let go, so a console that
    // keeps this runner for its summary does not hold the session against its own resume.
    writer.reset();
  }
};

SessionRunner::SessionRunner(const protocols::Protocol& protocol, const Controller& controller,
                             const SessionOptions& options, const SessionEnvironment& environment)
    : state_(std::make_unique<State>(protocol, controller, options)) {
  State& s = *state_;
  // Before any file is touched: a trial that cannot be prepared fails the run here, not as
  // an aborted session after the trials before it.
  checkPlannedTrials(protocol, controller, s.plan);
  std::vector<std::string> factorNames;
  for (const protocols::Factor& f : protocol.factors()) {
    factorNames.push_back(f.name);
  }
  s.header = results::resultHeader(factorNames);
  const protocols::DisplayDescription& display = protocol.display();
  results::Provenance& provenance = s.provenance;
  provenance.startedUtc = results::utcNow();
  if (options.resumeFile) {
    // Every check comes before anything opens the file for writing: a refused resume leaves
    // the file as it was, torn tail included. The lock comes before the checks: a second
    // process resuming the same file would otherwise read the same rows and append the same
    // trials after them.
    const fs::path& file = *options.resumeFile;
    results::SessionLock lock = results::SessionLock::acquire(file);
    const results::ResumedSession resumed = results::checkResume(
        file, resumeExpectation(protocol, s.plan, options.subjectId, s.header));
    if (!resumed.adaptiveState.empty()) {
      try {
        s.tracks.restore(resumed.adaptiveState);
      } catch (InputError& e) {
        e.withLocation(SourceLocation{file.string(), static_cast<int>(resumed.adaptiveStateLine), 0,
                                      "column 'adaptive_state'"});
        throw;
      }
    }
    s.resumedLastTrial = resumed.lastTrial;
    s.result.rowsResumed = resumed.records.size();
    s.result.tornBytesDropped = resumed.contents.tornBytes;
    if (!resumed.startedUtc.empty()) {
      provenance.startedUtc = resumed.startedUtc;
    }
    provenance.resumedUtc = resumed.resumedUtc;
    provenance.resumedUtc.push_back(results::utcNow());
    s.writer.emplace(
        results::SessionWriter::resumeChecked(file, s.header, resumed.contents, std::move(lock)));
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
  requireState(!s.pending, "SessionRunner::next",
               "the trial handed out last has no answer yet (call record() or abort() first)");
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
    if (s.resumedLastTrial && trial.index <= *s.resumedLastTrial) {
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
  requireState(s.pending.has_value(), "SessionRunner::record",
               "no trial is waiting for an answer (call next() for one)");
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
  const results::TrialRecord row{
      .session = s.session,
      .subject = s.options.subjectId,
      .protocol = fs::path(s.protocol.sourceName()).filename().string(),
      .protocolSha256 = s.protocol.sha256(),
      .display = display.name(),
      .displayKind = std::string(protocols::displayKindName(display.kind())),
      .experiment = std::string(s.controller.info().id),
      .block = trial.block,
      .trial = trial.index,
      .practice = trial.practice,
      .trialSeed = std::to_string(trial.seed),
      .stimulusDigest = shown.digest,
      .conditions = shown.spec.conditionLevels,
      .stimulusLevel = shown.prepared.stimulusLevel,
      .adaptive = shown.spec.adaptive,
      .adaptiveState = adaptiveState,
      .expected = shown.prepared.expected,
      .response = answer.response,
      .correct = score.correct,
      .errorSize = score.errorSize,
      .reactionTimeMs = answer.reactionTimeMs,
      .exposureMs = presentation.exposureMs,
      .framesShown = presentation.framesShown,
      // A virtual clock has no deadline to miss, so there is nothing to count: missing, not 0.
      .framesDropped = presentation.framesDropped,
      .onsetS = presentation.onsetS,
      .responseS = answer.responseS,
      .flipTimesMs =
          presentation.onsetS ? flipOffsetsMs(presentation.flipTimesS) : std::vector<double>(),
      .earlyResponses = answer.earlyResponses,
      .rotationDeg = answer.rotationDeg,
      .rotationMs = answer.rotationMs,
      .renderMs = presentation.renderMs,
      .startedUtc = presentation.startedUtc,
  };
  s.writer->append(row); // synced before the next trial starts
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

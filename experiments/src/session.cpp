#include "depthcue/experiments/session.hpp"

#include "depthcue/core/error.hpp"
#include "depthcue/core/quoted_text.hpp"
#include "depthcue/experiments/adaptive_tracks.hpp"
#include "depthcue/experiments/display_presenter.hpp"
#include "depthcue/renderer/gl_context.hpp"
#include "depthcue/results/provenance.hpp"
#include "depthcue/results/result_schema.hpp"
#include "depthcue/results/session_writer.hpp"
#include "depthcue/stimuli/digest.hpp"

#include <charconv>
#include <chrono>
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

std::string nowUtc() {
  return results::utcNow();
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

} // namespace

std::string sessionStem(const protocols::Protocol& protocol, const std::string& subjectId) {
  return sanitise(fs::path(protocol.sourceName()).stem().string()) + "_" + sanitise(subjectId);
}

RegeneratedTrial regenerateTrial(const Controller& controller, const TrialPlan& plan,
                                 const PlannedTrial& trial, std::optional<double> adaptiveLevel) {
  RegeneratedTrial out;
  out.spec = controller.specify(plan, trial, adaptiveLevel);
  out.prepared = controller.prepare(out.spec);
  out.digest = stimuli::digestHex(stimuli::sceneDigest(out.prepared.scene));
  return out;
}

SessionResult runSession(const protocols::Protocol& protocol, const Controller& controller,
                         Observer& observer, const SessionOptions& options) {
  const int subjectNumber = subjectNumberFromId(options.subjectId);
  const TrialPlan plan = planTrials(protocol, subjectNumber);
  std::vector<std::string> factorNames;
  for (const protocols::Factor& f : protocol.factors()) {
    factorNames.push_back(f.name);
  }
  const std::vector<std::string> header = results::resultHeader(factorNames);
  AdaptiveTracks tracks(protocol);
  const protocols::DisplayDescription& display = protocol.display();

  SessionResult result;
  std::optional<results::SessionWriter> writer;
  ResumePoint resumeAt;
  results::Provenance provenance;
  provenance.startedUtc = nowUtc();
  results::SessionFileContents resumed;
  if (options.resumeFile) {
    // Every check comes before anything opens the file for writing: a refused resume leaves
    // the file as it was, torn tail included.
    const fs::path& file = *options.resumeFile;
    resumed = results::readSessionFile(file);
    results::checkSessionHeader(file, resumed, header);
    resumeAt = checkResumedRows(file, resumed, protocol, plan, options.subjectId);
    if (!resumeAt.adaptiveState.empty()) {
      try {
        tracks.restore(resumeAt.adaptiveState);
      } catch (const InputError& e) {
        std::string_view what(e.what());
        constexpr std::string_view kPrefix = "adaptive state: ";
        if (what.substr(0, kPrefix.size()) == kPrefix) {
          what.remove_prefix(kPrefix.size());
        }
        throw InputError(fmt::format("{}:{}: column 'adaptive_state': {}", file.string(),
                                     resumeAt.adaptiveStateLine, what));
      }
    }
    result.rowsResumed = resumed.rows.size();
    result.tornBytesDropped = resumed.tornBytes;
    const fs::path sidecar = results::sidecarPath(file);
    if (auto kept = results::readKeptProvenance(sidecar)) {
      checkResumedDisplay(sidecar, *kept, protocol, plan.exposure.refreshHz);
      provenance.startedUtc = kept->startedUtc;
      provenance.resumedUtc = kept->resumedUtc;
    } else if (!resumeAt.firstStartedUtc.empty()) {
      // No sidecar (lost, or killed before it was written): the session began with its first
      // trial, whose start the file holds.
      provenance.startedUtc = resumeAt.firstStartedUtc;
    }
    provenance.resumedUtc.push_back(nowUtc());
  }

  // GL before any file: a machine without GL must not leave an empty session file behind.
  renderer::GlContext context;
  const renderer::GlInfo& gl = context.info();
  DisplayPresenter presenter(display);

  if (options.resumeFile) {
    writer.emplace(results::SessionWriter::resumeChecked(*options.resumeFile, header, resumed));
  } else {
    writer.emplace(results::SessionWriter::createUnique(
        options.outDir, sessionStem(protocol, options.subjectId), header));
  }
  result.resultsFile = writer->path();
  result.sidecarFile = results::sidecarPath(writer->path());
  const std::string session = writer->path().stem().string();
  result.glRenderer = gl.renderer;
  provenance.session = session;
  provenance.subject = options.subjectId;
  provenance.resultsFile = writer->path().filename().string();
  provenance.depthcueVersion = options.depthcueVersion;
  provenance.gitSha = options.gitSha;
  provenance.protocolPath = protocol.sourceName();
  provenance.protocolSha256 = protocol.sha256();
  provenance.experiment = controller.info().id;
  provenance.displayPath = protocol.displayFile().string();
  provenance.displaySha256 = protocol.displaySha256();
  provenance.displayName = display.name();
  provenance.displayKind = std::string(protocols::displayKindName(display.kind()));
  provenance.glVendor = gl.vendor;
  provenance.glRenderer = gl.renderer;
  provenance.glVersion = gl.version;
  provenance.refreshHz = plan.exposure.refreshHz;
  provenance.sessionSeed = plan.sessionSeed;
  provenance.observer = observer.description();
  provenance.host = results::hostName();
  provenance.status = "running";
  provenance.trialsPlanned = plan.trials.size();
  provenance.trialsCompleted = writer->rowsWritten();
  results::writeProvenance(result.sidecarFile, provenance);
  const auto finish = [&](std::string_view status) {
    provenance.status = std::string(status);
    provenance.endedUtc = nowUtc();
    provenance.trialsCompleted = writer->rowsWritten();
    results::writeProvenance(result.sidecarFile, provenance);
  };

  if (options.onStart) {
    options.onStart(writer->path(), options.resumeFile.has_value(), result.rowsResumed);
  }
  const fs::path imagesDir =
      options.imagesDir.value_or(writer->path().parent_path() / (session + "_images"));
  const std::string displayKind(protocols::displayKindName(display.kind()));
  const double frameRateHz = plan.exposure.refreshHz;
  const int frames = plan.exposure.frames;
  const double exposureMs = plan.exposure.shownMs;

  try {
    const protocols::Screens& screens = protocol.screens();
    if (screens.instructions) {
      observer.showScreen(ScreenKind::Instructions, *screens.instructions);
    }
    bool inPractice = !plan.trials.empty() && plan.trials.front().practice;
    for (const PlannedTrial& trial : plan.trials) {
      if (resumeAt.lastTrial && trial.index <= *resumeAt.lastTrial) {
        inPractice = trial.practice;
        continue;
      }
      if (trial.track && tracks.finished(*trial.track)) {
        ++result.skippedTrials;
        continue;
      }
      if (inPractice && !trial.practice) {
        inPractice = false;
        if (screens.afterPractice) {
          observer.showScreen(ScreenKind::AfterPractice, *screens.afterPractice);
        }
      }
      if (trial.breakBefore && protocol.breaks()) {
        observer.showScreen(ScreenKind::Break, protocol.breaks()->text);
      }
      const std::optional<double> level =
          trial.track ? std::optional<double>(tracks.level(*trial.track)) : std::nullopt;
      const RegeneratedTrial shown = regenerateTrial(controller, plan, trial, level);
      const std::string startedUtc = nowUtc();

      // The exposure: every frame drawn at its time on the virtual clock.
      const auto renderStart = std::chrono::steady_clock::now();
      presenter.setTrial(shown.prepared);
      int framesShown = 0;
      const std::optional<int> framesDropped; // headless: not measured
      for (int f = 0; f < frames; ++f) {
        const PresentedFrame frame = presenter.render(static_cast<double>(f) / frameRateHz);
        if (f == 0 && !controller.asksForAnswer()) {
          // The evidence of an experiment without answers is its images.
          const std::string setting =
              plan.conditions[trial.condition].level("focusSetting") != nullptr
                  ? *plan.conditions[trial.condition].level("focusSetting")
                  : std::string("setting");
          writeFrameImages(display, frame,
                           imagesDir /
                               fmt::format("trial_{:03d}_{}", trial.index, sanitise(setting)));
        }
        ++framesShown;
      }
      const double renderMs =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - renderStart)
              .count();

      // After the exposure: a black frame through the display, or the last frame held.
      std::optional<PresentedFrame> afterFrame;
      if (protocol.exposure().after == protocols::AfterExposure::Black) {
        presenter.setTrial(PreparedTrial{});
        afterFrame = presenter.render(static_cast<double>(frames) / frameRateHz);
      }

      const ObserverQuestion question{
          shown.spec,  shown.prepared, protocol.responses(),     display.kind(),
          framesShown, exposureMs,     protocol.exposure().after};
      const std::optional<Answer> answer = observer.answer(question);
      if (!answer) {
        result.aborted = true;
        finish("aborted");
        return result;
      }
      Score score;
      if (controller.asksForAnswer()) {
        score = controller.score(shown.prepared, *answer);
      }
      std::string adaptiveState;
      if (trial.track) {
        tracks.record(*trial.track, score.correct.value_or(false));
        adaptiveState = tracks.serialize();
      }

      std::vector<std::string> row;
      row.reserve(header.size());
      row.push_back(session);
      row.push_back(options.subjectId);
      row.push_back(fs::path(protocol.sourceName()).filename().string());
      row.push_back(protocol.sha256());
      row.push_back(display.name());
      row.push_back(displayKind);
      row.emplace_back(controller.info().id);
      row.push_back(std::to_string(trial.block));
      row.push_back(std::to_string(trial.index));
      row.emplace_back(trial.practice ? "1" : "0");
      row.push_back(std::to_string(trial.seed));
      row.push_back(shown.digest);
      for (const std::string& factorLevel : plan.conditions[trial.condition].levels) {
        row.push_back(factorLevel);
      }
      row.push_back(optionalNumber(shown.prepared.stimulusLevel));
      row.push_back(shown.spec.adaptive);
      row.push_back(adaptiveState);
      row.push_back(shown.prepared.expected);
      row.push_back(answer->response);
      row.emplace_back(score.correct ? (*score.correct ? "1" : "0") : "");
      row.push_back(optionalNumber(score.errorSize));
      row.push_back(optionalNumber(answer->reactionTimeMs));
      row.push_back(fmt::format("{:.17g}", framesShown * 1000.0 / frameRateHz));
      row.push_back(std::to_string(framesShown));
      // The virtual clock has no deadline to miss, so there is nothing to count: missing, not
      // 0 (a presenter on a real display would report what it measured here).
      row.push_back(framesDropped ? std::to_string(*framesDropped) : std::string());
      row.push_back(fmt::format("{:.3f}", renderMs));
      row.push_back(startedUtc);
      writer->appendRow(row); // synced before the next trial starts
      ++result.rowsWritten;

      if (options.onTrial) {
        const TrialProgress progress{trial.index,   plan.trials.size(),
                                     &shown.spec,   &shown.prepared,
                                     &*answer,      &score,
                                     &shown.digest, afterFrame ? &*afterFrame : nullptr};
        options.onTrial(progress);
      }
    }
    if (screens.end) {
      observer.showScreen(ScreenKind::End, *screens.end);
    }
  } catch (...) {
    // The sidecar is bookkeeping: a failure to write it must not replace the error that
    // stopped the session, which is the one the user needs to see.
    try {
      finish("aborted");
    } catch (...) {
    }
    throw;
  }
  finish("complete");
  return result;
}

} // namespace depthcue::experiments

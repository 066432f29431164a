#include "command_list.hpp"
#include "gui_support.hpp"
#include "session_support.hpp"

#include "depthcue/app/build_info.hpp"
#include "depthcue/core/error.hpp"
#include "depthcue/core/quoted_text.hpp"
#include "depthcue/experiments/trial_plan.hpp"
#include "depthcue/gui/human_session.hpp"

#include <QApplication>

#include <fmt/format.h>
#include <ostream>

namespace depthcue::app {

namespace {

std::vector<std::string> splitList(std::string_view text) {
  std::vector<std::string> items;
  while (true) {
    const std::size_t comma = text.find(',');
    items.emplace_back(text.substr(0, comma));
    if (comma == std::string_view::npos) {
      break;
    }
    text.remove_prefix(comma + 1);
  }
  return items;
}

// The last lines of a session (a torn tail dropped on resume, how it ended) and the exit
// code: 1 for an aborted (resumable) one.
int reportEnd(const experiments::SessionResult& result, Streams& io) {
  if (result.tornBytesDropped > 0) {
    io.err << fmt::format("note: dropped a torn last line ({} bytes) of {}\n",
                          result.tornBytesDropped, result.resultsFile.string());
  }
  if (result.aborted) {
    io.out << fmt::format("aborted after {} trial(s); continue with --resume {}\n",
                          result.rowsResumed + result.rowsWritten, result.resultsFile.string());
    return 1;
  }
  io.out << fmt::format("done: {} trial(s) in {} (provenance {})\n",
                        result.rowsResumed + result.rowsWritten, result.resultsFile.string(),
                        result.sidecarFile.string());
  return 0;
}

std::string reportLine(const gui::TrialReport& r) {
  std::string line = fmt::format("trial {}/{}", r.trialIndex + 1, r.plannedTrials);
  line += r.practice ? "  practice" : fmt::format("  block {}", r.block);
  if (!r.condition.empty()) {
    line += "  " + r.condition;
  }
  if (r.level) {
    line += fmt::format("  level {:.6g}", *r.level);
  }
  line += fmt::format("  response {}", r.response);
  if (r.correct) {
    line += fmt::format("  correct {}", *r.correct ? 1 : 0);
  }
  if (r.reactionTimeMs) {
    line += fmt::format("  rt {:.1f} ms", *r.reactionTimeMs);
  }
  if (r.framesDropped) {
    line += fmt::format("  dropped {}", *r.framesDropped);
  }
  return line;
}

// A person at the subject window: the session runs in Qt's event loop until it ends, is
// aborted (Escape, then A; or the window closed) or fails.
int runHuman(const protocols::Protocol& protocol, const experiments::Controller& controller,
             const experiments::SessionOptions& options, gui::SubjectWindowOptions windowOptions,
             Streams& io) {
  gui::SubjectWindow window(protocol.display(), windowOptions);
  window.open();
  io.out << fmt::format("subject window: {}  ({}; {})\n", window.screenDescription(),
                        window.glRenderer(), window.timing().vblankTiming);
  for (const std::string& w : window.timing().warnings) {
    io.err << "warning: " << w << '\n';
  }
  gui::HumanSession session(protocol, controller, options, window);
  QObject::connect(&session, &gui::HumanSession::trialRecorded,
                   [&](const gui::TrialReport& report) {
                     io.out << reportLine(report) << '\n';
                     io.out.flush();
                   });
  QObject::connect(&session, &gui::HumanSession::sessionFinished, [] { QApplication::quit(); });
  QObject::connect(&session, &gui::HumanSession::sessionFailed, [] { QApplication::quit(); });
  session.start();
  options.onStart(session.result().resultsFile, options.resumeFile.has_value(),
                  session.result().rowsResumed);
  QApplication::exec();
  window.close();
  if (session.failure()) {
    std::rethrow_exception(session.failure());
  }
  return reportEnd(session.result(), io);
}

int runRun(Args& args, Streams& io) {
  const auto subject = args.option("subject");
  const auto display = args.option("display");
  const std::string observerName = args.option("observer").value_or("model");
  const auto out = args.option("out");
  const auto resume = args.option("resume");
  const auto settingsText = args.option("focus-settings");
  const bool human = observerName == "human";
  const gui::SubjectWindowOptions windowOptions =
      human ? subjectWindowOptions(args) : gui::SubjectWindowOptions{};
  const std::string protocolFile = args.positional("PROTOCOL.xml");
  args.finish();
  if (!subject) {
    args.fail("--subject ID is required");
  }
  if (resume && out) {
    args.fail("--out and --resume exclude each other (a resumed session stays in its file)");
  }
  std::vector<std::string> settings;
  if (settingsText) {
    settings = splitList(*settingsText);
    for (const std::string& s : settings) {
      if (s.empty()) {
        args.fail(fmt::format("--focus-settings {}: an empty setting", quotedText(*settingsText)));
      }
    }
  }

  if (human && !settings.empty()) {
    args.fail("--focus-settings: with --observer human the experimenter types each setting in "
              "the subject window");
  }
  const protocols::Protocol protocol = loadProtocolOn(protocolFile, display);
  const auto controller = configuredController(protocol);
  if (!settings.empty() && !controller->asksForAnswer()) {
    // One entered setting per trial, checked before any file is created.
    const experiments::TrialPlan plan =
        experiments::planTrials(protocol, experiments::subjectNumberFromId(*subject));
    if (settings.size() != plan.trials.size()) {
      args.fail(fmt::format("--focus-settings lists {} setting(s); the session has {} trials",
                            settings.size(), plan.trials.size()));
    }
  }

  experiments::SessionOptions options;
  options.subjectId = *subject;
  options.outDir = out.value_or("results");
  if (resume) {
    options.resumeFile = *resume;
  }
  options.depthcueVersion = std::string(versionString());
  options.gitSha = std::string(gitSha());
  options.onStart = [&](const std::filesystem::path& file, bool resumed, std::size_t rows) {
    if (resumed) {
      io.out << fmt::format("resuming {} after {} complete trial(s)\n", file.string(), rows);
    } else {
      io.out << fmt::format("results: {}\n", file.string());
    }
    // Seeds and counterbalancing use the id's number only, so "S7", "S07" and "7" get the same
    // trial order and stimuli. That is what numbering subjects means, so it is a note, not an
    // error, but it must be visible: two people given ids with one number see the same session.
    const int number = experiments::subjectNumberFromId(*subject);
    if (*subject != std::to_string(number)) {
      io.out << fmt::format("note: subject {} is number {} (trial order and stimuli follow the "
                            "number: any id with number {} gets the same ones)\n",
                            quotedText(*subject), number, number);
    }
    io.out.flush();
  };
  if (human) {
    ensureGuiApplication(args);
    return runHuman(protocol, *controller, options, windowOptions, io);
  }
  const auto observer =
      makeObserver(args, observerName, protocol, *controller, *subject, std::move(settings));
  options.onTrial = [&](const experiments::TrialProgress& progress) {
    io.out << progressLine(progress) << '\n';
    io.out.flush(); // a supervisor (or a test) watches the lines as they come
  };
  const experiments::SessionResult result =
      experiments::runSession(protocol, *controller, *observer, options);
  return reportEnd(result, io);
}

} // namespace

const Command& runCommand() {
  static const Command command{
      "run", "run one subject's session (a model observer headless, or a person) into a CSV",
      "usage: depthcue run PROTOCOL.xml --subject ID [--display FILE] [--observer model|human]\n"
      "                    [--out DIR] [--resume FILE] [--focus-settings A,B,...]\n"
      "                    [--screen NAME|INDEX] [--windowed]\n"
      "                    [--light-field-view framelets|pilot] [--eye X,Y,Z]\n\n"
      "Runs the protocol's trials for subject ID (its trailing number counterbalances and\n"
      "seeds the session) on the protocol's display, or on display FILE. With the model\n"
      "observer (the default) every frame of each exposure is rendered offscreen on a virtual\n"
      "clock and the protocol's <model-observer> for the display's kind answers.\n"
      "Results go to DIR/<protocol>_<ID>.csv (default DIR: results); an existing file is never\n"
      "overwritten: the next free name <protocol>_<ID>-2.csv, -3, ... is taken. Each row is\n"
      "synced to disk before the next trial; a sidecar .json records provenance.\n"
      "--resume FILE continues a session after its last complete trial with identical stimuli\n"
      "and the adaptive procedures' state restored. focus-squares records the focus setting of\n"
      "each trial from --focus-settings (one per trial, in order) or its focusSetting factor,\n"
      "and saves each trial's images next to the CSV. Columns: docs/results-format.md.\n\n"
      "--observer human opens the subject window full screen on --screen (see 'depthcue\n"
      "screens'; default the primary screen): screens wait for the protocol's continue key,\n"
      "answers come from its <responses> keys (or a typed number and Enter), Escape pauses\n"
      "(C continues, A aborts and keeps every answer). Reaction times run from the stimulus's\n"
      "first flip; every flip is stamped and late frames are counted (frames_dropped). A light\n"
      "field shows its framelet stream, or with --light-field-view pilot what a simulated eye\n"
      "at --eye (mm; default the design viewer) would see. --windowed opens a window of the\n"
      "image's size instead of full screen.\n",
      runRun};
  return command;
}

} // namespace depthcue::app

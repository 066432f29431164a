#include "command_list.hpp"
#include "session_support.hpp"

#include "depthcue/app/build_info.hpp"
#include "depthcue/app/front_ends.hpp"
#include "depthcue/core/error.hpp"
#include "depthcue/core/quoted_text.hpp"
#include "depthcue/core/text.hpp"
#include "depthcue/experiments/trial_plan.hpp"

#include <fmt/format.h>
#include <ostream>

namespace depthcue::app {

namespace {

int runRun(Args& args, Streams& io) {
  const auto subject = args.option("subject");
  const auto display = args.option("display");
  const std::string observerName = args.option("observer").value_or("model");
  const auto out = args.option("out");
  const auto resume = args.option("resume");
  const auto settingsText = args.option("focus-settings");
  const bool human = observerName == "human";
  std::unique_ptr<HumanSessionFrontEnd> window;
  if (human) {
    if (frontEnds().humanSession == nullptr) {
      args.fail(builtWithoutGui("--observer human"));
    }
    window = frontEnds().humanSession();
    window->readOptions(args);
  }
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
    for (const std::string_view s : splitAt(*settingsText, ',')) {
      settings.emplace_back(s);
    }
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
    return window->run(args, protocol, *controller, options, io);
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
      "usage: depthcue run PROTOCOL.xml --subject ID [--display FILE]\n"
      "                    [--observer model|image|human]\n"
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
      "--observer image answers rotating-cylinder and depth-discrimination from the pixels\n"
      "each of its eyes receives (the light field through the viewer simulator, the stereo\n"
      "monitor's two images, the 2D monitor's one), with the protocol's <image-observer>\n"
      "noise; no reaction time. How it decides: docs/image-observers.md.\n\n"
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

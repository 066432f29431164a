#include "command_list.hpp"
#include "session_support.hpp"

#include "depthcue/core/error.hpp"
#include "depthcue/core/json_text.hpp"
#include "depthcue/core/quoted_text.hpp"
#include "depthcue/experiments/display_presenter.hpp"
#include "depthcue/experiments/trial_plan.hpp"
#include "depthcue/renderer/frame_images.hpp"
#include "depthcue/renderer/gl_context.hpp"
#include "depthcue/results/result_schema.hpp"
#include "depthcue/results/session_writer.hpp"

#include <charconv>
#include <filesystem>
#include <fmt/format.h>
#include <ostream>

namespace depthcue::app {

namespace {

namespace fs = std::filesystem;

int runRender(Args& args, Streams& io) {
  const auto trialNumber = args.integer("trial");
  const auto frameNumber = args.integer("frame");
  const auto subjectOption = args.option("subject");
  const auto resultsFile = args.option("results");
  const auto display = args.option("display");
  const auto out = args.option("out");
  const std::string protocolFile = args.positional("PROTOCOL.xml");
  args.finish();
  if (!trialNumber) {
    args.fail("--trial N is required (the trial index, 0-based, as in the results' 'trial')");
  }
  if (!out) {
    args.fail("--out DIR is required");
  }
  if (subjectOption.has_value() == resultsFile.has_value()) {
    args.fail("give either --subject ID or --results FILE (the session's CSV), not both or "
              "neither");
  }
  if (*trialNumber < 0) {
    args.fail(fmt::format("--trial {}: must be >= 0", *trialNumber));
  }
  const auto trialIndex = static_cast<std::size_t>(*trialNumber);

  const protocols::Protocol protocol = loadProtocolOn(protocolFile, display);
  const auto controller = configuredController(protocol);

  // The session's row, when given: its subject, its level, its digest to compare against.
  std::string subject = subjectOption.value_or("");
  std::optional<double> rowLevel;
  std::string rowDigest;
  std::string rowSeed;
  std::size_t rowLine = 0; // the row's line in the results file (header: line 1)
  if (resultsFile) {
    const results::SessionFileContents contents = results::readSessionFile(*resultsFile);
    const auto col = [&](std::string_view name) {
      return results::columnPosition(*resultsFile, contents.header, name);
    };
    const std::size_t cTrial = col("trial");
    const std::size_t cSubject = col("subject");
    const std::size_t cDisplay = col("display");
    const std::size_t cAdaptive = col("adaptive");
    const std::size_t cLevel = col("stimulus_level");
    const std::size_t cDigest = col("stimulus_digest");
    const std::vector<std::string>* found = nullptr;
    for (std::size_t r = 0; r < contents.rows.size(); ++r) {
      if (contents.rows[r][cTrial] == std::to_string(trialIndex)) {
        found = &contents.rows[r];
        rowLine = r + 2;
      }
    }
    if (found == nullptr) {
      throw InputError(fmt::format("{}: has no row for trial {}", *resultsFile, trialIndex));
    }
    const auto& row = *found;
    if (row[cDisplay] != protocol.display().name()) {
      throw InputError(fmt::format("{}: trial {} ran on display {}, not '{}' (pass that "
                                   "display's file with --display)",
                                   *resultsFile, trialIndex, quotedText(row[cDisplay]),
                                   protocol.display().name()));
    }
    const std::size_t cSha = col("protocol_sha256");
    const std::size_t cSeed = col("trial_seed");
    if (row[cSha] != protocol.sha256()) {
      throw InputError(fmt::format("{}:{}: column 'protocol_sha256': written by a protocol with "
                                   "SHA-256 {}; {}'s is {} (render with the protocol file the "
                                   "session ran)",
                                   *resultsFile, rowLine, row[cSha], protocol.sourceName(),
                                   protocol.sha256()));
    }
    subject = row[cSubject];
    rowDigest = row[cDigest];
    rowSeed = row[cSeed];
    if (!row[cAdaptive].empty()) {
      double level = 0.0;
      const std::string& text = row[cLevel];
      const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), level);
      if (ec != std::errc() || end != text.data() + text.size()) {
        throw InputError(fmt::format("{}: trial {}: column 'stimulus_level': {} is not a "
                                     "number",
                                     *resultsFile, trialIndex, quotedText(text)));
      }
      rowLevel = level;
    }
  }

  const experiments::TrialPlan plan =
      experiments::planTrials(protocol, experiments::subjectNumberFromId(subject));
  if (trialIndex >= plan.trials.size()) {
    args.fail(fmt::format("--trial {}: the session has {} trials (0 to {})", trialIndex,
                          plan.trials.size(), plan.trials.size() - 1));
  }
  const experiments::PlannedTrial& trial = plan.trials[trialIndex];
  if (resultsFile && rowSeed != std::to_string(trial.seed)) {
    throw InputError(fmt::format("{}:{}: column 'trial_seed': {} differs from the plan's seed {} "
                                 "for trial {}",
                                 *resultsFile, rowLine, quotedText(rowSeed), trial.seed,
                                 trialIndex));
  }
  if (trial.track && !rowLevel) {
    args.fail(fmt::format("--trial {}: its level comes from adaptive track '{}' at run time; "
                          "pass --results FILE (the session's CSV) to re-render it",
                          trialIndex, protocol.adaptive()->tracks[*trial.track].id()));
  }
  const int frames = plan.exposure.frames;
  const long long frame = frameNumber.value_or(0);
  if (frame < 0 || frame >= frames) {
    args.fail(fmt::format("--frame {}: the exposure has {} frame(s) (0 to {})", frame, frames,
                          frames - 1));
  }
  const experiments::RegeneratedTrial regenerated =
      experiments::regenerateTrial(*controller, plan, trial, trial.track ? rowLevel : std::nullopt);

  renderer::GlContext context;
  experiments::DisplayPresenter presenter(protocol.display());
  presenter.setTrial(regenerated.prepared);
  const double timeS = static_cast<double>(frame) / plan.exposure.refreshHz;
  const experiments::PresentedFrame rendered = presenter.render(timeS);
  const fs::path dir(*out);
  const std::vector<std::string> files =
      renderer::writeFrameImages(protocol.display(), rendered, dir);
  std::string fileList;
  for (const std::string& f : files) {
    fileList += fmt::format("{}{}", fileList.empty() ? "" : ", ", jsonString(f));
  }
  // The manifest goes last: a folder with a manifest holds a complete rendering.
  results::writeFileDurably(
      dir / "manifest.json",
      fmt::format("{{\n  \"protocol\": {},\n  \"protocol_sha256\": {},\n  \"subject\": {},\n"
                  "  \"trial\": {},\n  \"trial_seed\": \"{}\",\n  \"frame\": {},\n"
                  "  \"time_s\": {:.17g},\n  \"display\": {},\n  \"digest\": {},\n"
                  "  \"gl_renderer\": {},\n  \"files\": [{}]\n}}\n",
                  jsonString(protocol.sourceName()), jsonString(protocol.sha256()),
                  jsonString(subject), trialIndex, trial.seed, frame, timeS,
                  jsonString(protocol.display().name()), jsonString(regenerated.digest),
                  jsonString(context.info().renderer), fileList));
  io.out << fmt::format("trial {} (seed {}), frame {} at {:.6g} s on {}\n", trialIndex, trial.seed,
                        frame, timeS, protocol.display().name());
  io.out << fmt::format("digest {}\n", regenerated.digest);
  io.out << fmt::format("wrote {} file(s) to {}\n", files.size() + 1, dir.string());
  if (resultsFile) {
    if (regenerated.digest != rowDigest) {
      io.err << fmt::format("digest {} differs from {}'s row for trial {} ({})\n",
                            regenerated.digest, *resultsFile, trialIndex, rowDigest);
      return 1;
    }
    io.out << fmt::format("digest matches {}'s row for trial {}\n", *resultsFile, trialIndex);
  }
  return 0;
}

} // namespace

const Command& renderCommand() {
  static const Command command{
      "render", "re-render one trial of a protocol from its seed through the display",
      "usage: depthcue render PROTOCOL.xml --trial N (--subject ID | --results FILE)\n"
      "                       [--frame F] [--display FILE] --out DIR\n\n"
      "Regenerates trial N (0-based, the results' 'trial' column) of subject ID's session from\n"
      "the session seed alone and renders frame F (default 0, at t = F / frame rate) of its\n"
      "exposure: a light field gives every projector view (views/), the framelets and what the\n"
      "design viewer sees through the simulator (simulated_design_viewer.png); a 2D monitor\n"
      "monitor.png; a stereo monitor left.png, right.png, composed.png. With --results FILE the\n"
      "subject (and an adaptive trial's level) come from the session's CSV, and the digest is\n"
      "checked against its row (exit 1 when it differs). manifest.json is written last.\n",
      runRender};
  return command;
}

} // namespace depthcue::app

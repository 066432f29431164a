#include "command_list.hpp"
#include "session_support.hpp"

#include "depthcue/core/atomic_file.hpp"
#include "depthcue/core/error.hpp"
#include "depthcue/core/json_text.hpp"
#include "depthcue/core/quoted_text.hpp"
#include "depthcue/experiments/display_presenter.hpp"
#include "depthcue/experiments/trial_plan.hpp"
#include "depthcue/renderer/frame_images.hpp"
#include "depthcue/renderer/gl_context.hpp"
#include "depthcue/results/result_schema.hpp"
#include "depthcue/results/session_writer.hpp"
#include "depthcue/results/trial_record.hpp"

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
  std::optional<results::TrialRecord> row;
  std::size_t rowLine = 0; // the row's line in the results file (header: line 1)
  if (resultsFile) {
    const results::SessionFileContents contents = results::readSessionFile(*resultsFile);
    results::requireColumns(*resultsFile, contents.header,
                            {"trial", "subject", "display", "adaptive", "stimulus_level",
                             "stimulus_digest", "protocol_sha256", "trial_seed"});
    // Only the asked-for row is read as a record: a bad cell in another trial's row does not
    // stop this one from being re-rendered.
    const std::size_t trialColumn = results::columnPosition(contents.header, "trial");
    const std::string wanted = std::to_string(trialIndex);
    for (std::size_t r = 0; r < contents.rows.size(); ++r) {
      if (contents.rows[r][trialColumn] == wanted) {
        rowLine = r + 2;
        row = results::fromRow(contents.header, contents.rows[r], *resultsFile, rowLine);
      }
    }
    if (!row) {
      throw InputError(fmt::format("{}: has no row for trial {}", *resultsFile, trialIndex));
    }
    if (row->display != protocol.display().name()) {
      throw InputError(fmt::format("{}: trial {} ran on display {}, not '{}' (pass that "
                                   "display's file with --display)",
                                   *resultsFile, trialIndex, quotedText(row->display),
                                   protocol.display().name()));
    }
    if (row->protocolSha256 != protocol.sha256()) {
      throw InputError(
          fmt::format("written by a protocol with SHA-256 {}; {}'s is {} (render "
                      "with the protocol file the session ran)",
                      row->protocolSha256, protocol.sourceName(), protocol.sha256()),
          SourceLocation{*resultsFile, static_cast<int>(rowLine), 0, "column 'protocol_sha256'"});
    }
    if (!row->adaptive.empty() && !row->stimulusLevel) {
      throw InputError(
          fmt::format("empty, but track '{}' chose the trial's level", row->adaptive),
          SourceLocation{*resultsFile, static_cast<int>(rowLine), 0, "column 'stimulus_level'"});
    }
    subject = row->subject;
  }
  // An adaptive trial's level is the one its row records.
  const std::optional<double> rowLevel =
      row && !row->adaptive.empty() ? row->stimulusLevel : std::nullopt;

  const experiments::TrialPlan plan =
      experiments::planTrials(protocol, experiments::subjectNumberFromId(subject));
  if (trialIndex >= plan.trials.size()) {
    args.fail(fmt::format("--trial {}: the session has {} trials (0 to {})", trialIndex,
                          plan.trials.size(), plan.trials.size() - 1));
  }
  const experiments::PlannedTrial& trial = plan.trials[trialIndex];
  if (row && row->trialSeed != std::to_string(trial.seed)) {
    throw InputError(
        fmt::format("{} differs from the plan's seed {} for trial {}", quotedText(row->trialSeed),
                    trial.seed, trialIndex),
        SourceLocation{*resultsFile, static_cast<int>(rowLine), 0, "column 'trial_seed'"});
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
  writeFileAtomically(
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
    if (regenerated.digest != row->stimulusDigest) {
      io.err << fmt::format("digest {} differs from {}'s row for trial {} ({})\n",
                            regenerated.digest, *resultsFile, trialIndex, row->stimulusDigest);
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

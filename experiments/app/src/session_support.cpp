#include "session_support.hpp"

#include "depthcue/app/front_ends.hpp"

#include "depthcue/core/error.hpp"
#include "depthcue/core/quoted_text.hpp"
#include "depthcue/core/sha256.hpp"
#include "depthcue/experiments/image_observer.hpp"
#include "depthcue/experiments/model_observer.hpp"

#include <fmt/format.h>

namespace depthcue::app {

std::unique_ptr<experiments::Observer> makeObserver(const Args& args, const std::string& name,
                                                    const protocols::Protocol& protocol,
                                                    const experiments::Controller& controller,
                                                    const std::string& subjectId,
                                                    std::vector<std::string> focusSettings) {
  if (name != "model" && name != "image") {
    args.fail(fmt::format("--observer {}: unknown observer (known: model, image, human)",
                          quotedText(name)));
  }
  if (name == "image") {
    if (!focusSettings.empty()) {
      args.fail("--focus-settings: the image observer answers from pixels; focus settings "
                "belong to focus-squares");
    }
    return std::make_unique<experiments::ImageObserver>(protocol, subjectId);
  }
  if (!controller.asksForAnswer()) {
    return std::make_unique<experiments::ListedSettingsObserver>(std::move(focusSettings));
  }
  if (!focusSettings.empty()) {
    args.fail(fmt::format("--focus-settings: experiment '{}' asks for answers; focus settings "
                          "belong to focus-squares",
                          controller.info().id));
  }
  return std::make_unique<experiments::ModelObserver>(protocol, protocol.display().kind(),
                                                      subjectId);
}

std::string progressLine(const experiments::TrialProgress& p) {
  std::string line = fmt::format("trial {}/{}", p.trialIndex + 1, p.plannedTrials);
  line += p.spec->practice ? "  practice" : fmt::format("  block {}", p.spec->block);
  for (const auto& [factor, level] : p.spec->conditionLevels) {
    line += fmt::format("  {}={}", factor, level);
  }
  if (p.prepared->stimulusLevel) {
    line += fmt::format("  level {:.6g}", *p.prepared->stimulusLevel);
  }
  if (!p.prepared->expected.empty()) {
    line += fmt::format("  expected {}", p.prepared->expected);
  }
  line += fmt::format("  response {}", p.answer->response);
  if (p.score->correct) {
    line += fmt::format("  correct {}", *p.score->correct ? 1 : 0);
  }
  if (p.answer->reactionTimeMs) {
    line += fmt::format("  rt {:.1f} ms", *p.answer->reactionTimeMs);
  }
  line += fmt::format("  digest {}", *p.digest);
  return line;
}

int reportEnd(const experiments::SessionResult& result, Streams& io) {
  if (result.tornBytesDropped > 0) {
    io.err << fmt::format("note: dropped a torn last line ({} bytes) of {}\n",
                          result.tornBytesDropped, result.resultsFile.string());
  }
  for (const experiments::TrackSummary& track : result.tracks) {
    io.out << trackSummaryLine(track) << '\n';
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

std::string builtWithoutGui(const std::string& what) {
  return what + " needs the GUI, and this depthcue was built without it (DEPTHCUE_BUILD_GUI=OFF)";
}

} // namespace depthcue::app

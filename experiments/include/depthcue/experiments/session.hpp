#pragma once

// The session runner: drives one subject through a protocol's trial plan on one display —
// instructions, practice, blocks, breaks, abort — renders every frame of each exposure,
// asks the observer, scores the answer through the controller, and appends one synced row
// per trial to the session's CSV (results/session_writer.hpp), with a provenance sidecar.
//
// Time base: a headless session runs on a virtual clock; frame f of an exposure is drawn at
// t = f / frame rate (experiments::displayFrameRateHz), whatever the rendering costs, and the
// exposure lasts frames / frame rate (the frames the protocol's duration rounds to). Reaction
// times count from the end of the exposure.
//
// After the exposure (<exposure after>): "black" presents one frame of an empty scene through
// the display at t = frames / frame rate, before the observer is asked; "hold" leaves the last
// exposure frame. The black frame is not part of the exposure: frames_shown and exposure_ms
// count exposure frames only.
//
// Screens: the instructions come before the first trial of every run, a resumed one included
// (the subject is coming back); practice trials already in a resumed file are not repeated,
// and the after-practice screen comes only when the file ends inside practice.

#include "depthcue/experiments/controller.hpp"
#include "depthcue/experiments/display_presenter.hpp"
#include "depthcue/experiments/observer.hpp"
#include "depthcue/experiments/trial_plan.hpp"
#include "depthcue/protocols/protocol.hpp"

#include <cstddef>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>

namespace depthcue::experiments {

// One trial regenerated from the protocol, the plan and its index alone (what a session
// shows and what `depthcue render` re-renders).
struct RegeneratedTrial {
  TrialSpec spec;
  PreparedTrial prepared;
  std::string digest; // stimuli::digestHex(sceneDigest(prepared.scene))
};
RegeneratedTrial regenerateTrial(const Controller& controller, const TrialPlan& plan,
                                 const PlannedTrial& trial, std::optional<double> adaptiveLevel);

// What the session reports after each recorded trial.
struct TrialProgress {
  std::size_t trialIndex = 0;
  std::size_t plannedTrials = 0;
  const TrialSpec* spec = nullptr;
  const PreparedTrial* prepared = nullptr;
  const Answer* answer = nullptr;
  const Score* score = nullptr;
  const std::string* digest = nullptr;
  // <exposure after="black">: the black frame presented after the exposure (null for "hold").
  const PresentedFrame* afterFrame = nullptr;
};

struct SessionOptions {
  std::string subjectId;
  std::filesystem::path outDir;                    // new sessions go here
  std::optional<std::filesystem::path> resumeFile; // continue this CSV instead
  std::string depthcueVersion;                     // provenance, from the application layer
  std::string gitSha;
  // Where experiments without an answer (focus squares) save each trial's images; default
  // <outDir or the resumed file's folder>/<session>_images.
  std::optional<std::filesystem::path> imagesDir;
  std::function<void(const std::filesystem::path& resultsFile, bool resumed,
                     std::size_t rowsAlready)>
      onStart;
  std::function<void(const TrialProgress&)> onTrial;
};

struct SessionResult {
  std::filesystem::path resultsFile;
  std::filesystem::path sidecarFile;
  std::size_t rowsResumed = 0; // complete rows found in a resumed file
  std::size_t rowsWritten = 0; // rows this run added
  std::size_t tornBytesDropped = 0;
  std::size_t skippedTrials = 0; // adaptive trials whose track had already finished
  bool aborted = false;
  std::string glRenderer;
};

// Runs (or resumes) a session. `controller` must be configured with `protocol`. Throws
// InputError for a resume file that belongs to another subject, protocol or display, or whose
// rows disagree with the plan (trial seeds); IoError for files; GlUnavailableError without GL.
SessionResult runSession(const protocols::Protocol& protocol, const Controller& controller,
                         Observer& observer, const SessionOptions& options);

// The session file name stem for a new session: "<protocol file stem>_<subject>" with
// characters outside [A-Za-z0-9._-] replaced by '_' (createUnique adds -2, -3, ...).
std::string sessionStem(const protocols::Protocol& protocol, const std::string& subjectId);

} // namespace depthcue::experiments

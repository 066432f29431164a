#pragma once

// The headless session: runSession drives a SessionRunner (session_runner.hpp) in a loop,
// with the EGL presenter on a virtual clock and an Observer that answers in-process (a model
// observer, scripted answers, the experimenter's entries).
//
// Time base: frame f of an exposure is drawn at t = f / frame rate
// (experiments::displayFrameRateHz), whatever the rendering costs, and the exposure lasts
// frames / frame rate (the frames the protocol's duration rounds to).
//
// After the exposure (<exposure after>): "black" presents one frame of an empty scene through
// the display at t = frames / frame rate, before the observer is asked; "hold" leaves the last
// exposure frame. The black frame is not part of the exposure: frames_shown and exposure_ms
// count exposure frames only.

#include "depthcue/experiments/controller.hpp"
#include "depthcue/experiments/display_presenter.hpp"
#include "depthcue/experiments/observer.hpp"
#include "depthcue/experiments/presenter.hpp"
#include "depthcue/experiments/session_runner.hpp"
#include "depthcue/experiments/trial_plan.hpp"
#include "depthcue/protocols/protocol.hpp"

#include <cstddef>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>

namespace depthcue::experiments {

// What the headless session reports after each recorded trial: the runner's record and,
// for <exposure after="black">, the black frame presented after the exposure (null for "hold").
struct TrialProgress : RecordedTrial {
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

// The EGL presenter on a virtual clock: frame t flips at exactly the exposure's start + t.
// Keeps the last frame it presented for images and tests. A trial without a volume is drawn
// once and its frame shown for the whole exposure (its scene is static).
class HeadlessPresenter final : public Presenter {
public:
  explicit HeadlessPresenter(const protocols::DisplayDescription& display);
  void setTrial(const PreparedTrial& trial) override;
  Flip present(double exposureTimeS) override;
  bool measuresFlips() const override { return false; }
  const PresentedFrame& lastFrame() const { return last_; }

private:
  DisplayPresenter presenter_;
  PresentedFrame last_;
  bool still_ = false; // the trial's scene has no volume: every frame is the same
  bool drawn_ = false; // last_ holds this trial's frame
};

// The question a headless session asks after showing `shown` for the plan's whole exposure
// (for drivers that present trials themselves: benchmarks, tests).
ObserverQuestion exposureQuestion(const RegeneratedTrial& shown,
                                  const protocols::Protocol& protocol, const TrialPlan& plan);

// Runs (or resumes) a session. `controller` must be configured with `protocol`. Throws
// InputError for a resume file that belongs to another subject, protocol or display, or whose
// rows disagree with the plan (trial seeds); IoError for files; GlUnavailableError without GL.
SessionResult runSession(const protocols::Protocol& protocol, const Controller& controller,
                         Observer& observer, const SessionOptions& options);

// `text` with characters outside [A-Za-z0-9._-] replaced by '_'.
std::string sanitisedFileName(std::string_view text);

// The session file name stem for a new session: "<protocol file stem>_<subject>" with
// characters outside [A-Za-z0-9._-] replaced by '_' (createUnique adds -2, -3, ...
// where STEM.csv or STEM.json exists).
std::string sessionStem(const protocols::Protocol& protocol, const std::string& subjectId);

} // namespace depthcue::experiments

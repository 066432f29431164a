#pragma once

// A session you step through: open (or resume) it, ask for the next step — a screen to show,
// a trial to present, the end — and record each trial's answer with what was presented. It
// holds the plan, the adaptive tracks and the writer; it never renders and never blocks, so a
// headless loop (runSession) and Qt's event loop (the subject window) drive the same code.
//
// Screens: the instructions come before the first trial of every run, a resumed one included
// (the subject is coming back); practice trials already in a resumed file are not repeated,
// and the after-practice screen comes only when the file ends inside practice. A screen is
// acknowledged by asking for the next step.

#include "depthcue/experiments/adaptive_summary.hpp"
#include "depthcue/experiments/controller.hpp"
#include "depthcue/experiments/observer.hpp"
#include "depthcue/experiments/presenter.hpp"
#include "depthcue/experiments/trial_plan.hpp"
#include "depthcue/protocols/protocol.hpp"

#include <cstddef>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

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

struct SessionOptions;

// Who runs the session and on what, for the sidecar; known before the file is opened.
struct SessionEnvironment {
  std::string observer; // Observer::description()
  std::string glVendor;
  std::string glRenderer;
  std::string glVersion;
  std::string clock;                       // Clock::description()
  std::optional<double> measuredRefreshHz; // timed swaps at start; empty on a virtual clock
  std::string vblankTiming;                // e.g. "virtual clock", "unavailable (Xvfb): ..."
  std::string screen;                      // where the subject window is; "" headless
  std::vector<std::string> warnings;       // display file vs screen, nominal vs measured rate
};

struct SessionStep {
  enum class Kind { Screen, Trial, End };
  Kind kind = Kind::End;
  // Screen:
  ScreenKind screen = ScreenKind::Instructions;
  std::string text;
  // Trial:
  const PlannedTrial* planned = nullptr;
  std::optional<RegeneratedTrial> trial;
};

// What the session reports after each recorded trial.
struct RecordedTrial {
  std::size_t trialIndex = 0;
  std::size_t plannedTrials = 0;
  std::size_t rowsInFile = 0; // resumed rows and this run's
  const TrialSpec* spec = nullptr;
  const PreparedTrial* prepared = nullptr;
  const Answer* answer = nullptr;
  const Score* score = nullptr;
  const std::string* digest = nullptr;
  const Presentation* presentation = nullptr;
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
  // Every adaptive track's estimate when the session ended or was aborted (empty without
  // tracks, and until then).
  std::vector<TrackSummary> tracks;
};

class SessionRunner {
public:
  // Locks the session file (results::SessionLock, held until the runner is destroyed), checks
  // a resume file (subject, protocol, display, seeds, adaptive state) before anything opens
  // it for writing, then creates or reopens the CSV and writes the sidecar. Throws
  // InputError for a resume file that belongs to another session, IoError for files and for
  // a file another process is running ("FILE: in use by another depthcue session (pid N);
  // ...").
  // `controller` must be configured with `protocol`; both must outlive the runner.
  SessionRunner(const protocols::Protocol& protocol, const Controller& controller,
                const SessionOptions& options, const SessionEnvironment& environment);
  ~SessionRunner();
  SessionRunner(const SessionRunner&) = delete;
  SessionRunner& operator=(const SessionRunner&) = delete;

  // The next step. After a Trial step, record() or abort() must come first (a logic_error
  // says so otherwise). The End step finishes the session (sidecar status "complete").
  SessionStep next();
  // Scores the answer of the trial handed out last, appends its row (synced) and advances the
  // adaptive track.
  RecordedTrial record(const Answer& answer, const Presentation& presentation);
  // Stops here: every recorded row stays, the sidecar says "aborted", the file is resumable.
  void abort();

  const TrialPlan& plan() const;
  const SessionResult& result() const;
  bool finished() const; // complete or aborted
  // Trials already in the file plus those recorded now, and the plan's count without trials
  // skipped for finished tracks so far.
  std::size_t trialsDone() const;
  const std::filesystem::path& resultsFile() const;
  // The adaptive tracks' current state ("" without tracks), for a live plot.
  std::string adaptiveState() const;

private:
  struct State;
  std::unique_ptr<State> state_;
};

} // namespace depthcue::experiments

#pragma once

// Steps a SessionRunner from Qt's event loop with a person (or a model observer) in front of
// the subject window: screens wait for the protocol's continue key, each trial's exposure is
// presented frame by frame through the window, the answer comes from the keyboard (keys or a
// typed number), and Escape pauses with a menu (C continues, A aborts). Aborting, or closing
// the window, keeps every recorded row and leaves the file resumable.
//
// A pause during a trial discards that presentation: after Continue the trial is shown again
// from its first frame, so every recorded answer has one uninterrupted exposure behind it.
//
// "2D with mouse" (branch counting's rotation=mouse on a monitor): dragging with the left
// button turns the scene (yaw with horizontal, pitch with vertical movement, 0.25° per pixel,
// about the screen centre) and the wheel zooms (10 % a step, 0.25× to 4×); the row logs the
// total rotation angle and the time spent dragging.

#include "depthcue/experiments/observer.hpp"
#include "depthcue/experiments/session.hpp"
#include "depthcue/gui/response_collector.hpp"
#include "depthcue/gui/subject_window.hpp"
#include "depthcue/renderer/monitor_camera.hpp"

#include <QObject>
#include <exception>
#include <memory>
#include <optional>
#include <string>

namespace depthcue::gui {

// One recorded trial, as the console shows it.
struct TrialReport {
  std::size_t trialIndex = 0;
  std::size_t trialsInFile = 0;
  std::size_t plannedTrials = 0;
  int block = 0;
  bool practice = false;
  std::string condition; // "depthMm=20"
  std::string response;
  std::optional<bool> correct;
  std::optional<double> reactionTimeMs;
  std::optional<int> framesDropped;
  std::string adaptiveTrack;
  std::optional<double> level;
  std::string adaptiveState;
};

class HumanSession final : public QObject {
  Q_OBJECT
public:
  // `modelObserver` (may be null): answers instead of the keyboard, right after each exposure.
  HumanSession(const protocols::Protocol& protocol, const experiments::Controller& controller,
               experiments::SessionOptions options, SubjectWindow& window,
               experiments::Observer* modelObserver = nullptr);
  ~HumanSession() override;

  // Opens the session file (throws what SessionRunner throws) and shows the first step.
  void start();
  void pause();
  void resume();
  void abort();
  bool paused() const { return paused_; }
  bool finished() const;
  // What stopped the session when sessionFailed came (rethrow it to keep its type).
  std::exception_ptr failure() const { return failure_; }
  // The trial on screen (or last on screen); null before the first.
  const experiments::RegeneratedTrial* currentTrial() const {
    return current_ && current_->trial ? &*current_->trial : nullptr;
  }
  // True while a screen waits for the continue key, false while a trial waits for its answer.
  bool onScreen() const { return phase_ == Phase::Screen; }
  const experiments::SessionRunner& runner() const { return *runner_; }
  const experiments::SessionResult& result() const { return runner_->result(); }

signals:
  void trialRecorded(const depthcue::gui::TrialReport& report);
  void pausedChanged(bool paused);
  void sessionFinished(bool aborted);
  void sessionFailed(const QString& message);
  // The window now waits for the subject: a screen's continue key, a trial's answer, or the
  // pause menu's choice.
  void waitingForInput();

private:
  enum class Phase { Idle, Screen, Exposure, Answer, Done };
  void step();
  void presentTrial();
  void onKeyPressed(const std::string& keyName, int qtKey, bool autoRepeat, double timeS);
  void onDragged(double dxPx, double dyPx, double timeS);
  void onWheel(double steps);
  void showOrbit();
  void finishTrial(const experiments::Answer& answer);
  void showPauseMenu();
  void showPhase();
  void fail(const std::exception& error);
  std::string entryOverlay() const;

  const protocols::Protocol& protocol_;
  const experiments::Controller& controller_;
  experiments::SessionOptions options_;
  SubjectWindow& window_;
  experiments::Observer* model_;
  std::unique_ptr<experiments::SessionRunner> runner_;
  std::optional<experiments::SessionStep> current_;
  std::optional<experiments::Presentation> presentation_;
  std::optional<experiments::Answer> earlyAnswer_; // came during the exposure
  std::unique_ptr<ResponseCollector> collector_;
  Phase phase_ = Phase::Idle;
  bool paused_ = false;
  bool pauseAsked_ = false; // Escape during an exposure: pause once it is over
  bool abortAsked_ = false; // the window closed during an exposure
  bool mouseRotation_ = false;
  renderer::OrbitRotation orbit_;
  double rotationDeg_ = 0.0;
  double rotationMs_ = 0.0;
  std::optional<double> lastDragS_;
  std::exception_ptr failure_;
};

// The total angle between two orbit orientations, in degrees (for the rotation log).
double orbitAngleDeg(const renderer::OrbitRotation& from, const renderer::OrbitRotation& to);

} // namespace depthcue::gui

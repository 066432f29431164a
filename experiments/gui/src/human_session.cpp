#include "depthcue/gui/human_session.hpp"

#include "depthcue/experiments/trial_plan.hpp"

#include <QTimer>
#include <cmath>
#include <fmt/format.h>
#include <glm/ext/matrix_transform.hpp>
#include <numbers>

namespace depthcue::gui {

namespace {

constexpr double kRadPerDragPx = 0.25 * std::numbers::pi / 180.0;
constexpr double kMaxPitchRad = 89.0 * std::numbers::pi / 180.0;
// Drag events further apart than this are separate rotations: the pause between them is not
// time spent rotating.
constexpr double kDragGapS = 0.1;

EntryKind entryKindOf(const protocols::Protocol& protocol,
                      const experiments::Controller& controller) {
  if (!controller.asksForAnswer()) {
    return EntryKind::Text;
  }
  return protocol.responses().number ? EntryKind::Number : EntryKind::Keys;
}

glm::dmat3 orbitRotation(const renderer::OrbitRotation& o) {
  const glm::dmat4 yaw = glm::rotate(glm::dmat4(1.0), o.yawRad, glm::dvec3(0.0, 1.0, 0.0));
  const glm::dmat4 pitch = glm::rotate(glm::dmat4(1.0), o.pitchRad, glm::dvec3(1.0, 0.0, 0.0));
  return glm::dmat3(pitch * yaw);
}

} // namespace

double orbitAngleDeg(const renderer::OrbitRotation& from, const renderer::OrbitRotation& to) {
  const glm::dmat3 r = glm::transpose(orbitRotation(from)) * orbitRotation(to);
  const double cosAngle = std::clamp((r[0][0] + r[1][1] + r[2][2] - 1.0) / 2.0, -1.0, 1.0);
  return std::acos(cosAngle) * 180.0 / std::numbers::pi;
}

HumanSession::HumanSession(const protocols::Protocol& protocol,
                           const experiments::Controller& controller,
                           experiments::SessionOptions options, SubjectWindow& window,
                           experiments::Observer* modelObserver)
    : protocol_(protocol), controller_(controller), options_(std::move(options)), window_(window),
      model_(modelObserver), collector_(std::make_unique<ResponseCollector>(
                                 protocol.responses(), entryKindOf(protocol, controller))) {
  // Input handlers run inside Qt's event dispatch: an error there ends the session through
  // fail(), never through Qt.
  const auto guarded = [this](auto&& action) {
    try {
      action();
    } catch (const std::exception& e) {
      fail(e);
    }
  };
  InputListener listener;
  listener.keyPressed = [this, guarded](const std::string& name, int qtKey, bool repeat, double t) {
    guarded([&] { onKeyPressed(name, qtKey, repeat, t); });
  };
  listener.keyReleased = [this](const std::string& name, bool repeat, double) {
    collector_->keyReleased(name, repeat);
  };
  listener.dragged = [this, guarded](double dx, double dy, double t) {
    guarded([&] { onDragged(dx, dy, t); });
  };
  listener.wheel = [this, guarded](double steps) { guarded([&] { onWheel(steps); }); };
  listener.closeRequested = [this, guarded] {
    if (phase_ == Phase::Done || finished()) {
      return true;
    }
    if (phase_ == Phase::Exposure) {
      abortAsked_ = true; // the frame in progress finishes, then the session aborts
    } else {
      guarded([&] { abort(); });
    }
    return false; // the window stays until its owner closes it after the session has ended
  };
  window_.setListener(std::move(listener));
}

HumanSession::~HumanSession() {
  window_.setListener({});
  window_.setFlipHook({});
}

bool HumanSession::finished() const {
  return runner_ && runner_->finished();
}

void HumanSession::start() {
  const PresentationTiming& timing = window_.timing();
  experiments::SessionEnvironment env;
  env.observer = model_ != nullptr ? model_->description() + ", shown in the subject window"
                                   : "a person at the subject window (keyboard)";
  env.glVendor = window_.glVendor();
  env.glRenderer = window_.glRenderer();
  env.glVersion = window_.glVersion();
  env.clock = experiments::SteadyClock().description();
  env.measuredRefreshHz = timing.measuredRefreshHz;
  env.vblankTiming = timing.vblankTiming;
  env.screen = window_.screenDescription() + "; " + window_.viewDescription();
  env.warnings = timing.warnings;
  runner_ = std::make_unique<experiments::SessionRunner>(protocol_, controller_, options_, env);
  QTimer::singleShot(0, this, &HumanSession::step);
}

void HumanSession::fail(const std::exception& error) {
  if (phase_ == Phase::Done && failure_) {
    return; // the first error is the one to report
  }
  phase_ = Phase::Done;
  failure_ = std::current_exception();
  try {
    if (runner_) {
      runner_->abort();
    }
  } catch (...) {
    // The error that stopped the session is the one to report.
  }
  emit sessionFailed(QString::fromStdString(error.what()));
}

void HumanSession::step() {
  // Only from Idle (a recorded trial, a left screen, a resume) or the start: a second queued
  // step must not ask the runner for more while a trial is on screen.
  if (paused_ || phase_ != Phase::Idle) {
    return;
  }
  try {
    current_ = runner_->next();
    switch (current_->kind) {
    case experiments::SessionStep::Kind::End:
      phase_ = Phase::Done;
      window_.showBlack();
      emit sessionFinished(false);
      return;
    case experiments::SessionStep::Kind::Screen:
      phase_ = Phase::Screen;
      showPhase();
      if (model_ != nullptr) {
        // A model observer reads the screen and goes on, as it does headless.
        model_->showScreen(current_->screen, current_->text);
        phase_ = Phase::Idle;
        QTimer::singleShot(0, this, &HumanSession::step);
      }
      return;
    case experiments::SessionStep::Kind::Trial:
      presentTrial();
      return;
    }
  } catch (const std::exception& e) {
    fail(e);
  }
}

void HumanSession::presentTrial() {
  const experiments::RegeneratedTrial& trial = *current_->trial;
  collector_->beginTrial();
  earlyAnswer_.reset();
  orbit_ = {};
  rotationDeg_ = 0.0;
  rotationMs_ = 0.0;
  lastDragS_.reset();
  const std::string* rotation = trial.spec.parameter("rotation");
  mouseRotation_ =
      rotation != nullptr && *rotation == "mouse" && protocol_.display().lightField() == nullptr;
  window_.setOrbit(orbit_);
  phase_ = Phase::Exposure;
  window_.setFlipHook([this](double flipS) {
    if (!collector_->afterOnset()) {
      collector_->stimulusOnset(flipS);
    }
  });
  const experiments::TrialPlan& plan = runner_->plan();
  presentation_ = experiments::presentExposure(window_, trial.prepared, plan.exposure.frames,
                                               plan.exposure.refreshHz, protocol_.exposure().after);
  window_.setFlipHook({});
  phase_ = Phase::Answer;
  if (abortAsked_) {
    abort();
    return;
  }
  if (pauseAsked_) {
    pauseAsked_ = false;
    pause();
    return;
  }
  if (model_ != nullptr) {
    const experiments::ObserverQuestion question{trial.spec,
                                                 trial.prepared,
                                                 protocol_.responses(),
                                                 protocol_.display().kind(),
                                                 presentation_->framesShown,
                                                 presentation_->exposureMs,
                                                 protocol_.exposure().after};
    const std::optional<experiments::Answer> answer = model_->answer(question);
    if (!answer) {
      abort();
      return;
    }
    finishTrial(*answer);
    return;
  }
  if (earlyAnswer_) {
    finishTrial(*earlyAnswer_);
    return;
  }
  showPhase();
}

std::string HumanSession::entryOverlay() const {
  const auto& responses = protocol_.responses();
  std::string label = responses.number ? responses.number->name : std::string("focus setting");
  std::string text = fmt::format("{}: {}_", label, collector_->typed());
  if (!collector_->entryProblem().empty()) {
    text += "   (" + collector_->entryProblem() + ")";
  }
  return text;
}

void HumanSession::showPhase() {
  if (phase_ == Phase::Screen) {
    window_.showText(current_->text,
                     fmt::format("Press {} to continue", protocol_.screens().continueKey));
  } else if (phase_ == Phase::Answer) {
    if (entryKindOf(protocol_, controller_) == EntryKind::Keys) {
      window_.showHeld();
    } else {
      window_.showHeld(entryOverlay());
    }
  }
  emit waitingForInput();
}

void HumanSession::showPauseMenu() {
  window_.showText("Paused", "C: continue    A: abort the session (every answer so far is kept)");
  emit waitingForInput();
}

void HumanSession::onKeyPressed(const std::string& keyName, int qtKey, bool autoRepeat,
                                double timeS) {
  if (phase_ == Phase::Done) {
    return;
  }
  if (paused_) {
    if (keyName == "C" && !autoRepeat) {
      resume();
    } else if (keyName == "A" && !autoRepeat) {
      abort();
    }
    return;
  }
  if (qtKey == Qt::Key_Escape) {
    if (!autoRepeat) {
      pause();
    }
    return;
  }
  if (phase_ == Phase::Idle) {
    return;
  }
  if (phase_ == Phase::Screen) {
    if (!autoRepeat && keyName == protocol_.screens().continueKey) {
      phase_ = Phase::Idle;
      QTimer::singleShot(0, this, &HumanSession::step);
    }
    return;
  }
  if (model_ != nullptr) {
    return;
  }
  const std::optional<experiments::Answer> answer =
      collector_->keyPressed(keyName, autoRepeat, timeS);
  if (phase_ == Phase::Exposure) {
    if (answer && !earlyAnswer_) {
      earlyAnswer_ = answer; // answered during the exposure: recorded once it has ended
    }
    return;
  }
  if (answer) {
    finishTrial(*answer);
  } else if (entryKindOf(protocol_, controller_) != EntryKind::Keys) {
    window_.showHeld(entryOverlay());
  }
}

void HumanSession::onDragged(double dxPx, double dyPx, double timeS) {
  if (!mouseRotation_ || paused_ || (phase_ != Phase::Exposure && phase_ != Phase::Answer)) {
    return;
  }
  renderer::OrbitRotation next = orbit_;
  next.yawRad += dxPx * kRadPerDragPx;
  next.pitchRad = std::clamp(next.pitchRad + dyPx * kRadPerDragPx, -kMaxPitchRad, kMaxPitchRad);
  rotationDeg_ += orbitAngleDeg(orbit_, next);
  if (lastDragS_ && timeS - *lastDragS_ < kDragGapS && timeS > *lastDragS_) {
    rotationMs_ += (timeS - *lastDragS_) * 1000.0;
  }
  lastDragS_ = timeS;
  orbit_ = next;
  showOrbit();
}

void HumanSession::showOrbit() {
  window_.setOrbit(orbit_);
  if (phase_ == Phase::Answer) {
    // The held stimulus redrawn at once; during the exposure the next frame shows it.
    window_.rerender(entryKindOf(protocol_, controller_) == EntryKind::Keys ? std::string()
                                                                            : entryOverlay());
  }
}

void HumanSession::onWheel(double steps) {
  if (!mouseRotation_ || paused_ || (phase_ != Phase::Exposure && phase_ != Phase::Answer)) {
    return;
  }
  // 10 % per wheel step, within a quarter and four times the scene's size.
  orbit_.zoom = std::clamp(orbit_.zoom * std::pow(1.1, steps), 0.25, 4.0);
  showOrbit();
}

void HumanSession::finishTrial(const experiments::Answer& given) {
  experiments::Answer answer = given;
  if (mouseRotation_) {
    answer.rotationDeg = rotationDeg_;
    answer.rotationMs = rotationMs_;
  }
  try {
    const experiments::RecordedTrial recorded = runner_->record(answer, *presentation_);
    TrialReport report;
    report.trialIndex = recorded.trialIndex;
    report.trialsInFile = recorded.rowsInFile;
    report.plannedTrials = recorded.plannedTrials;
    report.block = recorded.spec->block;
    report.practice = recorded.spec->practice;
    for (const auto& [factor, level] : recorded.spec->conditionLevels) {
      report.condition += (report.condition.empty() ? "" : " ") + factor + "=" + level;
    }
    report.response = recorded.answer->response;
    report.correct = recorded.score->correct;
    report.reactionTimeMs = recorded.answer->reactionTimeMs;
    report.framesDropped = presentation_->framesDropped;
    report.adaptiveTrack = recorded.spec->adaptive;
    report.level = recorded.prepared->stimulusLevel;
    report.adaptiveState = runner_->adaptiveState();
    phase_ = Phase::Idle;
    emit trialRecorded(report);
    QTimer::singleShot(0, this, &HumanSession::step);
  } catch (const std::exception& e) {
    fail(e);
  }
}

void HumanSession::pause() {
  if (paused_ || phase_ == Phase::Done || !runner_) {
    return;
  }
  if (phase_ == Phase::Exposure) {
    pauseAsked_ = true; // the exposure runs to its end, then the menu comes
    return;
  }
  paused_ = true;
  try {
    showPauseMenu();
  } catch (const std::exception& e) {
    fail(e);
    return;
  }
  emit pausedChanged(true);
}

void HumanSession::resume() {
  if (!paused_) {
    return;
  }
  paused_ = false;
  emit pausedChanged(false);
  const bool wasIdle = phase_ == Phase::Idle;
  try {
    if (phase_ == Phase::Screen) {
      showPhase();
    } else if (phase_ == Phase::Answer) {
      presentTrial(); // the interrupted trial again, from its first frame
    }
  } catch (const std::exception& e) {
    fail(e);
    return;
  }
  if (wasIdle) {
    QTimer::singleShot(0, this, &HumanSession::step);
  }
}

void HumanSession::abort() {
  if (phase_ == Phase::Done || !runner_) {
    return;
  }
  if (finished()) {
    // On the end screen every trial is recorded: stopping there completes the session.
    phase_ = Phase::Done;
    paused_ = false;
    emit sessionFinished(runner_->result().aborted);
    return;
  }
  if (phase_ == Phase::Exposure) {
    abortAsked_ = true;
    return;
  }
  phase_ = Phase::Done;
  paused_ = false;
  try {
    runner_->abort();
  } catch (const std::exception& e) {
    failure_ = std::current_exception();
    emit sessionFailed(QString::fromStdString(e.what()));
    return;
  }
  emit sessionFinished(true);
}

} // namespace depthcue::gui

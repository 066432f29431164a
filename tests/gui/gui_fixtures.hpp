#pragma once

// What the [gui] tests share: one QApplication on the X display (Xvfb under the README's test
// command), real key presses sent through the X server with the XTEST extension (the window
// gets them as it would from a keyboard, X server time stamps included), and an event pump
// with a deadline.

#include "depthcue/experiments/observer.hpp"
#include "depthcue/experiments/session.hpp"
#include "depthcue/experiments/session_setup.hpp"
#include "depthcue/gui/human_session.hpp"

#include <QApplication>
#include <QElapsedTimer>
#include <QTimer>
#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>

namespace depthcue::test {

inline QApplication& guiApplication() {
  static int argc = 1;
  static char arg0[] = "depthcue_tests_gui";
  static char* argv[] = {arg0, nullptr};
  if (std::getenv("DISPLAY") == nullptr) {
    throw std::runtime_error("the [gui] tests need an X display: run them under xvfb-run "
                             "(scripts/run-tests.sh does)");
  }
  // Made with new and deleted when the test run ends (gui_teardown.cpp): a static one would
  // be destroyed after Qt's thread-local storage and crash on the way out.
  if (QCoreApplication::instance() == nullptr) {
    new QApplication(argc, argv);
  }
  return *qApp;
}

// Presses and releases keys, moves the pointer and presses its buttons through the X server
// (XTEST); x_keyboard.cpp, which alone
// includes Xlib (its macros clash with Catch and Qt).
class XKeyboard {
public:
  XKeyboard();
  ~XKeyboard();
  XKeyboard(const XKeyboard&) = delete;
  XKeyboard& operator=(const XKeyboard&) = delete;

  // `keysym` in X's spelling: "Left", "space", "Escape", "a", "Return", "5".
  void press(const std::string& keysym) { send(keysym, true); }
  void release(const std::string& keysym) { send(keysym, false); }
  void tap(const std::string& keysym) {
    press(keysym);
    release(keysym);
  }
  // The pointer, in screen pixels, and the left button.
  void moveTo(int x, int y);
  void leftButton(bool down);
  // Wheel steps away from the user (positive) or towards (negative).
  void wheel(int steps);

private:
  void send(const std::string& keysym, bool down);
  void* display_;
};

// The X keysym of a protocol key name ("Left" -> "Left", "Space" -> "space", "A" -> "a").
inline std::string keysymOf(const std::string& keyName) {
  if (keyName == "Space") {
    return "space";
  }
  if (keyName.size() == 1 && keyName[0] >= 'A' && keyName[0] <= 'Z') {
    return std::string(1, static_cast<char>(keyName[0] - 'A' + 'a'));
  }
  return keyName;
}

// Runs Qt's event loop until `done` or `timeoutS` seconds; false on time-out.
inline bool pumpUntil(const std::function<bool()>& done, double timeoutS) {
  QElapsedTimer timer;
  timer.start();
  while (!done()) {
    if (static_cast<double>(timer.elapsed()) > timeoutS * 1000.0) {
      return false;
    }
    QCoreApplication::processEvents(QEventLoop::AllEvents, 10);
  }
  return true;
}

// Where the tests leave their screenshots: <build>/tests/gui-screenshots.
inline std::filesystem::path screenshotDir() {
  const std::filesystem::path dir = std::filesystem::current_path() / "gui-screenshots";
  std::filesystem::create_directories(dir);
  return dir;
}

// The answer the scripted subject gives to trial i: the wrong one for every third trial, else
// the correct one, so the rows hold both correct and wrong answers.
inline std::string scriptedResponse(const experiments::PreparedTrial& trial, std::size_t index) {
  if (index % 3 == 0) {
    return trial.expected == "left" ? "right" : "left";
  }
  return trial.expected;
}

// The same answers, headless.
class ScriptedObserver final : public experiments::Observer {
public:
  std::string description() const override { return "scripted"; }
  void showScreen(experiments::ScreenKind, std::string_view) override {}
  std::optional<experiments::Answer> answer(const experiments::ObserverQuestion& q) override {
    return experiments::Answer{scriptedResponse(q.trial, q.spec.trialIndex)};
  }
};

// The scripted answers' session run headless: what a person's session given them must record.
inline experiments::SessionResult runScriptedHeadless(const protocols::Protocol& protocol,
                                                      const experiments::SessionOptions& options) {
  ScriptedObserver scripted;
  return experiments::runSession(protocol, *experiments::configuredController(protocol), scripted,
                                 options);
}

// The small test displays of the [gui] tests (tests/gui/data).
inline std::filesystem::path guiDisplay(const std::string& file) {
  return std::filesystem::path(DEPTHCUE_SOURCE_DIR) / "tests" / "gui" / "data" / file;
}

// Answers every screen with the continue key and every trial as scriptedResponse does, through
// the X server, until the session ends or `stopAfter` trials are recorded (then Escape, A).
struct ScriptedSubject {
  gui::HumanSession& session;
  const protocols::Protocol& protocol;
  XKeyboard keyboard;
  std::optional<std::size_t> stopAfter;
  std::size_t recorded = 0;
  bool ended = false;
  bool aborted = false;
  bool stopping = false;

  ScriptedSubject(gui::HumanSession& s, const protocols::Protocol& p,
                  std::optional<std::size_t> stop = std::nullopt)
      : session(s), protocol(p), stopAfter(stop) {
    QObject::connect(&session, &gui::HumanSession::waitingForInput, [this] {
      // A short delay, as a person's would be, so the answer comes after the held frame.
      QTimer::singleShot(15, [this] { respond(); });
    });
    QObject::connect(&session, &gui::HumanSession::trialRecorded,
                     [this](const gui::TrialReport&) { ++recorded; });
    QObject::connect(&session, &gui::HumanSession::sessionFinished, [this](bool wasAborted) {
      ended = true;
      aborted = wasAborted;
    });
  }

  void respond() {
    if (ended) {
      return;
    }
    if (session.paused()) {
      keyboard.tap("a");
      return;
    }
    if (stopAfter && recorded >= *stopAfter && !stopping) {
      stopping = true;
      keyboard.tap("Escape");
      return;
    }
    if (session.onScreen()) {
      keyboard.tap(keysymOf(protocol.screens().continueKey));
      return;
    }
    const experiments::RegeneratedTrial* trial = session.currentTrial();
    REQUIRE(trial != nullptr);
    const std::string response = scriptedResponse(trial->prepared, trial->spec.trialIndex);
    keyboard.tap(keysymOf(protocol.responses().key(response)->key));
  }
};

} // namespace depthcue::test

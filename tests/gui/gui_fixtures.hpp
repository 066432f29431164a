#pragma once

// What the [gui] tests share: one QApplication on the X display (Xvfb under the README's test
// command), real key presses sent through the X server with the XTEST extension (the window
// gets them as it would from a keyboard, X server time stamps included), and an event pump
// with a deadline.

#include <QApplication>
#include <QElapsedTimer>
#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <functional>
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
  static QApplication application(argc, argv);
  return application;
}

// Presses and releases keys through the X server (XTEST); x_keyboard.cpp, which alone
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

} // namespace depthcue::test

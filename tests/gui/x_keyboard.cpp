#include "gui_fixtures.hpp"

#include <cstdlib>

#include <X11/Xlib.h>
#include <X11/extensions/XTest.h>

namespace depthcue::test {

XKeyboard::XKeyboard() : display_(XOpenDisplay(nullptr)) {
  if (display_ == nullptr) {
    throw std::runtime_error("XKeyboard: cannot open the X display");
  }
  int event = 0, error = 0, major = 0, minor = 0;
  if (!XTestQueryExtension(static_cast<Display*>(display_), &event, &error, &major, &minor)) {
    throw std::runtime_error("XKeyboard: the X server has no XTEST extension");
  }
}

XKeyboard::~XKeyboard() {
  XCloseDisplay(static_cast<Display*>(display_));
}

void XKeyboard::send(const std::string& keysym, bool down) {
  auto* display = static_cast<Display*>(display_);
  const KeySym sym = XStringToKeysym(keysym.c_str());
  const KeyCode code = sym == NoSymbol ? 0 : XKeysymToKeycode(display, sym);
  if (code == 0) {
    throw std::runtime_error("XKeyboard: no key for keysym '" + keysym + "'");
  }
  XTestFakeKeyEvent(display, code, down ? True : False, CurrentTime);
  XFlush(display);
}

void XKeyboard::moveTo(int x, int y) {
  auto* display = static_cast<Display*>(display_);
  XTestFakeMotionEvent(display, -1, x, y, CurrentTime);
  XFlush(display);
}

void XKeyboard::leftButton(bool down) {
  auto* display = static_cast<Display*>(display_);
  XTestFakeButtonEvent(display, 1, down ? True : False, CurrentTime);
  XFlush(display);
}

void XKeyboard::wheel(int steps) {
  auto* display = static_cast<Display*>(display_);
  const unsigned button = steps > 0 ? 4 : 5; // X's wheel buttons
  for (int i = 0; i < std::abs(steps); ++i) {
    XTestFakeButtonEvent(display, button, True, CurrentTime);
    XTestFakeButtonEvent(display, button, False, CurrentTime);
  }
  XFlush(display);
}

} // namespace depthcue::test

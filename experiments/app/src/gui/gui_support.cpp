#include "gui_support.hpp"

#include "depthcue/core/quoted_text.hpp"

#include <QApplication>
#include <cstdlib>
#include <fmt/format.h>

namespace depthcue::app {

void ensureGuiApplication(const Args& args) {
  if (QCoreApplication::instance() != nullptr) {
    if (QGuiApplication::platformName() == "offscreen" &&
        std::getenv("QT_QPA_PLATFORM") == nullptr) {
      args.fail("windows cannot open after an offscreen plot in the same process");
    }
    return;
  }
  const char* platform = std::getenv("QT_QPA_PLATFORM");
  if (platform == nullptr && std::getenv("DISPLAY") == nullptr &&
      std::getenv("WAYLAND_DISPLAY") == nullptr) {
    args.fail("no display to open windows on (neither DISPLAY nor WAYLAND_DISPLAY is set); run "
              "it in a desktop session, or under xvfb-run for a virtual screen");
  }
  static int argc = 1;
  static char arg0[] = "depthcue";
  static char* argv[] = {arg0, nullptr};
  // Made with new and deleted by closeQtApplication() before main returns: a static
  // QApplication is destroyed after Qt's own thread-local storage (created later, so
  // destroyed earlier) and crashes on the way out when a window has been shown.
  new QApplication(argc, argv);
}

void closeQtApplication() {
  delete QCoreApplication::instance();
}

gui::SubjectWindowOptions subjectWindowOptions(Args& args) {
  gui::SubjectWindowOptions options;
  const auto screen = args.option("screen");
  const std::string view = args.option("light-field-view").value_or("framelets");
  const auto eye = args.option("eye");
  options.fullScreen = !args.flag("windowed");
  if (view == "pilot") {
    options.lightField = gui::LightFieldView::Pilot;
  } else if (view != "framelets") {
    args.fail(fmt::format("--light-field-view {}: not one of: framelets, pilot", quotedText(view)));
  }
  if (eye) {
    const std::vector<double> xyz = args.toNumberList(*eye, 3, "--eye", "X,Y,Z (numbers in mm)");
    options.pilotEyeMm = glm::dvec3(xyz[0], xyz[1], xyz[2]);
    if (options.lightField != gui::LightFieldView::Pilot) {
      args.fail("--eye places the pilot view's simulated eye: give --light-field-view pilot");
    }
  }
  if (screen) {
    ensureGuiApplication(args); // the screens are the window system's
    try {
      options.screen = gui::findScreen(*screen);
    } catch (const gui::GuiError& e) {
      args.fail(e.what());
    }
  }
  return options;
}

} // namespace depthcue::app

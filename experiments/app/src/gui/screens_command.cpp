#include "command_list.hpp"
#include "gui_support.hpp"

#include "depthcue/gui/subject_window.hpp"

#include <ostream>

namespace depthcue::app {

namespace {

int runScreens(Args& args, Streams& io) {
  args.finish();
  ensureGuiApplication(args);
  io.out << "index  name  geometry  device pixel ratio  refresh  physical size\n";
  for (const std::string& line : gui::describeScreens()) {
    io.out << line << '\n';
  }
  return 0;
}

} // namespace

const Command& screensCommand() {
  static const Command command{
      "screens", "list the screens a subject window can open on",
      "usage: depthcue screens\n\n"
      "Lists every screen the window system offers: its index and name (what --screen takes),\n"
      "geometry in the desktop, device pixel ratio, refresh rate and physical size in mm as\n"
      "the screen reports them. A session warns when its display file disagrees with the\n"
      "screen it is shown on.\n",
      runScreens};
  return command;
}

} // namespace depthcue::app

#include "command_list.hpp"
#include "gui_support.hpp"

#include "depthcue/app/build_info.hpp"
#include "depthcue/core/error.hpp"
#include "depthcue/gui/console_window.hpp"

#include <QApplication>
#include <ostream>

namespace depthcue::app {

namespace {

int runConsole(Args& args, Streams& io) {
  const auto out = args.option("out");
  const auto subject = args.option("subject");
  const std::vector<std::string> protocol = args.positionals();
  args.finish();
  if (protocol.size() > 1) {
    args.fail("takes at most one PROTOCOL.xml");
  }
  ensureGuiApplication(args);
  gui::ConsoleServices services;
  services.depthcueVersion = std::string(versionString());
  services.gitSha = std::string(gitSha());
  gui::ConsoleWindow console(services);
  if (out) {
    console.setOutputFolder(QString::fromStdString(*out));
  }
  if (!protocol.empty()) {
    console.loadProtocol(QString::fromStdString(protocol.front()));
  }
  if (subject) {
    console.setSubject(QString::fromStdString(*subject));
  }
  console.show();
  io.out << "console open; close its window to quit\n";
  io.out.flush();
  return QApplication::exec();
}

} // namespace

const Command& consoleCommand() {
  static const Command command{
      "console", "open the experimenter console (protocol, subject, screen; live progress)",
      "usage: depthcue console [PROTOCOL.xml] [--out DIR] [--subject ID]\n\n"
      "Opens the experimenter console: pick a protocol (its validation errors, trials and\n"
      "expected duration are shown), the subject ID (the next free one is suggested; an ID\n"
      "whose session file exists in DIR is refused unless resume is ticked), a display file,\n"
      "the subject's screen (Identify flashes each screen's number), a human or model\n"
      "observer and the output folder (default: results). Start opens the subject window on\n"
      "that screen; the console shows the trial, block, condition, last answer, percent\n"
      "correct per condition, adaptive tracks, elapsed and remaining time and dropped frames,\n"
      "with Pause, Resume and Abort. Analyze pools the output folder through 'depthcue\n"
      "analyze' (ANOVA of correct by the first factor, psychometric fit and plot).\n",
      runConsole};
  return command;
}

} // namespace depthcue::app

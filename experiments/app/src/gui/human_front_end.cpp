// `depthcue run --observer human`: the subject window's side of the run command.

#include "front_ends_gui.hpp"
#include "gui_support.hpp"
#include "session_support.hpp"

#include "depthcue/gui/human_session.hpp"

#include <QApplication>
#include <fmt/format.h>
#include <ostream>

namespace depthcue::app {

namespace {

std::string reportLine(const gui::TrialReport& r) {
  std::string line = fmt::format("trial {}/{}", r.trialIndex + 1, r.plannedTrials);
  line += r.practice ? "  practice" : fmt::format("  block {}", r.block);
  if (!r.condition.empty()) {
    line += "  " + r.condition;
  }
  if (r.level) {
    line += fmt::format("  level {:.6g}", *r.level);
  }
  line += fmt::format("  response {}", r.response);
  if (r.correct) {
    line += fmt::format("  correct {}", *r.correct ? 1 : 0);
  }
  if (r.reactionTimeMs) {
    line += fmt::format("  rt {:.1f} ms", *r.reactionTimeMs);
  }
  if (r.framesDropped) {
    line += fmt::format("  dropped {}", *r.framesDropped);
  }
  return line;
}

// A person at the subject window: the session runs in Qt's event loop until it ends, is
// aborted (Escape, then A; or the window closed) or fails.
int runHuman(const protocols::Protocol& protocol, const experiments::Controller& controller,
             const experiments::SessionOptions& options,
             const gui::SubjectWindowOptions& windowOptions, Streams& io) {
  gui::SubjectWindow window(protocol.display(), windowOptions);
  window.open();
  io.out << fmt::format("subject window: {}  ({}; {})\n", window.screenDescription(),
                        window.glRenderer(), window.timing().vblankTiming);
  for (const std::string& w : window.timing().warnings) {
    io.err << "warning: " << w << '\n';
  }
  gui::HumanSession session(protocol, controller, options, window);
  QObject::connect(&session, &gui::HumanSession::trialRecorded,
                   [&](const gui::TrialReport& report) {
                     io.out << reportLine(report) << '\n';
                     io.out.flush();
                   });
  QObject::connect(&session, &gui::HumanSession::sessionFinished, [] { QApplication::quit(); });
  QObject::connect(&session, &gui::HumanSession::sessionFailed, [] { QApplication::quit(); });
  session.start();
  options.onStart(session.result().resultsFile, options.resumeFile.has_value(),
                  session.result().rowsResumed);
  QApplication::exec();
  window.close();
  if (session.failure()) {
    std::rethrow_exception(session.failure());
  }
  return reportEnd(session.result(), io);
}

class SubjectWindowFrontEnd final : public HumanSessionFrontEnd {
public:
  void readOptions(Args& args) override { windowOptions_ = subjectWindowOptions(args); }

  int run(Args& args, const protocols::Protocol& protocol,
          const experiments::Controller& controller, const experiments::SessionOptions& options,
          Streams& io) override {
    ensureGuiApplication(args);
    return runHuman(protocol, controller, options, windowOptions_, io);
  }

private:
  gui::SubjectWindowOptions windowOptions_;
};

} // namespace

std::unique_ptr<HumanSessionFrontEnd> makeSubjectWindowFrontEnd() {
  return std::make_unique<SubjectWindowFrontEnd>();
}

} // namespace depthcue::app

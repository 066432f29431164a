// The experimenter console as an experimenter uses it: a real Qt Widgets window and a real
// subject window under Xvfb, answers typed through the X server.

#include "file_bytes.hpp"
#include "gui_fixtures.hpp"
#include "model_session.hpp"
#include "session_fixtures.hpp"

#include "depthcue/experiments/session.hpp"
#include "depthcue/experiments/session_setup.hpp"
#include "depthcue/gui/console_window.hpp"
#include "depthcue/results/session_lock.hpp"
#include "depthcue/results/session_writer.hpp"

#include <QGuiApplication>
#include <QPixmap>
#include <QScreen>
#include <catch2/catch.hpp>
#include <fstream>
#include <unistd.h>

using namespace depthcue;
namespace fs = std::filesystem;

namespace {

const fs::path kSource(DEPTHCUE_SOURCE_DIR);
const fs::path kDemo = kSource / "protocols" / "experiments" / "demo.xml";
const fs::path kSmall = test::guiDisplay("monitor-small.xml");

gui::ConsoleServices services() {
  gui::ConsoleServices s;
  s.depthcueVersion = "test";
  return s;
}

// The text of a bundled protocol.
std::string bundled(const std::string& name) {
  return test::readBytes(kSource / "protocols" / "experiments" / name);
}

// `xml` as <dir>/experiments/<name> in the bundled layout (the display files it names in
// <dir>/displays/).
fs::path writeProtocol(const fs::path& dir, const std::string& name, const std::string& xml) {
  fs::create_directories(dir / "experiments");
  fs::copy(kSource / "protocols" / "displays", dir / "displays",
           fs::copy_options::recursive | fs::copy_options::skip_existing);
  const fs::path file = dir / "experiments" / name;
  std::ofstream(file) << xml;
  return file;
}

void saveScreenshot(QWidget& widget, const std::string& name) {
  QCoreApplication::processEvents();
  REQUIRE(widget.grab().save(QString::fromStdString((test::screenshotDir() / name).string())));
}

} // namespace

TEST_CASE("the console shows a broken protocol's error at its file, line and column", "[gui]") {
  test::guiApplication();
  test::TempDir dir("gui-console-broken");
  std::string xml = bundled("demo.xml");
  xml.replace(xml.find(R"(repetitions="6")"), 15, R"(repetitions="six")");
  const fs::path broken = writeProtocol(dir.path(), "broken.xml", xml);

  gui::ConsoleWindow console(services());
  console.show();
  console.loadProtocol(QString::fromStdString(broken.string()));
  CHECK_FALSE(console.protocolValid());
  CHECK_THAT(console.validationText().toStdString(),
             Catch::StartsWith(broken.string() + ":") &&
                 Catch::Contains("element <design> attribute 'repetitions'"));
  CHECK_FALSE(console.start());
  CHECK(console.statusText() == "load a valid protocol first");
  saveScreenshot(console, "console-validation-error.png");

  // Identify: each screen shows its index, large, over everything.
  console.identifyScreens();
  test::pumpUntil([] { return false; }, 0.3);
  const QImage screen = QGuiApplication::primaryScreen()->grabWindow(0).toImage();
  REQUIRE(screen.save(
      QString::fromStdString((test::screenshotDir() / "identify-screens.png").string())));
  // The label's dark square sits at the screen's centre.
  CHECK(qGray(screen.pixel(screen.width() / 2 - 140, screen.height() / 2)) < 60);

  console.loadProtocol(QString::fromStdString(kDemo.string()));
  CHECK(console.protocolValid());
  CHECK_THAT(console.validationText().toStdString(),
             Catch::StartsWith("valid: Demo: depth discrimination (Depth discrimination)") &&
                 Catch::Contains("24 trials (0 practice, 1 blocks)"));
}

TEST_CASE("the console runs a session end to end, refuses an existing subject unless resuming, "
          "and resumes a session aborted in the subject window",
          "[gui]") {
  test::guiApplication();
  test::TempDir dir("gui-console-session");
  const protocols::Protocol protocol = experiments::loadProtocolOn(kDemo.string(), kSmall.string());
  test::TempDir reference("gui-console-reference");
  const experiments::SessionResult expected =
      test::runScriptedHeadless(protocol, test::newSession("S01", reference.path()));

  gui::ConsoleWindow console(services());
  console.show();
  console.setOutputFolder(QString::fromStdString(dir.path().string()));
  console.setDisplayFile(QString::fromStdString(kSmall.string()));
  console.loadProtocol(QString::fromStdString(kDemo.string()));
  REQUIRE(console.protocolValid());
  CHECK(console.suggestedSubject() == "S01");
  console.setSubject("S01");

  // First run: four trials, then the subject presses Escape and A.
  REQUIRE(console.start());
  bool ended = false;
  bool aborted = false;
  QObject::connect(&console, &gui::ConsoleWindow::sessionEnded, [&](bool a) {
    ended = true;
    aborted = a;
  });
  {
    test::ScriptedSubject subject(*console.session(), protocol, 4);
    REQUIRE(test::pumpUntil([&] { return ended; }, 120.0));
  }
  CHECK(aborted);
  CHECK_THAT(console.summaryText().toStdString(), Catch::StartsWith("aborted after 4 trial(s)"));
  const fs::path file = dir.path() / "demo_S01.csv";
  REQUIRE(fs::exists(file));

  // The same subject again: refused unless resumed; the next free ID is suggested.
  CHECK(console.suggestedSubject() == "S02");
  console.setSubject("S01");
  CHECK_FALSE(console.start());
  CHECK_THAT(console.statusText().toStdString(),
             Catch::StartsWith("subject S01 already has a session file") &&
                 Catch::Contains("tick resume to continue it"));

  console.setResume(true);
  {
    // Another process resuming the same file (the lock held here through the library the
    // console resumes with): refused with the command line's words, and the file untouched.
    const std::string before = test::readBytes(file);
    const results::SessionLock held = results::SessionLock::acquire(file);
    CHECK_FALSE(console.start());
    CHECK(console.statusText().toStdString() ==
          file.string() + ": in use by another depthcue session (pid " +
              std::to_string(::getpid()) +
              "); wait for it to end, or stop that process, before running this session again");
    CHECK(test::readBytes(file) == before);
  }
  ended = false;
  REQUIRE(console.start());
  CHECK_THAT(console.statusText().toStdString(), Catch::Contains("(resumed after 4 trial(s))"));
  {
    test::ScriptedSubject subject(*console.session(), protocol);
    bool shot = false;
    QObject::connect(console.session(), &gui::HumanSession::trialRecorded,
                     [&](const gui::TrialReport& r) {
                       if (r.trialsInFile == 12 && !shot) {
                         shot = true;
                         saveScreenshot(console, "console-running.png");
                       }
                     });
    REQUIRE(test::pumpUntil([&] { return ended; }, 300.0));
    CHECK(shot);
  }
  CHECK_FALSE(aborted);
  CHECK_THAT(console.summaryText().toStdString(), Catch::StartsWith("complete: 24 trial(s)"));
  CHECK_THAT(console.progressText().toStdString(), Catch::StartsWith("trial 24 of 24"));

  // No trial lost or repeated: the file equals one uninterrupted session with the same answers.
  CHECK(test::rowsWithout(file, test::measuredColumns()) ==
        test::rowsWithout(expected.resultsFile, test::measuredColumns()));

  console.analyze();
  const std::string analysis = console.analysisText().toStdString();
  CHECK_THAT(analysis, Catch::Contains("Analysis of variance: correct ~ depthMm"));
  CHECK_THAT(analysis, Catch::Contains("psychometric fit (gauss): correct ~ stimulus_level"));
  saveScreenshot(console, "console-analyzed.png");
}

TEST_CASE("the console follows a model observer's staircase session live in the subject window",
          "[gui]") {
  test::guiApplication();
  test::TempDir dir("gui-console-staircase");
  std::string xml = bundled("depth_discrimination_staircase.xml");
  // Short: 50 ms exposures, at most 15 trials a track.
  xml.replace(xml.find(R"(durationMs="4000")"), 17, R"(durationMs="50")");
  for (std::size_t at = xml.find(R"(maxTrials="60")"); at != std::string::npos;
       at = xml.find(R"(maxTrials="60")")) {
    xml.replace(at, 14, R"(maxTrials="15")");
  }
  const fs::path protocol = writeProtocol(dir.path(), "staircase.xml", xml);

  gui::ConsoleWindow console(services());
  console.show();
  console.setOutputFolder(QString::fromStdString((dir.path() / "results").string()));
  console.setDisplayFile(QString::fromStdString(kSmall.string()));
  console.loadProtocol(QString::fromStdString(protocol.string()));
  REQUIRE(console.protocolValid());
  console.setObserver("model");
  bool ended = false;
  bool aborted = true;
  QObject::connect(&console, &gui::ConsoleWindow::sessionEnded, [&](bool a) {
    ended = true;
    aborted = a;
  });
  REQUIRE(console.start());
  REQUIRE(test::pumpUntil([&] { return ended; }, 300.0));
  CHECK_FALSE(aborted);
  const auto tracks = console.trackPoints();
  CHECK(tracks.size() == 2);
  CHECK(tracks.at("from-above") == 15);
  CHECK(tracks.at("from-below") == 15);
  const std::string summary = console.summaryText().toStdString();
  CHECK_THAT(summary, Catch::StartsWith("complete: 33 trial(s)"));
  // Each track's threshold, as the command line prints it at the end.
  CHECK_THAT(summary,
             Catch::Matches(R"([\s\S]*\ntrack from-above \(staircase, depthMm\): )"
                            R"([^\n]*; finished: 15 of 15 trials\ntrack from-below )"
                            R"(\(staircase, depthMm\): [^\n]*; finished: 15 of 15 trials)"));
  saveScreenshot(console, "console-staircase.png");
}

// A person's session in a real subject window under Xvfb: key presses go through the X
// server (XTEST), the window's pixels are read back, and the rows are held against a headless
// session that got the same answers from a scripted observer through the same SessionRunner.

#include "gui_fixtures.hpp"
#include "model_session.hpp"
#include "session_fixtures.hpp"

#include "depthcue/experiments/controller.hpp"
#include "depthcue/experiments/session.hpp"
#include "depthcue/experiments/session_setup.hpp"
#include "depthcue/gui/human_session.hpp"
#include "depthcue/gui/subject_window.hpp"
#include "depthcue/renderer/gl_context.hpp"
#include "depthcue/renderer/light_field_simulator.hpp"
#include "depthcue/results/provenance.hpp"
#include "depthcue/results/result_schema.hpp"
#include "depthcue/results/session_writer.hpp"

#include <QTimer>
#include <catch2/catch.hpp>
#include <fmt/format.h>
#include <fstream>

using namespace depthcue;
namespace fs = std::filesystem;

using test::newSession;
using test::readBytes;
using test::runScriptedHeadless;
using test::ScriptedSubject;
using test::TempDir;

namespace {

const fs::path kSource(DEPTHCUE_SOURCE_DIR);
const fs::path kDemo = kSource / "protocols" / "experiments" / "demo.xml";

// The bundled protocol `name` on the test display `displayFile` (tests/gui/data).
protocols::Protocol bundledOn(const std::string& name, const std::string& displayFile) {
  return experiments::loadProtocolOn((kSource / "protocols" / "experiments" / name).string(),
                                     test::guiDisplay(displayFile).string());
}

protocols::Protocol demoOn(const std::string& displayFile) {
  return bundledOn("demo.xml", displayFile);
}

gui::SubjectWindowOptions fullScreen(gui::LightFieldView view = gui::LightFieldView::Framelets) {
  gui::SubjectWindowOptions options;
  options.fullScreen = true; // covers the screen: the pointer, and so the keyboard, is in it
  options.lightField = view;
  options.captureFrames = true;
  return options;
}

// The centre `w` x `h` of a capture (where the window draws an image of that size).
renderer::Image8 centre(const renderer::Image8& capture, int w, int h) {
  REQUIRE(capture.width >= w);
  REQUIRE(capture.height >= h);
  renderer::Image8 out(w, h, 4);
  const int x0 = (capture.width - w) / 2;
  const int y0 = (capture.height - h) / 2;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      for (int c = 0; c < 4; ++c) {
        out.at(x, y, c) = capture.at(x0 + x, y0 + y, c);
      }
    }
  }
  return out;
}

int maxDifference(const renderer::Image8& a, const renderer::Image8& b) {
  REQUIRE(a.width == b.width);
  REQUIRE(a.height == b.height);
  int worst = 0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i) {
    if (i % 4 == 3) {
      continue; // the window's alpha is not shown
    }
    worst = std::max(worst, std::abs(int(a.pixels[i]) - int(b.pixels[i])));
  }
  return worst;
}

// The scripted answers' session run headless, in a folder of its own: what a person's session
// given the same answers must record.
struct HeadlessReference {
  HeadlessReference(const protocols::Protocol& protocol, const std::string& subject)
      : dir("gui-headless-" + subject),
        result(runScriptedHeadless(protocol, newSession(subject, dir.path()))) {}
  TempDir dir;
  experiments::SessionResult result;
};

// How a person's session in a subject window ended.
struct WindowRun {
  bool aborted = false;
  std::exception_ptr failure;
  experiments::SessionResult result;
};

// A person's session of `options` in a full-screen subject window, answered by a
// ScriptedSubject to its end (within `timeoutS`).
WindowRun runScriptedWindow(const protocols::Protocol& protocol,
                            const experiments::SessionOptions& options, gui::LightFieldView view,
                            double timeoutS) {
  const auto controller = experiments::configuredController(protocol);
  gui::SubjectWindow window(protocol.display(), fullScreen(view));
  window.open();
  gui::HumanSession session(protocol, *controller, options, window);
  ScriptedSubject subject(session, protocol);
  session.start();
  REQUIRE(test::pumpUntil([&] { return subject.ended; }, timeoutS));
  return {subject.aborted, session.failure(), session.result()};
}

} // namespace

TEST_CASE("a person's session of demo.xml in the subject window records what the same answers "
          "give headless, with measured timing",
          "[gui]") {
  test::guiApplication();
  const protocols::Protocol protocol = demoOn("monitor-small.xml");
  const HeadlessReference reference(protocol, "S1");

  TempDir human("gui-human");
  const WindowRun run = runScriptedWindow(protocol, newSession("S1", human.path()),
                                          gui::LightFieldView::Framelets, 300.0);
  CHECK_FALSE(run.aborted);
  CHECK_FALSE(run.failure);

  const fs::path file = run.result.resultsFile;
  CHECK(file.filename() == reference.result.resultsFile.filename());
  const auto guiRows = test::rowsWithout(file, test::measuredColumns());
  const auto headlessRows =
      test::rowsWithout(reference.result.resultsFile, test::measuredColumns());
  REQUIRE(guiRows.size() == 24);
  CHECK(guiRows == headlessRows);

  // Every row of the person's session carries its timing, consistent within itself.
  const results::SessionFileContents contents = results::readSessionFile(file);
  const auto col = [&](std::string_view name) {
    return results::columnPosition(contents.header, name);
  };
  for (const auto& row : contents.rows) {
    const double onset = std::stod(row[col("onset_s")]);
    const double response = std::stod(row[col("response_s")]);
    const double rt = std::stod(row[col("reaction_time_ms")]);
    CHECK(rt == Approx((response - onset) * 1000.0).margin(1e-3));
    CHECK(rt > 0.0);
    CHECK(row[col("frames_shown")] == "3");
    CHECK_FALSE(row[col("frames_dropped")].empty());
    CHECK(std::count(row[col("flip_times_ms")].begin(), row[col("flip_times_ms")].end(), ' ') ==
          1); // two flips after the first
    CHECK(row[col("early_responses")] == "0");
  }
  // The headless session measured none of it.
  const results::SessionFileContents virtualRows =
      results::readSessionFile(reference.result.resultsFile);
  CHECK(virtualRows.rows.front()[col("onset_s")].empty());
  CHECK(virtualRows.rows.front()[col("frames_dropped")].empty());

  const std::string json = readBytes(results::sidecarPath(file));
  CHECK_THAT(json, Catch::Contains("\"clock\": \"std::chrono::steady_clock (CLOCK_MONOTONIC)"));
  CHECK_THAT(json,
             Catch::Contains(
                 "\"vblank_timing\": \"unavailable: swaps return at once, not once per refresh"));
  CHECK_THAT(json, Catch::Contains("display file 'small test monitor' is 320x180 px"));
  CHECK_THAT(json, Catch::Contains("\"status\": \"complete\""));
}

TEST_CASE("the subject window shows the pixels the headless renderer draws, per display kind",
          "[gui]") {
  test::guiApplication();
  struct Case {
    std::string display;
    gui::LightFieldView view;
    std::string shot;
  };
  for (const Case& c : {Case{"monitor-small.xml", gui::LightFieldView::Framelets, "monitor"},
                        Case{"stereo-small.xml", gui::LightFieldView::Framelets, "anaglyph"},
                        Case{"", gui::LightFieldView::Pilot, "light-field-pilot"},
                        Case{"", gui::LightFieldView::Framelets, "light-field-framelets"}}) {
    INFO(c.shot);
    const protocols::Protocol protocol =
        c.display.empty() ? protocols::loadProtocol(kDemo) : demoOn(c.display);
    const auto controller = experiments::configuredController(protocol);
    const experiments::TrialPlan plan = experiments::planTrials(protocol, 1);
    const experiments::RegeneratedTrial trial =
        experiments::regenerateTrial(*controller, plan, plan.trials.front(), std::nullopt);

    // Headless first, in an EGL context of its own.
    renderer::Image8 expected;
    {
      renderer::GlContext context;
      experiments::DisplayPresenter presenter(protocol.display());
      presenter.setTrial(trial.prepared);
      const experiments::PresentedFrame frame = presenter.render(0.0);
      if (frame.monitor) {
        expected = *frame.monitor;
      } else if (frame.stereo) {
        expected = frame.stereo->composed;
      } else if (c.view == gui::LightFieldView::Pilot) {
        const auto& lf = *protocol.display().lightField();
        expected = renderer::toImage8(renderer::simulateLightFieldView(
            lf, frame.lightField->views, glm::dvec3(0.0, lf.viewer.yMm, lf.viewer.zMm)));
      } else {
        expected = frame.lightField->framelets.back(); // the last one the window shows
      }
    }
    gui::SubjectWindow window(protocol.display(), fullScreen(c.view));
    window.open();
    window.setTrial(trial.prepared);
    window.present(0.0);
    const renderer::Image8 shown = centre(window.lastCapture(), expected.width, expected.height);
    CHECK(maxDifference(shown, expected) == 0);
    renderer::writePng(test::screenshotDir() / ("subject-trial-" + c.shot + ".png"),
                       window.lastCapture());
  }
}

TEST_CASE("quad-buffered stereo without stereo buffers is refused with what the surface offers",
          "[gui]") {
  test::guiApplication();
  const protocols::Protocol protocol = demoOn("stereo-quad-small.xml");
  gui::SubjectWindow window(protocol.display(), fullScreen());
  CHECK_THROWS_WITH(window.open(),
                    "quad-buffered stereo: this screen's OpenGL surface offers no stereo "
                    "(left/right) back buffers; use another output (anaglyph-red-cyan, "
                    "side-by-side, top-bottom, row-interleaved) or a driver with stereo visuals");
}

TEST_CASE("Escape pauses with a menu, abort keeps every answer, and the session resumes from its "
          "file without losing or repeating a trial",
          "[gui]") {
  test::guiApplication();
  const protocols::Protocol protocol = demoOn("stereo-small.xml");
  const auto controller = experiments::configuredController(protocol);
  // The uninterrupted reference first: EGL cannot be made current while a window's context is.
  const HeadlessReference reference(protocol, "S2");
  TempDir dir("gui-abort");
  fs::path file;
  {
    gui::SubjectWindow window(protocol.display(), fullScreen());
    window.open();
    gui::HumanSession session(protocol, *controller, newSession("S2", dir.path()), window);
    ScriptedSubject subject(session, protocol, 5);
    bool sawPause = false;
    QObject::connect(&session, &gui::HumanSession::pausedChanged, [&](bool paused) {
      if (paused) {
        sawPause = true;
        renderer::writePng(test::screenshotDir() / "subject-pause-menu.png", window.lastCapture());
      }
    });
    bool sawInstructions = false;
    QObject::connect(&session, &gui::HumanSession::waitingForInput, [&] {
      if (session.onScreen() && !sawInstructions) {
        // The instructions screen, as the subject sees it first.
        sawInstructions = true;
        renderer::writePng(test::screenshotDir() / "subject-instructions.png",
                           window.lastCapture());
      }
    });
    session.start();
    REQUIRE(test::pumpUntil([&] { return subject.ended; }, 120.0));
    CHECK(subject.aborted);
    CHECK(sawPause);
    CHECK(sawInstructions);
    CHECK(session.result().rowsWritten == 5);
    file = session.result().resultsFile;
  }
  const std::string json = readBytes(results::sidecarPath(file));
  CHECK_THAT(json, Catch::Contains("\"status\": \"aborted\""));

  // Resume from the file: the remaining trials, then the whole equals one uninterrupted run.
  experiments::SessionOptions resume = newSession("S2", dir.path());
  resume.resumeFile = file;
  const WindowRun run = runScriptedWindow(protocol, resume, gui::LightFieldView::Framelets, 300.0);
  CHECK_FALSE(run.aborted);
  CHECK(run.result.rowsResumed == 5);
  CHECK(run.result.rowsWritten == 19);
  CHECK(test::rowsWithout(file, test::measuredColumns()) ==
        test::rowsWithout(reference.result.resultsFile, test::measuredColumns()));
}

TEST_CASE("branch counting on the 2D monitor: a typed count with Backspace and Enter, and the "
          "mouse rotation logged in the row",
          "[gui]") {
  test::guiApplication();
  const protocols::Protocol protocol = bundledOn("branch_counting.xml", "monitor-small.xml");
  const auto controller = experiments::configuredController(protocol);
  TempDir dir("gui-branches");
  gui::SubjectWindow window(protocol.display(), fullScreen());
  window.open();
  gui::HumanSession session(protocol, *controller, newSession("S3", dir.path()), window);
  test::XKeyboard input;
  std::vector<gui::TrialReport> reports;
  bool ended = false;
  bool typedShot = false;
  bool zoomChanged = false;
  int step = 0;
  QObject::connect(&session, &gui::HumanSession::trialRecorded,
                   [&](const gui::TrialReport& r) { reports.push_back(r); });
  QObject::connect(&session, &gui::HumanSession::sessionFinished, [&](bool) { ended = true; });
  // Screens: Space. Trial 0: drag 100 px to the right in 10 steps, then type the true count
  // with a wrong digit corrected. Trial 1: the true count plus one. Then Escape, A.
  QObject::connect(&session, &gui::HumanSession::waitingForInput, [&] {
    QTimer::singleShot(15, [&] {
      if (ended) {
        return;
      }
      if (session.paused()) {
        input.tap("a");
        return;
      }
      if (session.onScreen()) {
        input.tap("space");
        return;
      }
      if (reports.size() >= 2) {
        input.tap("Escape");
        return;
      }
      if (step++ > 0) {
        return; // the typed keys below each redraw the entry: answer once per trial
      }
      const int truth = *session.currentTrial()->prepared.expectedNumber;
      if (reports.empty()) {
        input.moveTo(640, 512);
        input.leftButton(true);
        for (int i = 1; i <= 10; ++i) {
          input.moveTo(640 + 10 * i, 512);
          test::pumpUntil([] { return false; }, 0.02);
        }
        input.leftButton(false);
        test::pumpUntil([] { return false; }, 0.05);
        const renderer::Image8 beforeZoom = window.lastCapture();
        input.wheel(3);
        test::pumpUntil([] { return false; }, 0.1);
        zoomChanged = window.lastCapture().pixels != beforeZoom.pixels;
        for (const char digit : std::to_string(truth)) {
          input.tap(std::string(1, digit));
          test::pumpUntil([] { return false; }, 0.03); // a second press of one key is no repeat
        }
        input.tap("9");
        test::pumpUntil([] { return false; }, 0.05);
        renderer::writePng(test::screenshotDir() / "subject-number-entry.png",
                           window.lastCapture());
        typedShot = true;
        input.tap("BackSpace");
        input.tap("Return");
      } else {
        for (const char digit : std::to_string(truth + 1)) {
          input.tap(std::string(1, digit));
          test::pumpUntil([] { return false; }, 0.03);
        }
        input.tap("KP_Enter");
      }
    });
  });
  QObject::connect(&session, &gui::HumanSession::trialRecorded, [&] { step = 0; });
  session.start();
  REQUIRE(test::pumpUntil([&] { return ended; }, 120.0));
  REQUIRE(reports.size() == 2);
  CHECK(typedShot);
  CHECK(zoomChanged); // the wheel zoomed the held scene
  CHECK(reports[0].correct == true);
  CHECK(reports[1].correct == false);

  const results::SessionFileContents contents =
      results::readSessionFile(session.result().resultsFile);
  const auto col = [&](std::string_view name) {
    return results::columnPosition(contents.header, name);
  };
  REQUIRE(contents.rows.size() == 2);
  CHECK(contents.rows[0][col("error_size")] == "0");
  CHECK(contents.rows[1][col("error_size")] == "1");
  // 100 px of yaw at 0.25 degrees per pixel.
  CHECK(std::stod(contents.rows[0][col("rotation_deg")]) == Approx(25.0).margin(1e-6));
  CHECK(std::stod(contents.rows[0][col("rotation_ms")]) > 0.0);
  CHECK(std::stod(contents.rows[1][col("rotation_deg")]) == 0.0);
  CHECK(contents.rows[0][col("frames_shown")] == "60");
}

TEST_CASE("a person's session of demo.xml on the light field's pilot view records what the same "
          "answers give headless",
          "[gui]") {
  test::guiApplication();
  const protocols::Protocol protocol = protocols::loadProtocol(kDemo); // the 96-projector display
  const HeadlessReference reference(protocol, "S4");

  TempDir human("gui-pilot");
  const WindowRun run = runScriptedWindow(protocol, newSession("S4", human.path()),
                                          gui::LightFieldView::Pilot, 600.0);
  CHECK_FALSE(run.aborted);
  CHECK(test::rowsWithout(run.result.resultsFile, test::measuredColumns()) ==
        test::rowsWithout(reference.result.resultsFile, test::measuredColumns()));
  const results::SessionFileContents contents = results::readSessionFile(run.result.resultsFile);
  const std::size_t onset = results::columnPosition(contents.header, "onset_s");
  const std::size_t rt = results::columnPosition(contents.header, "reaction_time_ms");
  for (const auto& row : contents.rows) {
    CHECK_FALSE(row[onset].empty());
    CHECK(std::stod(row[rt]) > 0.0);
  }
}

TEST_CASE("focus squares: the experimenter types each photograph's camera focus setting", "[gui]") {
  test::guiApplication();
  const protocols::Protocol protocol = bundledOn("focus_squares.xml", "monitor-small.xml");
  const auto controller = experiments::configuredController(protocol);
  TempDir dir("gui-focus");
  gui::SubjectWindow window(protocol.display(), fullScreen());
  window.open();
  gui::HumanSession session(protocol, *controller, newSession("S5", dir.path()), window);
  test::XKeyboard input;
  const std::vector<std::vector<std::string>> typed = {
      {"5", "4", "0"}, {"6", "0", "0", "period", "5"}, {"6", "minus", "BackSpace", "6", "0"}};
  std::size_t trial = 0;
  bool ended = false;
  QObject::connect(&session, &gui::HumanSession::sessionFinished, [&](bool) { ended = true; });
  QObject::connect(&session, &gui::HumanSession::trialRecorded, [&] { ++trial; });
  bool answering = false;
  QObject::connect(&session, &gui::HumanSession::waitingForInput, [&] {
    QTimer::singleShot(15, [&] {
      if (ended) {
        return;
      }
      if (session.onScreen()) {
        input.tap("space");
        return;
      }
      if (answering) {
        return; // each typed key redraws the entry; the keys below are sent once
      }
      answering = true;
      for (const std::string& key : typed.at(trial)) {
        input.tap(key);
        // A person does not hit a key twice within a millisecond; X (and Qt) would take a
        // release and press with one time stamp for auto-repeat.
        test::pumpUntil([] { return false; }, 0.03);
      }
      input.tap("Return");
    });
  });
  QObject::connect(&session, &gui::HumanSession::trialRecorded, [&] { answering = false; });
  session.start();
  REQUIRE(test::pumpUntil([&] { return ended; }, 120.0));
  const results::SessionFileContents contents =
      results::readSessionFile(session.result().resultsFile);
  const std::size_t response = results::columnPosition(contents.header, "response");
  const std::size_t setting = results::columnPosition(contents.header, "focusSetting");
  REQUIRE(contents.rows.size() == 3);
  CHECK(contents.rows[0][setting] == "near");
  CHECK(contents.rows[0][response] == "540");
  CHECK(contents.rows[1][response] == "600.5");
  CHECK(contents.rows[2][response] == "660");
  CHECK(contents.rows[2][results::columnPosition(contents.header, "correct")].empty());
}

TEST_CASE("a light field with two outputs opens a window per output, each showing its framelets",
          "[gui]") {
  test::guiApplication();
  std::string xml = readBytes(kSource / "protocols" / "displays" / "holovizio-96.xml");
  xml.replace(xml.find("</depthcue-display>"), 19,
              "  <outputs><output framelets=\"0 1 2\"/><output framelets=\"3 4 5\"/></outputs>\n"
              "</depthcue-display>");
  TempDir dir("gui-outputs");
  const fs::path display = dir.path() / "two-outputs.xml";
  std::ofstream(display) << xml;
  const protocols::Protocol protocol =
      experiments::loadProtocolOn(kDemo.string(), display.string());
  const auto controller = experiments::configuredController(protocol);
  const experiments::TrialPlan plan = experiments::planTrials(protocol, 1);
  const experiments::RegeneratedTrial trial =
      experiments::regenerateTrial(*controller, plan, plan.trials.front(), std::nullopt);
  std::vector<renderer::Image8> framelets;
  {
    renderer::GlContext context;
    experiments::DisplayPresenter presenter(protocol.display());
    presenter.setTrial(trial.prepared);
    framelets = presenter.render(0.0).lightField->framelets;
  }
  REQUIRE(framelets.size() == 6);
  gui::SubjectWindow window(protocol.display(), fullScreen());
  window.open();
  REQUIRE(window.outputs() == 2);
  // One screen here: the second output shares it, and the session says so.
  const auto& warnings = window.timing().warnings;
  CHECK(std::any_of(warnings.begin(), warnings.end(), [](const std::string& w) {
    return w.starts_with("light field output 1 has no screen of its own");
  }));
  window.setTrial(trial.prepared);
  window.present(0.0);
  // Three refreshes per 3D frame: each output ends on its third framelet.
  const renderer::Image8& first = window.outputCapture(0);
  const renderer::Image8& second = window.outputCapture(1);
  CHECK(maxDifference(centre(first, 1280, 1024), framelets[2]) == 0);
  CHECK(maxDifference(centre(second, 1280, 1024), framelets[5]) == 0);
}

TEST_CASE("closing the subject window mid-session aborts it with every answer kept, and "
          "stopping on the end screen completes it",
          "[gui]") {
  test::guiApplication();
  const protocols::Protocol protocol = demoOn("monitor-small.xml");
  const auto controller = experiments::configuredController(protocol);
  TempDir dir("gui-close");
  {
    gui::SubjectWindow window(protocol.display(), fullScreen());
    window.open();
    gui::HumanSession session(protocol, *controller, newSession("S6", dir.path()), window);
    ScriptedSubject subject(session, protocol);
    bool closed = false;
    QObject::connect(&session, &gui::HumanSession::trialRecorded, [&](const gui::TrialReport& r) {
      if (r.trialsInFile == 3 && !closed) {
        closed = true;
        // The window system's close (the title bar's button, a window manager's shortcut).
        QTimer::singleShot(0, [&] { window.close(); });
      }
    });
    session.start();
    REQUIRE(test::pumpUntil([&] { return subject.ended; }, 60.0));
    CHECK(subject.aborted);
    CHECK_FALSE(session.failure());
    CHECK(session.result().rowsWritten >= 3);
    CHECK(session.result().rowsWritten <= 4); // the trial on screen at the close may finish
  }
  // A session stopped on its end screen (Escape, A) has every trial: it is complete.
  TempDir whole("gui-end-screen");
  gui::SubjectWindow window(protocol.display(), fullScreen());
  window.open();
  gui::HumanSession session(protocol, *controller, newSession("S7", whole.path()), window);
  test::XKeyboard keyboard;
  bool ended = false;
  bool aborted = true;
  QObject::connect(&session, &gui::HumanSession::sessionFinished, [&](bool a) {
    ended = true;
    aborted = a;
  });
  QObject::connect(&session, &gui::HumanSession::waitingForInput, [&] {
    QTimer::singleShot(15, [&] {
      if (ended) {
        return;
      }
      if (session.paused()) {
        keyboard.tap("a");
      } else if (session.onScreen() && session.runner().finished()) {
        keyboard.tap("Escape"); // the end screen
      } else if (session.onScreen()) {
        keyboard.tap("space");
      } else {
        const auto* trial = session.currentTrial();
        keyboard.tap(trial->prepared.expected == "left" ? "Left" : "Right");
      }
    });
  });
  session.start();
  REQUIRE(test::pumpUntil([&] { return ended; }, 60.0));
  CHECK_FALSE(aborted);
  CHECK(session.result().rowsWritten == 24);
  const std::string json = readBytes(results::sidecarPath(session.result().resultsFile));
  CHECK_THAT(json, Catch::Contains("\"status\": \"complete\""));
  CHECK_THAT(json, Catch::Contains("; 2D monitor\""));
}

#include "depthcue/core/error.hpp"
#include "depthcue/experiments/display_presenter.hpp"
#include "depthcue/experiments/image_observer.hpp"
#include "depthcue/experiments/session.hpp"
#include "depthcue/experiments/session_runner.hpp"
#include "depthcue/experiments/session_setup.hpp"
#include "depthcue/experiments/trial_plan.hpp"
#include "depthcue/renderer/gl_context.hpp"
#include "message_of.hpp"
#include "protocol_xml.hpp"
#include "temp_files.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <numbers>
#include <string>

using namespace depthcue;
using namespace depthcue::experiments;
namespace fs = std::filesystem;

namespace {

constexpr double kArcsecPerRad = 180.0 / std::numbers::pi * 3600.0;

// A 480 x 270 version of the bundled 24-inch monitor (same size in mm, 1.107 mm pixels), as a
// 2D or a stereo display, so the cylinder's frames stay cheap on llvmpipe.
struct SmallMonitors : test::TempDir {
  SmallMonitors() : TempDir("image-observer") {
    const char* screen =
        R"(  <screen widthMm="531.36" heightMm="298.89" widthPx="480" heightPx="270" refreshHz="60"/>
)";
    std::ofstream(path() / "ortho.xml")
        << R"(<depthcue-display version="1" kind="monitor-2d" name="small orthographic">
)" << screen
        << R"(  <viewing distanceMm="600" projection="orthographic"/>
</depthcue-display>
)";
    std::ofstream(path() / "stereo.xml")
        << R"(<depthcue-display version="1" kind="stereo-monitor" name="small stereo">
)" << screen
        << R"(  <viewing distanceMm="600" projection="perspective"/>
  <stereo eyeSeparationMm="63" output="side-by-side"/>
</depthcue-display>
)";
  }
};

protocols::Protocol parsed(const test::ProtocolXml& xml, const fs::path& base) {
  return protocols::parseProtocol(xml.text(), "t.xml", base);
}

std::string bundled(const std::string& name) {
  return (test::bundledDisplays() / name).string();
}

// Depth discrimination at d = 100 mm, 40 mm squares, on `display`.
test::ProtocolXml depthXml(const std::string& display, const std::string& durationMs) {
  test::ProtocolXml xml;
  xml.display(display)
      .levels("depthMm", {"100"})
      .design("4", "sequential")
      .set("exposure", "durationMs", durationMs);
  return xml;
}

// The rotating cylinder, small (24³ voxels), 100 ms at 90°/s, X-ray.
test::ProtocolXml cylinderXml(const std::string& display) {
  test::ProtocolXml xml;
  xml.display(display)
      .experiment("rotating-cylinder", {{"volumeSize", "24"}, {"speedDegPerS", "90"}})
      .levels("rendering", {"xray"})
      .design("6", "sequential")
      .set("exposure", "durationMs", "100");
  return xml;
}

struct Observed {
  ImageEvidence evidence;
  std::string expected;
  std::string response;
};

// Presents the first planned trial whose expected answer is `side` to an image observer, frame
// by frame as the headless session does, and asks it.
Observed observe(const protocols::Protocol& protocol, const std::string& side,
                 const std::string& subject = "S1") {
  renderer::GlContext context;
  const auto controller = configuredController(protocol);
  const TrialPlan plan = planTrials(protocol, subjectNumberFromId(subject));
  for (const PlannedTrial& planned : plan.trials) {
    const RegeneratedTrial shown = regenerateTrial(*controller, plan, planned, std::nullopt);
    if (shown.prepared.expected != side) {
      continue;
    }
    DisplayPresenter presenter(protocol.display());
    presenter.setTrial(shown.prepared);
    ImageObserver observer(protocol, subject);
    for (int f = 0; f < plan.exposure.frames; ++f) {
      const double t = f / plan.exposure.refreshHz;
      observer.seeFrame(presenter.render(t), t);
    }
    const ObserverQuestion question = exposureQuestion(shown, protocol, plan);
    const auto answer = observer.answer(question);
    REQUIRE(answer);
    return {observer.lastEvidence(), shown.prepared.expected, answer->response};
  }
  FAIL("no planned trial expects " << side);
  return {};
}

// The relative disparity a viewer at distance D with eyes e apart sees between a rectangle
// on the screen and one d behind it, as the small angle of its on-screen shift e·d / (D + d).
double relativeDisparityArcsec(double eyesMm, double distanceMm, double depthMm) {
  return eyesMm * depthMm / (distanceMm + depthMm) / distanceMm * kArcsecPerRad;
}

} // namespace

TEST_CASE("the image observer reads the light field's disparity from its simulated eyes", "[gl]") {
  const auto protocol =
      parsed(depthXml(bundled("holovizio-96.xml"), "100"), test::bundledDisplays());
  const double predicted = relativeDisparityArcsec(65.0, 1000.0, 100.0); // 1219 arcsec
  for (const std::string side : {"left", "right"}) {
    INFO("front " << side);
    const Observed seen = observe(protocol, side);
    // The nearer rectangle has the more crossed disparity: left in front gives Δd < 0.
    CHECK(seen.evidence.disparityCue ==
          Approx(side == "left" ? -predicted : predicted).epsilon(0.1));
    CHECK(seen.response == side);
  }
}

TEST_CASE("with its head moving the image observer adds the light field's motion parallax",
          "[gl]") {
  test::ProtocolXml xml = depthXml(bundled("holovizio-96.xml"), "1000");
  xml.put(test::XmlElement("image-observer", {{"seed", "4"}, {"headSpeedMmPerS", "200"}}));
  const auto protocol = parsed(xml, test::bundledDisplays());
  // 13 frames at 12.5 Hz: the head moves 200 mm/s × 0.96 s between the first and the last;
  // the back rectangle's image moves with it by travel·d / (D + d) on the screen, the front
  // one (on the screen) not at all.
  const double travelMm = 200.0 * 12.0 / 12.5;
  const double predicted = travelMm * 100.0 / 1100.0 / 1000.0 * kArcsecPerRad; // 3600 arcsec
  const Observed seen = observe(protocol, "left");
  // The back rectangle is the right one: it moves with the head, the left one stays, so
  // Δp = shift(left) − shift(right) < 0, which says "left", as the disparity does.
  CHECK(seen.evidence.parallaxCue == Approx(-predicted).epsilon(0.05));
  CHECK(seen.evidence.disparityCue < 0.0);
  CHECK(seen.response == "left");
}

TEST_CASE("the stereo monitor's two images give the image observer its disparity", "[gl]") {
  const SmallMonitors dir;
  const auto protocol = parsed(depthXml((dir.path() / "stereo.xml").string(), "50"), dir.path());
  const double predicted = relativeDisparityArcsec(63.0, 600.0, 100.0);
  const Observed seen = observe(protocol, "right");
  CHECK(seen.evidence.disparityCue == Approx(predicted).epsilon(0.1));
  CHECK(seen.response == "right");
}

TEST_CASE("on the 2D monitor the image observer has no depth evidence and guesses", "[gl]") {
  test::ProtocolXml xml = depthXml(bundled("monitor-2d.xml"), "50");
  xml.put(test::XmlElement("image-observer", {{"seed", "4"}, {"disparityNoiseArcsec", "0"}}));
  const auto protocol = parsed(xml, test::bundledDisplays());
  const Observed seen = observe(protocol, "left");
  CHECK(seen.evidence.samples == 2); // both rectangles were found in both frames
  CHECK(seen.evidence.disparityCue == 0.0);
  CHECK(seen.evidence.guessed);
}

TEST_CASE("the image observer tells the cylinder's direction from stereo images", "[gl]") {
  const SmallMonitors dir;
  const auto protocol = parsed(cylinderXml((dir.path() / "stereo.xml").string()), dir.path());
  for (const std::string side : {"left", "right"}) {
    INFO("direction " << side);
    const Observed seen = observe(protocol, side);
    CHECK(seen.evidence.samples > 20);
    // "right": the near side moves right, so near blocks are faster to the right.
    CHECK((seen.evidence.disparityCue > 0.0) == (side == "right"));
    CHECK(seen.response == side);
  }
}

TEST_CASE("one image in both eyes gives the cylinder's observer motion but no depth order",
          "[gl]") {
  const SmallMonitors dir;
  test::ProtocolXml xml = cylinderXml((dir.path() / "ortho.xml").string());
  // No disparity noise: every block's disparity stays exactly 0, neither nearer nor farther.
  xml.put(test::XmlElement("image-observer", {{"seed", "4"}, {"disparityNoiseArcsec", "0"}}));
  const auto protocol = parsed(xml, dir.path());
  const Observed seen = observe(protocol, "right");
  CHECK(seen.evidence.samples > 20);        // it measured the motion ...
  CHECK(seen.evidence.speedCue != 0.0);     // ... both ways ...
  CHECK(seen.evidence.disparityCue == 0.0); // ... but could not tell which layer is in front
}

TEST_CASE("the image observer's answers repeat for a subject and its noise differs between "
          "subjects",
          "[gl]") {
  const SmallMonitors dir;
  test::ProtocolXml xml = depthXml((dir.path() / "stereo.xml").string(), "50");
  // Noise large against the 100 mm step, so the draws show in the decisions.
  xml.put(test::XmlElement("image-observer", {{"seed", "4"}, {"disparityNoiseArcsec", "5000"}}));
  const auto protocol = parsed(xml, dir.path());
  const Observed a = observe(protocol, "right", "S1");
  const Observed b = observe(protocol, "right", "S1");
  const Observed c = observe(protocol, "right", "S2");
  CHECK(a.evidence.decision == b.evidence.decision);
  CHECK(a.evidence.disparityCue == c.evidence.disparityCue); // the same pixels ...
  CHECK(a.evidence.decision != c.evidence.decision);         // ... another subject's noise
}

TEST_CASE("the image observer answers only the experiments whose cue it measures") {
  test::ProtocolXml xml;
  xml.experiment("branch-counting", {});
  const auto protocol = parsed(xml, test::bundledDisplays());
  CHECK(test::messageOf([&] { ImageObserver(protocol, "S1"); }) ==
        "--observer image answers rotating-cylinder and depth-discrimination, not "
        "'branch-counting'");
}

TEST_CASE("the light field shows a depth below its projector pixel without disparity", "[gl]") {
  // 1 mm behind the screen, the back rectangle's edges fall on the same pixels of the
  // projectors either eye sees (1.5625 mm at the screen): its relative disparity is zero, where
  // the geometry predicts 13 arcsec. 12 mm, a pixel and more, shows what geometry predicts.
  test::ProtocolXml fine = depthXml(bundled("holovizio-96.xml"), "100");
  fine.levels("depthMm", {"1"});
  fine.put(test::XmlElement("image-observer", {{"seed", "4"}, {"disparityNoiseArcsec", "0"}}));
  const Observed small = observe(parsed(fine, test::bundledDisplays()), "right");
  CHECK(std::abs(small.evidence.disparityCue) < 0.5); // arcsec
  fine.levels("depthMm", {"12"});
  const Observed large = observe(parsed(fine, test::bundledDisplays()), "right");
  CHECK(large.evidence.disparityCue ==
        Approx(relativeDisparityArcsec(65.0, 1000.0, 12.0)).epsilon(0.1));
}

TEST_CASE("the headless session shows the image observer each exposure frame and no other",
          "[gl]") {
  // The image observer as the session drives it, counting the frames it is shown before each
  // answer: the black frame after each exposure must not be among them.
  struct Counting final : Observer {
    ImageObserver inner;
    std::vector<int> framesPerAnswer;
    int frames = 0;
    explicit Counting(const protocols::Protocol& p) : inner(p, "S1") {}
    std::string description() const override { return inner.description(); }
    void showScreen(ScreenKind, std::string_view) override {}
    bool watchesFrames() const override { return true; }
    void seeFrame(const renderer::PresentedFrame& frame, double t) override {
      ++frames;
      inner.seeFrame(frame, t);
    }
    std::optional<Answer> answer(const ObserverQuestion& q) override {
      framesPerAnswer.push_back(frames);
      frames = 0;
      return inner.answer(q);
    }
  };
  const SmallMonitors dir;
  test::ProtocolXml xml = cylinderXml((dir.path() / "stereo.xml").string());
  xml.design("2", "sequential");
  const auto protocol = parsed(xml, dir.path());
  const auto controller = configuredController(protocol);
  Counting observer(protocol);
  SessionOptions options;
  options.subjectId = "S1";
  options.outDir = dir.path() / "out";
  const SessionResult result = runSession(protocol, *controller, observer, options);
  CHECK(result.rowsWritten == 2);
  // 100 ms at 60 Hz: 6 frames a trial, the exposure's and nothing else.
  CHECK(observer.framesPerAnswer == std::vector<int>{6, 6});
}

#include "depthcue/core/error.hpp"
#include "depthcue/core/random.hpp"
#include "depthcue/experiments/controller.hpp"
#include "depthcue/experiments/trial_plan.hpp"
#include "depthcue/stimuli/cylinder_volume.hpp"
#include "depthcue/stimuli/rectangle_pair.hpp"
#include "message_of.hpp"
#include "protocol_xml.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

using namespace depthcue;
using namespace depthcue::experiments;

namespace {

using test::messageOf;
using test::ProtocolXml;

// A protocol for `controller` with `parameters` on the HoloVizio light field, 100 ms
// exposures, left/right keys and no model observer; its design is each test's own.
ProtocolXml xmlFor(const std::string& controller,
                   const std::vector<std::pair<std::string, std::string>>& parameters = {}) {
  return ProtocolXml{}
      .experiment(controller, parameters)
      .display("holovizio-96.xml")
      .set("exposure", "durationMs", "100")
      .modelObservers({});
}

// Two depths (50 and 10 mm), two sequential repetitions.
ProtocolXml depthXml(const std::vector<std::pair<std::string, std::string>>& parameters) {
  return xmlFor("depth-discrimination", parameters)
      .levels("depthMm", {"50", "10"})
      .design("2", "sequential");
}

// The message of scoring `response` (without a reaction time).
std::string scoreError(const Controller& controller, const PreparedTrial& trial,
                       const std::string& response) {
  return messageOf([&] { (void)controller.score(trial, {response, std::nullopt}); });
}

protocols::Protocol parsed(const ProtocolXml& xml) {
  return protocols::parseProtocol(xml.text(), "t.xml", test::bundledDisplays());
}

// <responses> of one number from 0 to 60.
test::XmlElement cornersFrom0To60() {
  return test::XmlElement{
      "responses",
      {},
      {test::XmlElement{"number", {{"name", "corners"}, {"min", "0"}, {"max", "60"}}}}};
}

// Branch counting of five branches on the 2D monitor, one trial, a corner count answer.
protocols::Protocol branchCountingOnMonitor() {
  return parsed(xmlFor("branch-counting", {{"branches", "5"}})
                    .display("monitor-2d.xml")
                    .drop("conditions")
                    .design("1", "sequential")
                    .put(cornersFrom0To60()));
}

// Depth discrimination with one staircase "s" of five trials; `track` gives its parameter,
// start, steps and range.
protocols::Protocol adaptiveDepthProtocol(const std::string& track) {
  return parsed(xmlFor("depth-discrimination", {{"baseSizeMm", "40"}})
                    .adaptive("alternate", {"<staircase id=\"s\" " + track +
                                            " up=\"1\" down=\"1\" maxTrials=\"5\" "
                                            "thresholdReversals=\"1\"/>"}));
}

} // namespace

TEST_CASE("the registry holds the four experiments of the study in order") {
  const auto registry = controllerRegistry();
  REQUIRE(registry.size() == 4);
  CHECK(registry[0].info.id == "rotating-cylinder");
  CHECK(registry[1].info.id == "focus-squares");
  CHECK(registry[2].info.id == "depth-discrimination");
  CHECK(registry[3].info.id == "branch-counting");
  for (const ControllerEntry& entry : registry) {
    const auto controller = entry.make();
    CHECK(controller->info().id == entry.info.id);
    CHECK(controller->info().protocolVersion == protocols::kProtocolFormatVersion);
    CHECK_FALSE(controller->configured());
  }
}

TEST_CASE("an unknown controller id lists the known ones") {
  CHECK(messageOf([] { makeController("stereo-acuity"); }) ==
        "unknown experiment controller 'stereo-acuity' (known: rotating-cylinder, "
        "focus-squares, depth-discrimination, branch-counting)");
}

TEST_CASE("depth discrimination enlarges the back rectangle by a d / N from the design viewer") {
  const protocols::Protocol protocol = parsed(depthXml({{"baseSizeMm", "40"}}));
  const auto controller = makeController("depth-discrimination");
  controller->configure(protocol);
  const TrialPlan plan = planTrials(protocol, 1);
  REQUIRE(plan.trials.size() == 4);
  const TrialSpec spec = controller->specify(plan, plan.trials[0], std::nullopt);
  // Sequential, condition-major: the first trial is depthMm = 50.
  REQUIRE(spec.parameter("depthMm") != nullptr);
  CHECK(*spec.parameter("depthMm") == "50");
  // N defaults to the HoloVizio file's design viewer distance, 1000 mm.
  CHECK(*spec.parameter("viewingDistanceMm") == "1000");
  const PreparedTrial trial = controller->prepare(spec);
  REQUIRE(trial.scene.rectangles.size() == 2);
  // The front side is drawn as documented in rectangle_pair.hpp, from the trial seed.
  const bool frontLeft =
      Random(deriveStreamSeed(spec.seed, stimuli::kRectangleSideStream)).below(2) == 0;
  CHECK(trial.expected == (frontLeft ? "left" : "right"));
  const auto& front = trial.scene.rectangles[frontLeft ? 0 : 1];
  const auto& back = trial.scene.rectangles[frontLeft ? 1 : 0];
  CHECK(front.widthMm == Approx(40.0));
  CHECK(back.widthMm == Approx(40.0 + 40.0 * 50.0 / 1000.0)); // 42 mm
  CHECK(front.centreMm.z - back.centreMm.z == Approx(50.0));
  CHECK(*trial.stimulusLevel == 50.0);

  CHECK(controller->score(trial, {trial.expected, 500.0}).correct == true);
  CHECK(controller->score(trial, {frontLeft ? "right" : "left", 500.0}).correct == false);
  CHECK_FALSE(controller->score(trial, {trial.expected, 500.0}).errorSize.has_value());
  CHECK(scoreError(*controller, trial, "up") == "response 'up' is not one of: left, right");
  // User text is escaped, so the message stays on one line.
  CHECK(scoreError(*controller, trial, "up\nthen") ==
        "response 'up\\nthen' is not one of: left, right");
}

TEST_CASE("a controller rejects unknown, missing and out-of-range parameters at their place") {
  const auto controller = makeController("depth-discrimination");
  SECTION("unknown parameter") {
    const auto protocol = parsed(depthXml({{"baseSizeMm", "40"}, {"sizeMm", "40"}}));
    CHECK(messageOf([&] { controller->configure(protocol); }) ==
          "t.xml:4:5: parameter 'sizeMm': not a parameter of depth-discrimination (known: "
          "baseSizeMm, aspect, viewingDistanceMm, depthMm, frontZMm, marginMm, fieldOfViewDeg, "
          "compensateSize)");
  }
  SECTION("missing required parameter") {
    const auto protocol = parsed(depthXml({}));
    CHECK(messageOf([&] { controller->configure(protocol); }) ==
          "t.xml:2:3: parameter 'baseSizeMm' is required by depth-discrimination (width a of "
          "the front rectangle)");
    CHECK_FALSE(controller->configured());
  }
  SECTION("value out of range") {
    const auto protocol = parsed(depthXml({{"baseSizeMm", "-4"}}));
    const std::string message = messageOf([&] { controller->configure(protocol); });
    CHECK(message.rfind("t.xml:3:5: parameter 'baseSizeMm': ", 0) == 0);
  }
  SECTION("a factor that is no parameter") {
    const auto protocol =
        parsed(depthXml({{"baseSizeMm", "40"}, {"depthMm", "10"}}).levels("colour", {"red"}));
    const std::string message = messageOf([&] { controller->configure(protocol); });
    CHECK(message.find(": factor 'colour' is not a parameter of depth-discrimination (known: "
                       "baseSizeMm, ") != std::string::npos);
    CHECK(message.rfind("t.xml:8:", 0) == 0);
  }
  SECTION("a factor level out of range") {
    const auto protocol = parsed(depthXml({{"baseSizeMm", "40"}}).levels("depthMm", {"-1"}));
    const std::string message = messageOf([&] { controller->configure(protocol); });
    CHECK(message.find("parameter 'depthMm': ") != std::string::npos);
  }
  SECTION("responses that are not left and right") {
    using test::XmlElement;
    const auto protocol =
        parsed(depthXml({{"baseSizeMm", "40"}})
                   .put(XmlElement{"responses",
                                   {},
                                   {XmlElement{"key", {{"response", "near"}, {"key", "N"}}},
                                    XmlElement{"key", {{"response", "far"}, {"key", "F"}}}}}));
    CHECK(messageOf([&] { controller->configure(protocol); }) ==
          "t.xml:2:3: depth-discrimination needs exactly the key responses 'left' and 'right'");
  }
  SECTION("a protocol naming another controller") {
    const auto protocol =
        parsed(xmlFor("branch-counting").levels("depthMm", {"50", "10"}).design("2", "sequential"));
    CHECK(messageOf([&] { controller->configure(protocol); }) ==
          "t.xml:2:3: protocol names controller 'branch-counting', not 'depth-discrimination'");
  }
}

TEST_CASE("the rotating cylinder expects the direction drawn from the trial seed") {
  const auto protocol =
      parsed(xmlFor("rotating-cylinder", {{"speedDegPerS", "30"}, {"volumeSize", "16"}})
                 .levels("rendering", {"xray", "mip"})
                 .design("1", "sequential"));
  const auto controller = makeController("rotating-cylinder");
  controller->configure(protocol);
  const TrialPlan plan = planTrials(protocol, 3);
  REQUIRE(plan.trials.size() == 2);
  for (std::size_t i = 0; i < 2; ++i) {
    const TrialSpec spec = controller->specify(plan, plan.trials[i], std::nullopt);
    const PreparedTrial trial = controller->prepare(spec);
    const bool left =
        Random(deriveStreamSeed(spec.seed, stimuli::kCylinderDirectionStream)).below(2) == 0;
    CHECK(trial.expected == (left ? "left" : "right"));
    CHECK(trial.volumeStyle == (i == 0 ? VolumeStyle::XRay : VolumeStyle::Mip));
    REQUIRE(trial.scene.volumes.size() == 1);
    CHECK(trial.scene.volumes[0].volume.dims.x == 16);
    CHECK(std::abs(trial.scene.volumes[0].spinDegPerS) == 30.0);
    CHECK(controller->score(trial, {trial.expected, 1.0}).correct == true);
  }
}

TEST_CASE("branch counting scores the count and the size of the error") {
  const auto protocol = branchCountingOnMonitor();
  const auto controller = makeController("branch-counting");
  controller->configure(protocol);
  const TrialPlan plan = planTrials(protocol, 1);
  const TrialSpec spec = controller->specify(plan, plan.trials[0], std::nullopt);
  CHECK(*spec.parameter("rotation") == "mouse"); // the 2D monitor's mouse rotation
  const PreparedTrial trial = controller->prepare(spec);
  REQUIRE(trial.expectedNumber.has_value());
  const int truth = *trial.expectedNumber;
  CHECK(truth >= 2);
  CHECK(truth <= 6);
  const Score exact = controller->score(trial, {std::to_string(truth), 1000.0});
  CHECK(exact.correct == true);
  CHECK(exact.errorSize == 0.0);
  const Score off = controller->score(trial, {std::to_string(truth + 3), 1000.0});
  CHECK(off.correct == false);
  CHECK(off.errorSize == 3.0);
  CHECK(scoreError(*controller, trial, "61") == "response '61' is not a whole number in [0, 60]");
  CHECK(scoreError(*controller, trial, "two") == "response 'two' is not a whole number in [0, 60]");
}

TEST_CASE("branch counting needs a number response and minLines <= maxLines") {
  const auto controller = makeController("branch-counting");
  const auto keys = parsed(xmlFor("branch-counting").drop("conditions").design("1", "sequential"));
  CHECK(messageOf([&] { controller->configure(keys); }) ==
        "t.xml:2:3: branch-counting needs a number response (the corner count)");
  const auto lines = parsed(xmlFor("branch-counting", {{"minLines", "4"}, {"maxLines", "2"}})
                                .drop("conditions")
                                .design("1", "sequential")
                                .put(cornersFrom0To60()));
  CHECK(messageOf([&] { controller->configure(lines); }) ==
        "t.xml:4:5: parameter 'maxLines': must be >= minLines (4)");
}

TEST_CASE("focus squares asks for no answer and scores nothing") {
  const auto protocol = parsed(xmlFor("focus-squares")
                                   .levels("focusSetting", {"near", "far"})
                                   .design("1", "sequential")
                                   .drop("responses"));
  const auto controller = makeController("focus-squares");
  controller->configure(protocol);
  CHECK_FALSE(controller->asksForAnswer());
  const TrialPlan plan = planTrials(protocol, 1);
  const PreparedTrial trial =
      controller->prepare(controller->specify(plan, plan.trials[1], std::nullopt));
  CHECK(trial.scene.polylines.size() == 9);
  CHECK(trial.expected.empty());
  const Score score = controller->score(trial, {"far", std::nullopt});
  CHECK_FALSE(score.correct.has_value());
  CHECK_FALSE(score.errorSize.has_value());
}

TEST_CASE("an adaptive track may drive only a level parameter") {
  const auto protocol = adaptiveDepthProtocol(
      "parameter=\"aspect\" start=\"1\" stepSizes=\"0.1\" min=\"0.5\" max=\"2\"");
  const auto controller = makeController("depth-discrimination");
  const std::string message = messageOf([&] { controller->configure(protocol); });
  CHECK(message.find(": adaptive track 's': parameter 'aspect' cannot be driven by "
                     "depth-discrimination (drivable: depthMm)") != std::string::npos);
}

TEST_CASE("a controller's public calls in the wrong state name the call and the reason") {
  const auto protocol = branchCountingOnMonitor();
  const TrialPlan plan = planTrials(protocol, 1);
  const auto controller = makeController("branch-counting");
  const auto stateMessage = [](auto&& call) { return messageOf<StateError>(call); };
  // Before configure(), in every build type (an assert would vanish in Release).
  CHECK(stateMessage([&] { controller->specify(plan, plan.trials[0], std::nullopt); }) ==
        "Controller::specify: configure() the controller first");
  CHECK(stateMessage([&] { controller->prepare(TrialSpec{}); }) ==
        "Controller::prepare: configure() the controller first");
  CHECK(stateMessage([&] { controller->score(PreparedTrial{}, Answer{"1"}); }) ==
        "Controller::score: configure() the controller first");

  controller->configure(protocol);
  PlannedTrial elsewhere = plan.trials[0];
  elsewhere.condition = plan.conditions.size();
  CHECK(stateMessage([&] { controller->specify(plan, elsewhere, std::nullopt); }) ==
        "Controller::specify: the trial's condition is not one of the plan's");
  // A spec this controller's specify() did not make.
  CHECK(stateMessage([&] { controller->prepare(TrialSpec{}); }) ==
        "Controller::prepare: the spec has no parameter 'branches' (make it with specify())");
  TrialSpec spec = controller->specify(plan, plan.trials[0], std::nullopt);
  for (auto& [name, value] : spec.parameters) {
    if (name == "branches") {
      value = "five";
    }
  }
  CHECK(stateMessage([&] { controller->prepare(spec); }) ==
        "Controller::prepare: the spec's parameter 'branches' is not a whole number");
  CHECK(stateMessage([] { specToNumber("1.5x"); }) ==
        "specToNumber: the spec text is not a number");
}

TEST_CASE("an adaptive trial specified without its level names the call and the reason") {
  const auto protocol = adaptiveDepthProtocol(
      "parameter=\"depthMm\" start=\"60\" stepSizes=\"4\" min=\"1\" max=\"100\"");
  const auto controller = makeController("depth-discrimination");
  controller->configure(protocol);
  const TrialPlan plan = planTrials(protocol, 1);
  REQUIRE(plan.trials.at(0).track.has_value());
  CHECK_THROWS_AS(controller->specify(plan, plan.trials[0], std::nullopt), StateError);
  CHECK_THROWS_WITH(controller->specify(plan, plan.trials[0], std::nullopt),
                    "Controller::specify: an adaptive trial needs the level its track chose");
}

TEST_CASE("every integer parameter of every controller has an upper bound") {
  // Nothing validate accepts may overflow an int or spin a run: a count without a ceiling
  // (branches="2147483648", maxLines="1000000000") did both before it had one.
  for (const ControllerEntry& entry : controllerRegistry()) {
    const auto controller = entry.make();
    for (const ParameterInfo& p : controller->parameters()) {
      if (p.type == ParameterType::Integer) {
        INFO(entry.info.id << " " << p.name);
        REQUIRE(p.integerRange.max.has_value());
        CHECK(*p.integerRange.max <= 1000000);
        CHECK_THAT(p.rangeText(), Catch::StartsWith("must be in ["));
      }
    }
  }
}

TEST_CASE("branch counting's counts beyond their range are refused where they are written") {
  const auto controller = makeController("branch-counting");
  const auto refusal = [&](const std::string& name, const std::string& value) {
    const auto protocol = parsed(xmlFor("branch-counting", {{name, value}})
                                     .display("monitor-2d.xml")
                                     .drop("conditions")
                                     .design("1", "sequential")
                                     .put(cornersFrom0To60()));
    return messageOf([&] { controller->configure(protocol); });
  };
  CHECK(refusal("branches", "2147483648") ==
        "t.xml:3:5: parameter 'branches': 2147483648 is out of range (must be in [1, 1000])");
  CHECK(refusal("branches", "1000000000") ==
        "t.xml:3:5: parameter 'branches': 1000000000 is out of range (must be in [1, 1000])");
  CHECK(refusal("maxLines", "1000000000") ==
        "t.xml:3:5: parameter 'maxLines': 1000000000 is out of range (must be in [1, 100])");
  CHECK(refusal("maxAttemptsPerVertex", "100001") ==
        "t.xml:3:5: parameter 'maxAttemptsPerVertex': 100001 is out of range (must be in [1, "
        "100000])");
  const auto largest = parsed(xmlFor("branch-counting", {{"branches", "1000"}})
                                  .display("monitor-2d.xml")
                                  .drop("conditions")
                                  .design("1", "sequential")
                                  .put(cornersFrom0To60()));
  CHECK_NOTHROW(controller->configure(largest)); // the bound itself is allowed
}

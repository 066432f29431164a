#include "depthcue/core/error.hpp"
#include "depthcue/core/random.hpp"
#include "depthcue/experiments/controller.hpp"
#include "depthcue/experiments/trial_plan.hpp"
#include "depthcue/stimuli/cylinder_volume.hpp"
#include "depthcue/stimuli/rectangle_pair.hpp"
#include <functional>

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <string>

using namespace depthcue;
using namespace depthcue::experiments;

namespace {

const std::filesystem::path kDisplays =
    std::filesystem::path(DEPTHCUE_SOURCE_DIR) / "protocols" / "displays";

// A protocol for `controller` with `experiment` inside <experiment>, `body` after <display>.
protocols::Protocol protocolFor(const std::string& controller, const std::string& experiment,
                                const std::string& body, const std::string& responses,
                                const std::string& display = "holovizio-96.xml") {
  const std::string xml = "<depthcue-protocol version=\"1\" name=\"t\">\n"
                          "  <experiment controller=\"" +
                          controller + "\">\n" + experiment +
                          "  </experiment>\n"
                          "  <display file=\"" +
                          display + "\"/>\n" + body +
                          "\n  <exposure durationMs=\"100\" after=\"black\"/>\n" + responses +
                          "\n  <seed value=\"42\"/>\n</depthcue-protocol>\n";
  return protocols::parseProtocol(xml, "t.xml", kDisplays);
}

const std::string kLeftRight = "  <responses>\n    <key response=\"left\" key=\"Left\"/>\n"
                               "    <key response=\"right\" key=\"Right\"/>\n  </responses>";

const std::string kDepthFactor = "  <conditions>\n    <factor name=\"depthMm\">\n"
                                 "      <level value=\"50\"/>\n      <level value=\"10\"/>\n"
                                 "    </factor>\n  </conditions>\n"
                                 "  <design repetitions=\"2\" order=\"sequential\"/>";

// Depth discrimination with one staircase "s" of five trials; `track` gives its parameter,
// start, steps and range.
protocols::Protocol adaptiveDepthProtocol(const std::string& track) {
  const std::string body = "  <adaptive interleave=\"alternate\">\n    <staircase id=\"s\" " +
                           track +
                           " up=\"1\" down=\"1\" maxTrials=\"5\" thresholdReversals=\"1\"/>\n"
                           "  </adaptive>";
  return protocolFor("depth-discrimination", "    <parameter name=\"baseSizeMm\" value=\"40\"/>\n",
                     body, kLeftRight);
}

std::string messageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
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
  const protocols::Protocol protocol =
      protocolFor("depth-discrimination", "    <parameter name=\"baseSizeMm\" value=\"40\"/>\n",
                  kDepthFactor, kLeftRight);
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
  CHECK(messageOf([&] {
          controller->score(trial, {"up", std::nullopt});
        }) == "response 'up' is not one of: left, right");
  // User text is escaped, so the message stays on one line.
  CHECK(messageOf([&] {
          controller->score(trial, {"up\nthen", std::nullopt});
        }) == "response 'up\\nthen' is not one of: left, right");
}

TEST_CASE("a controller rejects unknown, missing and out-of-range parameters at their place") {
  const auto controller = makeController("depth-discrimination");
  SECTION("unknown parameter") {
    const auto protocol = protocolFor("depth-discrimination",
                                      "    <parameter name=\"baseSizeMm\" value=\"40\"/>\n"
                                      "    <parameter name=\"sizeMm\" value=\"40\"/>\n",
                                      kDepthFactor, kLeftRight);
    CHECK(messageOf([&] { controller->configure(protocol); }) ==
          "t.xml:4:5: parameter 'sizeMm': not a parameter of depth-discrimination (known: "
          "baseSizeMm, aspect, viewingDistanceMm, depthMm, frontZMm, marginMm, fieldOfViewDeg, "
          "compensateSize)");
  }
  SECTION("missing required parameter") {
    const auto protocol = protocolFor("depth-discrimination", "", kDepthFactor, kLeftRight);
    CHECK(messageOf([&] { controller->configure(protocol); }) ==
          "t.xml:2:3: parameter 'baseSizeMm' is required by depth-discrimination (width a of "
          "the front rectangle)");
    CHECK_FALSE(controller->configured());
  }
  SECTION("value out of range") {
    const auto protocol =
        protocolFor("depth-discrimination", "    <parameter name=\"baseSizeMm\" value=\"-4\"/>\n",
                    kDepthFactor, kLeftRight);
    const std::string message = messageOf([&] { controller->configure(protocol); });
    CHECK(message.rfind("t.xml:3:5: parameter 'baseSizeMm': ", 0) == 0);
  }
  SECTION("a factor that is no parameter") {
    const std::string body = "  <conditions>\n    <factor name=\"colour\">\n"
                             "      <level value=\"red\"/>\n    </factor>\n  </conditions>\n"
                             "  <design repetitions=\"1\" order=\"sequential\"/>";
    const auto protocol = protocolFor("depth-discrimination",
                                      "    <parameter name=\"baseSizeMm\" value=\"40\"/>\n"
                                      "    <parameter name=\"depthMm\" value=\"10\"/>\n",
                                      body, kLeftRight);
    const std::string message = messageOf([&] { controller->configure(protocol); });
    CHECK(message.find(": factor 'colour' is not a parameter of depth-discrimination (known: "
                       "baseSizeMm, ") != std::string::npos);
    CHECK(message.rfind("t.xml:8:", 0) == 0);
  }
  SECTION("a factor level out of range") {
    const std::string body = "  <conditions>\n    <factor name=\"depthMm\">\n"
                             "      <level value=\"-1\"/>\n    </factor>\n  </conditions>\n"
                             "  <design repetitions=\"1\" order=\"sequential\"/>";
    const auto protocol =
        protocolFor("depth-discrimination", "    <parameter name=\"baseSizeMm\" value=\"40\"/>\n",
                    body, kLeftRight);
    const std::string message = messageOf([&] { controller->configure(protocol); });
    CHECK(message.find("parameter 'depthMm': ") != std::string::npos);
  }
  SECTION("responses that are not left and right") {
    const std::string responses = "  <responses>\n    <key response=\"near\" key=\"N\"/>\n"
                                  "    <key response=\"far\" key=\"F\"/>\n  </responses>";
    const auto protocol =
        protocolFor("depth-discrimination", "    <parameter name=\"baseSizeMm\" value=\"40\"/>\n",
                    kDepthFactor, responses);
    CHECK(messageOf([&] { controller->configure(protocol); }) ==
          "t.xml:2:3: depth-discrimination needs exactly the key responses 'left' and 'right'");
  }
  SECTION("a protocol naming another controller") {
    const auto protocol = protocolFor("branch-counting", "", kDepthFactor, kLeftRight);
    CHECK(messageOf([&] { controller->configure(protocol); }) ==
          "t.xml:2:3: protocol names controller 'branch-counting', not 'depth-discrimination'");
  }
}

TEST_CASE("the rotating cylinder expects the direction drawn from the trial seed") {
  const std::string body = "  <conditions>\n    <factor name=\"rendering\">\n"
                           "      <level value=\"xray\"/>\n      <level value=\"mip\"/>\n"
                           "    </factor>\n  </conditions>\n"
                           "  <design repetitions=\"1\" order=\"sequential\"/>";
  const auto protocol = protocolFor("rotating-cylinder",
                                    "    <parameter name=\"speedDegPerS\" value=\"30\"/>\n"
                                    "    <parameter name=\"volumeSize\" value=\"16\"/>\n",
                                    body, kLeftRight);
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
  const std::string body = "  <design repetitions=\"1\" order=\"sequential\"/>";
  const std::string responses =
      "  <responses>\n    <number name=\"corners\" min=\"0\" max=\"60\"/>\n  </responses>";
  const auto protocol =
      protocolFor("branch-counting", "    <parameter name=\"branches\" value=\"5\"/>\n", body,
                  responses, "monitor-2d.xml");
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
  CHECK(messageOf([&] {
          controller->score(trial, {"61", std::nullopt});
        }) == "response '61' is not a whole number in [0, 60]");
  CHECK(messageOf([&] {
          controller->score(trial, {"two", std::nullopt});
        }) == "response 'two' is not a whole number in [0, 60]");
}

TEST_CASE("branch counting needs a number response and minLines <= maxLines") {
  const std::string body = "  <design repetitions=\"1\" order=\"sequential\"/>";
  const auto controller = makeController("branch-counting");
  const auto keys = protocolFor("branch-counting", "", body, kLeftRight);
  CHECK(messageOf([&] { controller->configure(keys); }) ==
        "t.xml:2:3: branch-counting needs a number response (the corner count)");
  const std::string responses =
      "  <responses>\n    <number name=\"corners\" min=\"0\" max=\"60\"/>\n  </responses>";
  const auto lines = protocolFor("branch-counting",
                                 "    <parameter name=\"minLines\" value=\"4\"/>\n"
                                 "    <parameter name=\"maxLines\" value=\"2\"/>\n",
                                 body, responses);
  CHECK(messageOf([&] { controller->configure(lines); }) ==
        "t.xml:4:5: parameter 'maxLines': must be >= minLines (4)");
}

TEST_CASE("focus squares asks for no answer and scores nothing") {
  const std::string body = "  <conditions>\n    <factor name=\"focusSetting\">\n"
                           "      <level value=\"near\"/>\n      <level value=\"far\"/>\n"
                           "    </factor>\n  </conditions>\n"
                           "  <design repetitions=\"1\" order=\"sequential\"/>";
  const auto protocol = protocolFor("focus-squares", "", body, "");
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
  const std::string responses =
      "  <responses>\n    <number name=\"corners\" min=\"0\" max=\"60\"/>\n  </responses>";
  const auto protocol = protocolFor(
      "branch-counting", "    <parameter name=\"branches\" value=\"5\"/>\n",
      "  <design repetitions=\"1\" order=\"sequential\"/>", responses, "monitor-2d.xml");
  const TrialPlan plan = planTrials(protocol, 1);
  const auto controller = makeController("branch-counting");
  const auto stateMessage = [](const std::function<void()>& f) -> std::string {
    try {
      f();
    } catch (const StateError& e) {
      return e.what();
    }
    return "(no error)";
  };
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

#include "depthcue/protocols/protocol.hpp"
#include "message_of.hpp"
#include "protocol_xml.hpp"

#include <catch2/catch.hpp>
#include <filesystem>
#include <fmt/format.h>
#include <string>

using namespace depthcue;
using namespace depthcue::protocols;

namespace {

const std::filesystem::path kDisplays = test::bundledDisplays();

// A valid protocol; each case below breaks it one way. Line numbers in the expected messages
// count its lines (line 1 is the root element). The first test holds the protocol builder's
// default to exactly this text, so the builder's layout is pinned here, once.
const std::string kValid =
    R"(<depthcue-protocol version="1" name="t">
  <experiment controller="depth-discrimination">
    <parameter name="baseSizeMm" value="40"/>
  </experiment>
  <display file="monitor-2d.xml"/>
  <conditions>
    <factor name="depthMm"><level value="50"/><level value="20"/></factor>
  </conditions>
  <design repetitions="4" order="shuffled"/>
  <exposure durationMs="1000" after="black"/>
  <responses><key response="left" key="Left"/><key response="right" key="Right"/></responses>
  <seed value="42"/>
  <model-observer display="monitor-2d" seed="1">
    <psychometric shape="gauss" mu="20" sigma="5" guess="0.5" lapse="0.01"/>
    <reaction-time distribution="log-normal" medianMs="800" spread="0.3"/>
  </model-observer>
</depthcue-protocol>
)";

std::string replaced(const std::string& from, const std::string& to) {
  std::string text = kValid;
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  text.replace(at, from.size(), to);
  return text;
}

// kValid with `from` replaced by `to`, parsed.
Protocol parsedWith(const std::string& from, const std::string& to) {
  return parseProtocol(replaced(from, to), "p.xml", kDisplays);
}

std::string errorOf(const std::string& xml) {
  return test::messageOf([&] { parseProtocol(xml, "p.xml", kDisplays); });
}

std::string errorWith(const std::string& from, const std::string& to) {
  return errorOf(replaced(from, to));
}

const std::string kDesign = R"(<design repetitions="4" order="shuffled"/>)";
const std::string kStaircase =
    R"(<staircase id="s" parameter="depthMm" start="50" up="1" down="3" stepSizes="8 4" min="1" max="100" maxTrials="40" thresholdReversals="4" condition="depthMm=50"/>)";
const std::string kQuest =
    R"(<quest id="q" parameter="depthMm" startLevel="20" startSdLog10="0.5" gamma="0.5" min="1" max="100" maxTrials="40" condition="depthMm=20"/>)";

std::string sub(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

std::string adaptive(const std::string& tracks) {
  return R"(<adaptive interleave="alternate">)" + tracks + "</adaptive>";
}

} // namespace

TEST_CASE("the protocol builder's default is the pinned valid protocol, line for line") {
  CHECK(test::ProtocolXml{}.text() == kValid);
  CHECK_NOTHROW(parseProtocol(kValid, "p.xml", kDisplays));
}

TEST_CASE("The valid base protocol parses into its values") {
  const Protocol p = parseProtocol(kValid, "p.xml", kDisplays);
  CHECK(p.name() == "t");
  CHECK(p.controller() == "depth-discrimination");
  REQUIRE(p.parameters().size() == 1);
  CHECK(p.parameters()[0].name == "baseSizeMm");
  CHECK(p.parameters()[0].value == "40");
  CHECK(p.parameters()[0].location == "p.xml:3:5");
  CHECK(p.experimentLocation() == "p.xml:2:3");
  CHECK(p.display().kind() == DisplayKind::Monitor2d);
  CHECK(p.displayFile() == (kDisplays / "monitor-2d.xml").lexically_normal());
  CHECK(p.design()->repetitions == 4);
  CHECK(p.design()->blocks == 1); // schema default
  CHECK_FALSE(p.design()->shuffleWithinBlocks);
  CHECK(p.conditions() == std::vector<std::vector<std::string>>{{"50"}, {"20"}});
  CHECK(p.seed() == 42);
  CHECK(p.responses().key("right")->key == "Right");
  const ModelObserverDefinition* m = p.modelObserver(DisplayKind::Monitor2d);
  REQUIRE(m != nullptr);
  CHECK(std::get<ModelPsychometric>(m->answer).sigma == 5);
  CHECK(m->reactionTime.medianMs == 800);
  CHECK(p.modelObserver(DisplayKind::LightField) == nullptr);
  CHECK(p.sha256().size() == 64);
  CHECK(p.displaySha256().size() == 64);
}

TEST_CASE("Protocol rule: the root element and the format version") {
  CHECK(errorOf("<protocol/>") ==
        "p.xml:1:1: root element is <protocol>, expected <depthcue-protocol>");
  CHECK(errorWith(R"(version="1")", R"(version="2")") ==
        "p.xml:1:20: element <depthcue-protocol> attribute 'version': unsupported version 2 (this "
        "build reads version 1)");
  CHECK(errorOf("<depthcue-protocol version=\"1\" name=\"t\">") ==
        "p.xml:1:40: not well-formed XML: Start-end tags mismatch");
}

TEST_CASE("Protocol rule: unknown elements and attributes are rejected") {
  CHECK(errorWith("<seed value=\"42\"/>", "<seed value=\"42\"/><sede/>") ==
        "p.xml:12:21: element <sede>: unknown inside <depthcue-protocol> (known: experiment, "
        "display, conditions, design, adaptive, practice, screens, exposure, responses, seed, "
        "model-observer, image-observer)");
  CHECK(errorWith(R"(<design repetitions="4")", R"(<design repetition="4")") ==
        "p.xml:9:11: element <design> attribute 'repetition': unknown (known: repetitions, order, "
        "blocks, blockBy, shuffleWithinBlocks)");
}

TEST_CASE("Protocol rule: required elements and attributes") {
  CHECK(errorWith("  <seed value=\"42\"/>\n", "") ==
        "p.xml:1:1: element <depthcue-protocol>: child element <seed>: required");
  CHECK(errorWith(R"(<experiment controller="depth-discrimination">)", "<experiment>") ==
        "p.xml:2:3: element <experiment> attribute 'controller': required");
  CHECK(errorWith(kDesign, "") ==
        "p.xml:1:1: element <depthcue-protocol>: needs <design> (fixed trials) or <adaptive> "
        "(staircases, QUEST)");
}

TEST_CASE("Protocol rule: typed values and ranges") {
  CHECK(errorWith(R"(repetitions="4")", R"(repetitions="four")") ==
        "p.xml:9:11: element <design> attribute 'repetitions': 'four' is not a whole number");
  CHECK(errorWith(R"(repetitions="4")", R"(repetitions="0")") ==
        "p.xml:9:11: element <design> attribute 'repetitions': 0 is out of range (must be in [1, "
        "100000])");
  CHECK(errorWith(R"(order="shuffled")", R"(order="random")") ==
        "p.xml:9:27: element <design> attribute 'order': 'random' is not one of: sequential, "
        "shuffled, shuffled-within-blocks, latin-square");
  CHECK(errorWith(R"(durationMs="1000")", R"(durationMs="-1")") ==
        "p.xml:10:13: element <exposure> attribute 'durationMs': -1 is out of range (must be > 0)");
}

TEST_CASE("Protocol rule: parameters are unique and keep their location") {
  CHECK(
      errorWith(
          R"(<parameter name="baseSizeMm" value="40"/>)",
          R"(<parameter name="baseSizeMm" value="40"/><parameter name="baseSizeMm" value="4"/>)") ==
      "p.xml:3:57: element <parameter> attribute 'name': parameter 'baseSizeMm' is given twice "
      "(first at p.xml:3:5)");
  CHECK(errorWith(R"(name="baseSizeMm" value="40")", R"(name="baseSizeMm")") ==
        "p.xml:3:5: element <parameter> attribute 'value': required");
  const Protocol p = parsedWith(R"(value="40")", R"(value="4x")");
  CHECK_THROWS_WITH(p.parameters()[0].number(NumberRange::positive()),
                    "p.xml:3:5: parameter 'baseSizeMm': '4x' is not a number");
  const Protocol q = parsedWith(R"(value="40")", R"(value="1 2")");
  CHECK_THROWS_WITH(
      q.parameters()[0].numbers(NumberRange::any(), 3),
      "p.xml:3:5: parameter 'baseSizeMm': needs 3 numbers separated by spaces, got 2");
  CHECK_THROWS_WITH(q.parameters()[0].flag(),
                    "p.xml:3:5: parameter 'baseSizeMm': '1 2' is not one of: true, false");
  CHECK_THROWS_WITH(q.parameters()[0].choice({"a", "b"}),
                    "p.xml:3:5: parameter 'baseSizeMm': '1 2' is not one of: a, b");
}

TEST_CASE("Protocol rule: the display file exists, is valid and takes only fitting overrides") {
  CHECK(errorWith("monitor-2d.xml", "nowhere.xml") ==
        "p.xml:5:12: element <display> attribute 'file': display file '" +
            (kDisplays / "nowhere.xml").lexically_normal().string() + "' does not exist");
  CHECK(errorWith(R"(<display file="monitor-2d.xml"/>)",
                  R"(<display file="monitor-2d.xml" viewerZMm="900"/>)") ==
        "p.xml:5:34: element <display> attribute 'viewerZMm': applies to light-field displays "
        "only; '" +
            (kDisplays / "monitor-2d.xml").lexically_normal().string() + "' is monitor-2d");
  CHECK(errorWith(R"(<display file="monitor-2d.xml"/>)",
                  R"(<display file="monitor-2d.xml" eyeSeparationMm="60"/>)") ==
        "p.xml:5:34: element <display> attribute 'eyeSeparationMm': applies to stereo-monitor "
        "displays only; '" +
            (kDisplays / "monitor-2d.xml").lexically_normal().string() + "' is monitor-2d");
  const Protocol p =
      parsedWith(R"(<display file="monitor-2d.xml"/>)",
                 R"(<display file="monitor-2d.xml" viewingDistanceMm="700" refreshHz="120"/>)");
  CHECK(p.display().monitor2d()->viewingDistanceMm == 700);
  CHECK(p.display().monitor2d()->refreshHz == 120);
}

TEST_CASE("Protocol rule: factors have unique names and unique levels") {
  CHECK(errorWith(R"(<level value="20"/>)", R"(<level value="50"/>)") ==
        "p.xml:7:54: element <level> attribute 'value': level '50' appears twice in factor "
        "'depthMm'");
  CHECK(errorWith(R"(<level value="50"/><level value="20"/>)", "") ==
        "p.xml:7:5: element <factor>: factor 'depthMm' needs at least one <level>");
  CHECK(errorWith("</factor>\n",
                  "</factor><factor name=\"depthMm\"><level value=\"1\"/></factor>\n") ==
        "p.xml:7:83: element <factor> attribute 'name': factor 'depthMm' is defined twice (first "
        "at p.xml:7:5)");
  CHECK(errorWith(R"(<factor name="depthMm"><level value="50"/><level value="20"/></factor>)",
                  "") == "p.xml:6:3: element <conditions>: needs at least one <factor>");
}

TEST_CASE("Protocol rule: blocks are consistent with the design") {
  CHECK(errorWith(kDesign, R"(<design repetitions="4" order="sequential" blocks="3"/>)") ==
        "p.xml:9:46: element <design> attribute 'blocks': 3 blocks do not divide 4 repetitions");
  CHECK(
      errorWith(kDesign, R"(<design repetitions="4" order="sequential" blockBy="speed"/>)") ==
      "p.xml:9:46: element <design> attribute 'blockBy': 'speed' is not a factor of <conditions>");
  CHECK(errorWith(kDesign, R"(<design repetitions="4" order="shuffled" blockBy="depthMm"/>)") ==
        "p.xml:9:44: element <design> attribute 'blockBy': order 'shuffled' mixes all trials, so "
        "blocks by a factor need order 'sequential', 'shuffled-within-blocks' or 'latin-square'");
  CHECK(errorWith(kDesign,
                  R"(<design repetitions="4" order="sequential" blockBy="depthMm" blocks="2"/>)") ==
        "p.xml:9:64: element <design> attribute 'blocks': give either blocks or blockBy, not both");
  CHECK(errorWith(kDesign, R"(<design repetitions="4" order="latin-square" blocks="2"/>)") ==
        "p.xml:9:48: element <design> attribute 'blocks': latin-square without blockBy makes every "
        "condition a block; blocks must be 1");
  CHECK(errorWith(kDesign,
                  R"(<design repetitions="4" order="sequential" shuffleWithinBlocks="true"/>)") ==
        "p.xml:9:46: element <design> attribute 'shuffleWithinBlocks': applies to order "
        "'latin-square' only");
  CHECK(errorWith(kDesign,
                  R"(<design repetitions="4" order="latin-square" shuffleWithinBlocks="yes"/>)") ==
        "p.xml:9:48: element <design> attribute 'shuffleWithinBlocks': 'yes' is not one of: false, "
        "true");
}

TEST_CASE("Protocol rule: design and adaptive exclude each other") {
  CHECK(errorWith(kDesign, kDesign + adaptive(kStaircase)) ==
        "p.xml:9:45: element <adaptive>: a protocol has either <design> or <adaptive>, not both");
}

TEST_CASE("Protocol rule: staircases are consistent") {
  CHECK_NOTHROW(parsedWith(kDesign, adaptive(kStaircase)));
  const auto bad = [](const std::string& from, const std::string& to) {
    return errorWith(kDesign, adaptive(sub(kStaircase, from, to)));
  };
  CHECK(bad(R"(max="100")", R"(max="1")") ==
        "p.xml:9:125: element <staircase> attribute 'max': 1 is not greater than min 1");
  CHECK(bad(R"(start="50")", R"(start="500")") ==
        "p.xml:9:74: element <staircase> attribute 'start': 500 is out of range (must be in [1, "
        "100])");
  CHECK(bad(R"(stepSizes="8 4")", R"(stepSizes="8 -4")") ==
        "p.xml:9:101: element <staircase> attribute 'stepSizes': '-4' is not a number > 0");
  CHECK(bad(R"(stepSizes="8 4")", R"(stepSizes=" ")") ==
        "p.xml:9:101: element <staircase> attribute 'stepSizes': needs at least one step size");
  CHECK(bad(R"(maxTrials="40")", R"(stopReversals="2" maxTrials="40")") ==
        "p.xml:9:168: element <staircase> attribute 'thresholdReversals': 4 is more than "
        "stopReversals 2");
  CHECK(bad(R"(min="1")", R"(scale="log" min="0")") ==
        "p.xml:9:129: element <staircase> attribute 'min': 0 is out of range (must be > 0)");
}

TEST_CASE("Protocol rule: an adaptive track names one condition exactly") {
  const auto bad = [](const std::string& from, const std::string& to) {
    return errorWith(kDesign, adaptive(sub(kStaircase, from, to)));
  };
  CHECK(bad(R"( condition="depthMm=50")", "") ==
        "p.xml:9:36: element <staircase> attribute 'condition': required when the protocol has "
        "factors (give 'factor=level' for each factor, separated by ',')");
  CHECK(bad(R"(condition="depthMm=50")", R"(condition="depthMm=30")") ==
        "p.xml:9:173: element <staircase> attribute 'condition': factor 'depthMm' has no level "
        "'30'");
  CHECK(bad(R"(condition="depthMm=50")", R"(condition="speed=1")") ==
        "p.xml:9:173: element <staircase> attribute 'condition': unknown factor 'speed'");
  CHECK(bad(R"(condition="depthMm=50")", R"(condition="depthMm")") ==
        "p.xml:9:173: element <staircase> attribute 'condition': 'depthMm' is not factor=level");
  CHECK(bad(R"(condition="depthMm=50")", R"(condition="depthMm=50, depthMm=20")") ==
        "p.xml:9:173: element <staircase> attribute 'condition': factor 'depthMm' is given twice");
  CHECK(errorWith(kDesign, adaptive(kStaircase + kStaircase)) ==
        "p.xml:9:208: element <staircase> attribute 'id': track id 's' is used twice");
  CHECK(errorWith(kDesign, R"(<adaptive interleave="alternate"/>)") ==
        "p.xml:9:3: element <adaptive>: needs at least one <staircase> or <quest>");
}

TEST_CASE("Protocol rule: QUEST settings are consistent") {
  CHECK_NOTHROW(parsedWith(kDesign, adaptive(kQuest)));
  const auto bad = [](const std::string& from, const std::string& to) {
    return errorWith(kDesign, adaptive(sub(kQuest, from, to)));
  };
  CHECK(bad(R"(gamma="0.5")", R"(gamma="0.5" pThreshold="0.4")") ==
        "p.xml:9:117: element <quest> attribute 'pThreshold': 0.4 must lie between the guess rate "
        "gamma 0.5 and 1 - delta·(1 - gamma) = 0.995");
  CHECK(bad(R"(gamma="0.5")", R"(gamma="0.5" placement="quantile")") ==
        "p.xml:9:36: element <quest> attribute 'quantile': required");
  CHECK(bad(R"(gamma="0.5")", R"(gamma="0.5" quantile="0.5")") ==
        "p.xml:9:117: element <quest> attribute 'quantile': applies to placement 'quantile' only");
  CHECK(bad(R"(gamma="0.5")", R"(gamma="0.5" grainLog10="0.00001")") ==
        "p.xml:9:117: element <quest> attribute 'grainLog10': 1e-05 gives more than 100000 grid "
        "points over rangeLog10 5");
  CHECK(bad(R"(max="100")", R"(max="0.5")") ==
        "p.xml:9:125: element <quest> attribute 'max': 0.5 is not greater than min 1");
}

TEST_CASE("Protocol rule: practice levels belong to adaptive protocols") {
  CHECK(errorWith(kDesign, kDesign + R"(<practice trials="2" level="50"/>)") ==
        "p.xml:9:66: element <practice> attribute 'level': applies to <adaptive> protocols only "
        "(practice of a <design> uses its conditions)");
  CHECK(errorWith(kDesign, adaptive(kStaircase) + R"(<practice trials="2"/>)") ==
        "p.xml:9:208: element <practice> attribute 'level': required with <adaptive> (the level "
        "practice trials show)");
}

TEST_CASE("Protocol rule: screens and breaks") {
  CHECK(errorWith(kDesign, kDesign + R"(<screens><break text="rest"/></screens>)") ==
        "p.xml:9:54: element <break>: asks for no breaks: give everyTrials and/or "
        "betweenBlocks=\"true\"");
  CHECK(errorWith(kDesign, kDesign + R"(<screens><break everyTrials="3"/></screens>)") ==
        "p.xml:9:54: element <break> attribute 'text': required");
  CHECK(errorWith(kDesign, kDesign + R"(<screens><after-practice text="go"/></screens>)") ==
        "p.xml:9:54: element <after-practice>: the protocol has no <practice>");
  CHECK(errorWith(kDesign, kDesign + R"(<screens><end text=""/></screens>)") ==
        "p.xml:9:59: element <end> attribute 'text': must not be empty");
}

TEST_CASE("Protocol rule: the exposure lasts at least one frame") {
  CHECK(errorWith(R"(durationMs="1000")", R"(durationMs="8")") ==
        "p.xml:10:13: element <exposure> attribute 'durationMs': 8 ms is less than half a frame "
        "at 60 Hz (16.67 ms per frame)");
  CHECK(errorWith(R"(after="black")", R"(after="white")") ==
        "p.xml:10:31: element <exposure> attribute 'after': 'white' is not one of: black, hold");
}

TEST_CASE("Protocol rule: responses map unique names to unique keys") {
  CHECK(errorWith(R"(key="Right")", R"(key="Left")") ==
        "p.xml:11:69: element <key> attribute 'key': key 'Left' is used for both 'left' and "
        "'right'");
  CHECK(errorWith(R"(response="right")", R"(response="left")") ==
        "p.xml:11:52: element <key> attribute 'response': response 'left' is mapped twice");
  CHECK(errorWith("</responses>", R"(<number name="n" min="0" max="9"/></responses>)") ==
        "p.xml:11:82: element <number>: a protocol takes key responses or one number response, not "
        "both");
  CHECK(errorWith(R"(<key response="left" key="Left"/><key response="right" key="Right"/>)",
                  R"(<number name="n" min="5" max="1"/>)") ==
        "p.xml:11:39: element <number> attribute 'max': 1 is less than min 5");
  CHECK(errorWith(R"(<key response="left" key="Left"/><key response="right" key="Right"/>)", "") ==
        "p.xml:11:3: element <responses>: needs at least one <key> or a <number>");
}

TEST_CASE("Protocol rule: the seed is a 64-bit unsigned whole number") {
  CHECK(errorWith(R"(<seed value="42"/>)", R"(<seed value="-1"/>)") ==
        "p.xml:12:9: element <seed> attribute 'value': '-1' is not a whole number in [0, "
        "18446744073709551615]");
  CHECK(
      errorWith(R"(<seed value="42"/>)", R"(<seed value="18446744073709551616"/>)") ==
      "p.xml:12:9: element <seed> attribute 'value': '18446744073709551616' is not a whole number "
      "in [0, 18446744073709551615]");
  const Protocol p = parsedWith(R"(<seed value="42"/>)", R"(<seed value="18446744073709551615"/>)");
  CHECK(p.seed() == 18446744073709551615ULL);
}

TEST_CASE("Protocol rule: model observers are complete, consistent and one per display kind") {
  CHECK(errorWith(R"(lapse="0.01")", R"(lapse="0.6")") ==
        "p.xml:14:63: element <psychometric> attribute 'lapse': guess 0.5 + lapse 0.6 must be < 1");
  CHECK(errorWith(R"(shape="gauss" mu="20")", R"(shape="weibull" mu="0")") ==
        "p.xml:14:35: element <psychometric> attribute 'mu': 0 is out of range (must be > 0)");
  CHECK(errorWith("    <reaction-time", "    <accuracy pCorrect=\"0.5\"/>\n    <reaction-time") ==
        "p.xml:15:5: element <accuracy>: give either <psychometric> or <accuracy>, not both");
  CHECK(errorWith(R"(<psychometric shape="gauss" mu="20" sigma="5" guess="0.5" lapse="0.01"/>)",
                  "") ==
        "p.xml:13:3: element <model-observer>: needs <psychometric> or <accuracy>");
  CHECK(errorWith(R"(distribution="log-normal")", R"(distribution="gamma")") ==
        "p.xml:15:20: element <reaction-time> attribute 'distribution': 'gamma' is not one of: "
        "log-normal");
  CHECK(errorWith("</depthcue-protocol>",
                  "<model-observer display=\"monitor-2d\" seed=\"2\"><accuracy "
                  "pCorrect=\"1\"/><reaction-time distribution=\"log-normal\" medianMs=\"1\" "
                  "spread=\"0\"/></model-observer></depthcue-protocol>") ==
        "p.xml:17:17: element <model-observer> attribute 'display': a model observer for "
        "monitor-2d is already defined at p.xml:13:3");
}

TEST_CASE("Protocol rule: the exposure is checked again on a display given instead") {
  // 20 ms is one frame at 60 Hz, but a quarter of a frame on the light field, whose 3D frame
  // rate is its 75 Hz framelet rate over 6 framelets: 12.5 Hz.
  const Protocol p = parsedWith(R"(durationMs="1000")", R"(durationMs="20")");
  const DisplayDescription lightField = loadDisplay(kDisplays / "holovizio-96.xml");
  CHECK_THROWS_WITH(p.withDisplay(lightField, "00"),
                    "p.xml:10:13: element <exposure> attribute 'durationMs': 20 ms is less than "
                    "half a frame at 12.5 Hz (80.00 ms per frame)");
  // The same display it was read on is fine.
  CHECK(p.withDisplay(loadDisplay(kDisplays / "monitor-2d.xml"), "00").exposure().durationMs == 20);
}

TEST_CASE("Protocol rule: a practice level needs all tracks to drive one parameter") {
  const std::string other =
      sub(kStaircase, R"(id="s" parameter="depthMm")", R"(id="t" parameter="baseSizeMm")");
  const std::string practice = R"(<practice trials="2" level="30"/>)";
  CHECK_NOTHROW(parsedWith(
      kDesign, adaptive(kStaircase + sub(kStaircase, R"(id="s")", R"(id="u")")) + practice));
  // Line 9 is "  " followed by the replacement; the column is that of level="30".
  const std::string line9 = "  " + adaptive(kStaircase + other) + practice;
  const std::size_t column = line9.find(R"(level="30")") + 1;
  CHECK(errorWith(kDesign, adaptive(kStaircase + other) + practice) ==
        "p.xml:9:" + std::to_string(column) +
            ": element <practice> attribute 'level': one level for tracks that drive different "
            "parameters ('s': 'depthMm', 't': 'baseSizeMm')");
}

TEST_CASE("Protocol rule: response and continue keys are Qt key names, Escape excepted") {
  CHECK(errorWith(R"(key="Right")", R"(key="Rigth")") ==
        "p.xml:11:69: element <key> attribute 'key': 'Rigth' is not a key name (known: letters "
        "A-Z, digits 0-9, F1-F24, Left, Right, Up, Down, Space, Return, Enter, Tab, Backspace, "
        "Home, End, PgUp, PgDown, Ins, Del, , . / ; ' [ ] - = \\ ` * +)");
  CHECK(errorWith(R"(key="Right")", R"(key="Escape")") ==
        "p.xml:11:69: element <key> attribute 'key': Escape pauses the session and cannot be a "
        "response");
  CHECK_THAT(
      errorWith(kDesign, kDesign + R"(<screens continueKey="Spacebar"/>)"),
      Catch::StartsWith("p.xml:9:54: element <screens> attribute 'continueKey': 'Spacebar' is "
                        "not a key name"));
  // Names match without regard to case and are kept in Qt's spelling.
  const Protocol p = parsedWith(R"(key="Right")", R"(key="right")");
  CHECK(p.responses().keys[1].key == "Right");
  CHECK(p.screens().continueKey == "Space");
  const Protocol q = parsedWith(kDesign, kDesign + R"(<screens continueKey="return"/>)");
  CHECK(q.screens().continueKey == "Return");
}

namespace {

// <factor name=".."> with `count` levels 1, 2, ... on one line.
std::string factorOf(const std::string& name, int count) {
  std::string xml = fmt::format("<factor name=\"{}\">", name);
  for (int v = 1; v <= count; ++v) {
    xml += fmt::format("<level value=\"{}\"/>", v);
  }
  xml += "</factor>";
  return xml;
}

const std::string kFactor =
    R"(<factor name="depthMm"><level value="50"/><level value="20"/></factor>)";

} // namespace

TEST_CASE("a plan's size is bounded where the protocol asks for it, without wrapping") {
  // 3 factors of 256 levels: 16.7 million conditions; validate grew past 16 GB before.
  CHECK(errorWith(kFactor, factorOf("a", 256) + "\n    " + factorOf("b", 256) + "\n    " +
                               factorOf("c", 256)) ==
        "p.xml:8:5: element <factor>: with factor 'b' (256 levels) the protocol has 65536 "
        "conditions, more than the 10000 a protocol may have");
  // 2^9 x 2^9 x ... x 2^10 is 2^64, which wrapped to 0 conditions (a division by zero
  // followed); refused at the second factor.
  std::string wrapping;
  for (int f = 0; f < 7; ++f) {
    wrapping += f > 0 ? "\n    " : "";
    wrapping += factorOf(fmt::format("f{}", f), f < 6 ? 512 : 1024);
  }
  CHECK(errorWith(kFactor, wrapping) ==
        "p.xml:8:5: element <factor>: with factor 'f1' (512 levels) the protocol has 262144 "
        "conditions, more than the 10000 a protocol may have");
  CHECK_NOTHROW(parsedWith(kFactor, factorOf("a", 100) + factorOf("b", 100))); // 10 000 exactly

  // Trials: conditions x repetitions, the tracks' maxTrials, then the practice.
  CHECK(errorWith(kFactor + "\n  </conditions>\n  " + kDesign,
                  factorOf("a", 100) + factorOf("b", 100) +
                      "\n  </conditions>\n  <design repetitions=\"11\" order=\"shuffled\"/>") ==
        "p.xml:9:11: element <design> attribute 'repetitions': 10000 conditions x 11 repetitions "
        "are 110000 trials, more than the 100000 a session may have");
  CHECK_NOTHROW(parsedWith(kFactor + "\n  </conditions>\n  " + kDesign,
                           factorOf("a", 100) + factorOf("b", 100) +
                               "\n  </conditions>\n  <design repetitions=\"10\" "
                               "order=\"shuffled\"/>"));
  const std::string big = sub(kStaircase, R"(maxTrials="40")", R"(maxTrials="60000")");
  CHECK(errorWith(kDesign, adaptive(big + sub(big, R"(id="s")", R"(id="t")"))) ==
        "p.xml:9:3: element <adaptive>: with track 't' the tracks' maxTrials add up to 120000 "
        "trials, more than the 100000 a session may have");
  const std::string full = sub(kStaircase, R"(maxTrials="40")", R"(maxTrials="100000")");
  CHECK_NOTHROW(parsedWith(kDesign, adaptive(full)));
  CHECK(errorWith(kDesign, adaptive(full) + "\n  <practice trials=\"1\" level=\"50\"/>") ==
        "p.xml:10:13: element <practice> attribute 'trials': 1 practice trials make the session "
        "100001 trials, more than the 100000 a session may have");
}

TEST_CASE("Protocol rule: the image observer's parameters") {
  const std::string end = "</depthcue-protocol>";
  SECTION("without the element: the defaults and the protocol's seed") {
    const ImageObserverDefinition m = parseProtocol(kValid, "p.xml", kDisplays).imageObserver();
    CHECK(m.seed == 42);
    CHECK(m.disparityNoiseArcsec == 30.0);
    CHECK(m.speedWeberFraction == 0.07);
    CHECK(m.eyeSeparationMm == 65.0);
    CHECK(m.headSpeedMmPerS == 0.0);
    CHECK(m.location.empty());
  }
  SECTION("every attribute read") {
    const ImageObserverDefinition m =
        parsedWith(end,
                   R"(<image-observer seed="7" disparityNoiseArcsec="20" )"
                   R"(speedWeberFraction="0.1" eyeSeparationMm="60" headSpeedMmPerS="-150"/>)" +
                       end)
            .imageObserver();
    CHECK(m.seed == 7);
    CHECK(m.disparityNoiseArcsec == 20.0);
    CHECK(m.speedWeberFraction == 0.1);
    CHECK(m.eyeSeparationMm == 60.0);
    CHECK(m.headSpeedMmPerS == -150.0);
    CHECK(m.location == "p.xml:17:1");
  }
  SECTION("bad values are located") {
    CHECK(errorWith(end, R"(<image-observer seed="7" disparityNoiseArcsec="-1"/>)" + end) ==
          "p.xml:17:26: element <image-observer> attribute 'disparityNoiseArcsec': -1 is out of "
          "range (must be >= 0)");
    CHECK(errorWith(end, R"(<image-observer seed="7" eyeSeparationMm="0"/>)" + end) ==
          "p.xml:17:26: element <image-observer> attribute 'eyeSeparationMm': 0 is out of range "
          "(must be > 0)");
    CHECK(errorWith(end, R"(<image-observer seed="7" noise="3"/>)" + end) ==
          "p.xml:17:26: element <image-observer> attribute 'noise': unknown (known: seed, "
          "disparityNoiseArcsec, speedWeberFraction, eyeSeparationMm, headSpeedMmPerS)");
    CHECK(errorWith(end, R"(<image-observer/>)" + end) ==
          "p.xml:17:1: element <image-observer> attribute 'seed': required");
  }
}

#include "depthcue/protocols/display_description.hpp"
#include "message_of.hpp"
#include "temp_files.hpp"
#include "xml_reader.hpp" // private to protocols: LineIndex

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

using namespace depthcue;
using namespace depthcue::protocols;

namespace {

const std::filesystem::path kDisplays =
    std::filesystem::path(DEPTHCUE_SOURCE_DIR) / "protocols" / "displays";

// A valid two-projector light field file; tests break it one way at a time. Columns quoted in
// the tests are counted on these lines (line 1 is the root).
const std::string kLightField =
    R"(<depthcue-display version="1" kind="light-field" name="test">
  <screen widthMm="500" heightMm="400"/>
  <optics angularSpreadDeg="0.8" fieldOfViewDeg="50" pointSizeMm="1.25"/>
  <viewer yMm="0" zMm="1000"/>
  <framelets widthPx="1280" heightPx="1024" columns="4" rows="4" viewWidthPx="320" viewHeightPx="240" refreshHz="75"/>
  <projectors>
    <projector id="0" xMm="-10" yMm="0" zMm="-500" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="1" xMm="10" yMm="0" zMm="-500" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
  </projectors>
</depthcue-display>
)";

const std::string kStereo =
    R"(<depthcue-display version="1" kind="stereo-monitor" name="stereo">
  <screen widthMm="500" heightMm="300" widthPx="1920" heightPx="1080" refreshHz="60"/>
  <viewing distanceMm="600" projection="perspective"/>
  <stereo eyeSeparationMm="60" output="side-by-side"/>
</depthcue-display>
)";

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

// The message parseDisplay() throws for `xml`, read as t.xml.
std::string errorFor(const std::string& xml) {
  return test::messageOf<XmlError>([&] { parseDisplay(xml, "t.xml", "."); });
}

} // namespace

TEST_CASE("the valid light field test file parses into the values it states") {
  const DisplayDescription d = parseDisplay(kLightField, "t.xml", ".");
  REQUIRE(d.kind() == DisplayKind::LightField);
  const LightFieldDisplay& lf = std::get<LightFieldDisplay>(d.model());
  CHECK(d.name() == "test");
  CHECK(lf.screenWidthMm == 500.0);
  CHECK(lf.angularSpreadRad == Approx(0.8 * std::numbers::pi / 180.0));
  CHECK(lf.fieldOfViewRad == Approx(50.0 * std::numbers::pi / 180.0));
  CHECK(lf.viewer.zMm == 1000.0);
  REQUIRE(lf.projectors.size() == 2);
  CHECK(lf.projectors[1].emitterMm.x == 10.0);
  CHECK(lf.projectors[1].emitterMm.z == -500.0);
  CHECK(lf.projectors[0].screenRectMm.topMm == 200.0);
  CHECK(lf.framelets.headerHeightPx() == 1024 - 4 * 240);
  CHECK(lf.frameletCount() == 1);
  CHECK_FALSE(lf.projectors[0].correctionTable.has_value());
}

TEST_CASE("a missing required attribute is reported at its element") {
  CHECK(errorFor(replaced(kLightField, R"(id="0" xMm="-10" )", R"(id="0" )")) ==
        "t.xml:7:5: element <projector> attribute 'xMm': required");
  CHECK(errorFor(replaced(kLightField, R"( name="test")", "")) ==
        "t.xml:1:1: element <depthcue-display> attribute 'name': required");
}

TEST_CASE("a value of the wrong type is reported at its attribute") {
  // Line 7: 4 spaces, "<projector" (cols 5-14), ' id="0"' (15-21), ' xMm="-10"' (22-31),
  // ' yMm="0"' (32-39), then a space and zMm at column 41.
  CHECK(
      errorFor(replaced(
          kLightField,
          R"(zMm="-500" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="1")",
          R"(zMm="far" leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
    <projector id="1")")) ==
      "t.xml:7:41: element <projector> attribute 'zMm': 'far' is not a number");
  CHECK(errorFor(replaced(kLightField, R"(columns="4")", R"(columns="4.5")")) ==
        "t.xml:5:45: element <framelets> attribute 'columns': '4.5' is not a whole number");
  CHECK(errorFor(replaced(kLightField, R"(heightMm="400")", R"(heightMm=" 400")")) ==
        "t.xml:2:25: element <screen> attribute 'heightMm': ' 400' is not a number");
}

TEST_CASE("a value out of range names the allowed range") {
  CHECK(errorFor(replaced(kLightField, R"(id="0" xMm="-10" yMm="0" zMm="-500")",
                          R"(id="0" xMm="-10" yMm="0" zMm="500")")) ==
        "t.xml:7:41: element <projector> attribute 'zMm': 500 is out of range (must be < 0)");
  CHECK(errorFor(replaced(kLightField, R"(angularSpreadDeg="0.8")", R"(angularSpreadDeg="90")")) ==
        "t.xml:3:11: element <optics> attribute 'angularSpreadDeg': 90 is out of range (must be "
        "in (0, 90))");
  CHECK(errorFor(replaced(kLightField, R"(widthMm="500")", R"(widthMm="-5")")) ==
        "t.xml:2:11: element <screen> attribute 'widthMm': -5 is out of range (must be > 0)");
  CHECK(errorFor(replaced(kLightField, R"(viewWidthPx="320")", R"(viewWidthPx="0")")) ==
        "t.xml:5:66: element <framelets> attribute 'viewWidthPx': 0 is out of range (must be in "
        "[1, 65536])");
}

TEST_CASE("unknown attributes and elements are rejected with the known names") {
  // Line 4: "  <viewer" (cols 1-9), ' yMm="0"' (10-17), ' zMm="1000"' (18-28), space, col 30.
  CHECK(errorFor(replaced(kLightField, R"(zMm="1000"/>)", R"(zMm="1000" xMm="3"/>)")) ==
        "t.xml:4:30: element <viewer> attribute 'xMm': unknown (known: yMm, zMm)");
  CHECK(errorFor(replaced(kLightField, "  <viewer", "  <lens/>\n  <viewer")) ==
        "t.xml:4:3: element <lens>: unknown inside <depthcue-display> (known: screen, optics, "
        "viewer, framelets, projectors, outputs)");
  CHECK(errorFor(replaced(kLightField, R"(<screen widthMm="500" heightMm="400"/>)",
                          R"(<screen widthMm="500" heightMm="400">big</screen>)")) ==
        "t.xml:2:40: element <screen>: unexpected text content");
  // A light field screen has no pixels: the allowed attributes depend on the kind.
  CHECK(errorFor(
            replaced(kLightField, R"(heightMm="400"/>)", R"(heightMm="400" widthPx="1920"/>)")) ==
        "t.xml:2:40: element <screen> attribute 'widthPx': unknown (known: widthMm, heightMm)");
}

TEST_CASE("missing and repeated child elements are reported") {
  CHECK(errorFor(replaced(kLightField, "  <viewer yMm=\"0\" zMm=\"1000\"/>\n", "")) ==
        "t.xml:1:1: element <depthcue-display>: child element <viewer>: required");
  CHECK(
      errorFor(replaced(kLightField, "  <viewer", "  <viewer yMm=\"0\" zMm=\"9\"/>\n  <viewer")) ==
      "t.xml:5:3: element <viewer>: appears more than once inside <depthcue-display>");
  CHECK(errorFor(replaced(kLightField, R"(<projector id="1")", R"(<projector id="2")")) ==
        "t.xml:8:16: element <projector> attribute 'id': 2 is out of order (expected 1: "
        "projectors are numbered from 0 in document order)");
}

TEST_CASE("an unsupported version, a wrong root and a bad kind are rejected") {
  CHECK(errorFor(replaced(kLightField, R"(version="1")", R"(version="2")")) ==
        "t.xml:1:19: element <depthcue-display> attribute 'version': unsupported version 2 (this "
        "build reads version 1)");
  CHECK(errorFor(replaced(kLightField, R"( version="1")", "")) ==
        "t.xml:1:1: element <depthcue-display> attribute 'version': required");
  CHECK(errorFor("<display version=\"1\"/>\n") ==
        "t.xml:1:1: root element is <display>, expected <depthcue-display>");
  CHECK(errorFor(replaced(kLightField, R"(kind="light-field")", R"(kind="hologram")")) ==
        "t.xml:1:31: element <depthcue-display> attribute 'kind': 'hologram' is not one of: "
        "light-field, monitor-2d, stereo-monitor");
}

TEST_CASE("text that is not well-formed XML is reported with line and column") {
  // The end tag on line 10 does not match: pugixml stops at its name (column 3).
  CHECK(errorFor(replaced(kLightField, "</depthcue-display>", "</depthcue-displa>")) ==
        "t.xml:10:3: not well-formed XML: Start-end tags mismatch");
  CHECK(errorFor("") == "t.xml:1:1: not well-formed XML: No document element found");
}

TEST_CASE("inconsistent projector and framelet values are rejected") {
  CHECK(
      errorFor(replaced(
          kLightField,
          R"(leftMm="-250" rightMm="250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
  </projectors>)",
          R"(leftMm="-250" rightMm="-250" bottomMm="-200" topMm="200" widthPx="320" heightPx="240"/>
  </projectors>)")) ==
      "t.xml:8:65: element <projector> attribute 'rightMm': -250 is not greater than leftMm "
      "-250");
  CHECK(errorFor(replaced(kLightField, R"(widthPx="320" heightPx="240"/>
  </projectors>)",
                          R"(widthPx="321" heightPx="240"/>
  </projectors>)")) ==
        "t.xml:8:107: element <projector> attribute 'widthPx': 321 does not match the framelet "
        "view width 320");
  CHECK(errorFor(replaced(kLightField, R"(rows="4")", R"(rows="5")")) ==
        "t.xml:5:57: element <framelets> attribute 'rows': 5 views of 240 px need 1200 px, "
        "leaving no header rows in heightPx 1024");
  CHECK(errorFor(replaced(kLightField, R"(columns="4")", R"(columns="5")")) ==
        "t.xml:5:45: element <framelets> attribute 'columns': 5 views of 320 px need 1600 px, "
        "more than widthPx 1280");
  const std::string noProjectors =
      kLightField.substr(0, kLightField.find("    <projector id=\"0\"")) + "  </projectors>\n" +
      "</depthcue-display>\n";
  CHECK(errorFor(noProjectors) ==
        "t.xml:6:3: element <projectors>: needs at least one <projector>");
}

TEST_CASE("a correction table is resolved against the display file's folder and must exist") {
  const std::string withTable = replaced(kLightField, R"(heightPx="240"/>
  </projectors>)",
                                         R"(heightPx="240" correction="lut-1.png"/>
  </projectors>)");
  CHECK(errorFor(withTable) == "t.xml:8:136: element <projector> attribute 'correction': "
                               "'./lut-1.png' is not a readable file");
  const test::TempDir dir("display");
  dir.write("lut-1.png", "table");
  const DisplayDescription d = loadDisplay(dir.write("lf.xml", withTable));
  REQUIRE(std::get<LightFieldDisplay>(d.model()).projectors[1].correctionTable.has_value());
  CHECK(std::get<LightFieldDisplay>(d.model()).projectors[1].correctionTable == dir / "lut-1.png");
}

TEST_CASE("an unreadable display file is an IoError naming the file") {
  CHECK(test::messageOf<IoError>([] { loadDisplay("/nonexistent/display.xml"); }) ==
        "/nonexistent/display.xml: cannot open: No such file or directory");
}

TEST_CASE("a stereo monitor's eye separation is optional with the documented 63 mm default") {
  const DisplayDescription given = parseDisplay(kStereo, "s.xml", ".");
  REQUIRE(given.stereoMonitor() != nullptr);
  CHECK(std::get<StereoMonitorDisplay>(given.model()).eyeSeparationMm == 60.0);
  CHECK(std::get<StereoMonitorDisplay>(given.model()).output == StereoOutput::SideBySide);
  CHECK(std::get<StereoMonitorDisplay>(given.model()).monitor.widthPx == 1920);
  const DisplayDescription defaulted =
      parseDisplay(replaced(kStereo, R"(eyeSeparationMm="60" )", ""), "s.xml", ".");
  CHECK(std::get<StereoMonitorDisplay>(defaulted.model()).eyeSeparationMm == 63.0);
}

TEST_CASE("stereo and monitor files reject what their kind does not allow") {
  CHECK(errorFor(replaced(kStereo, R"(output="side-by-side")", R"(output="interlaced")")) ==
        "t.xml:4:32: element <stereo> attribute 'output': 'interlaced' is not one of: "
        "anaglyph-red-cyan, side-by-side, top-bottom, row-interleaved, quad-buffered");
  CHECK(
      errorFor(replaced(kStereo, R"(projection="perspective")", R"(projection="orthographic")")) ==
      "t.xml:3:29: element <viewing> attribute 'projection': orthographic gives both eyes the "
      "same image; a stereo monitor needs perspective");
  CHECK(errorFor(replaced(kStereo, R"(widthPx="1920" )", "")) ==
        "t.xml:2:3: element <screen> attribute 'widthPx': required");
  const std::string monitor = replaced(
      replaced(kStereo, "  <stereo eyeSeparationMm=\"60\" output=\"side-by-side\"/>\n", ""),
      "stereo-monitor", "monitor-2d");
  CHECK_NOTHROW(parseDisplay(monitor, "t.xml", "."));
  CHECK(errorFor(replaced(monitor, "</depthcue-display>",
                          "<stereo output=\"top-bottom\"/>\n</depthcue-display>")) ==
        "t.xml:4:1: element <stereo>: unknown inside <depthcue-display> (known: screen, viewing)");
}

TEST_CASE("line and column positions count lines from 1 and characters, not bytes") {
  const LineIndex index("ab\nc\u00e9d\n");
  CHECK(index.position(0).line == 1);
  CHECK(index.position(0).column == 1);
  CHECK(index.position(3).line == 2);
  CHECK(index.position(3).column == 1);
  // 'é' is two bytes; the 'd' after it is the third character of line 2.
  CHECK(index.position(6).line == 2);
  CHECK(index.position(6).column == 3);
}

TEST_CASE("the bundled display files load") {
  const DisplayDescription holovizio = loadDisplay(kDisplays / "holovizio-96.xml");
  REQUIRE(holovizio.lightField() != nullptr);
  const LightFieldDisplay& lf = std::get<LightFieldDisplay>(holovizio.model());
  CHECK(lf.projectors.size() == 96);
  CHECK(lf.screenWidthMm == 500.0);
  CHECK(lf.screenHeightMm == 400.0);
  CHECK(lf.angularSpreadRad == Approx(0.8 * std::numbers::pi / 180.0));
  CHECK(lf.fieldOfViewRad == Approx(50.0 * std::numbers::pi / 180.0));
  CHECK(lf.pointSizeMm == 1.25);
  CHECK(lf.frameletCount() == 6);
  CHECK(lf.framelets.viewsPerFramelet() == 16);
  CHECK(lf.framelets.refreshHz == 75.0);
  for (const LightFieldProjector& p : lf.projectors) {
    CHECK(p.widthPx == 320);
    CHECK(p.heightPx == 240);
  }

  const DisplayDescription monitor = loadDisplay(kDisplays / "monitor-2d.xml");
  REQUIRE(monitor.monitor2d() != nullptr);
  CHECK(std::get<MonitorDisplay>(monitor.model()).widthPx == 1920);
  CHECK(std::get<MonitorDisplay>(monitor.model()).viewingDistanceMm == 600.0);
  CHECK(std::get<MonitorDisplay>(monitor.model()).projection == MonitorProjection::Perspective);
  const DisplayDescription ortho = loadDisplay(kDisplays / "monitor-2d-orthographic.xml");
  CHECK(std::get<MonitorDisplay>(ortho.model()).projection == MonitorProjection::Orthographic);
  const DisplayDescription stereo = loadDisplay(kDisplays / "stereo-monitor.xml");
  REQUIRE(stereo.stereoMonitor() != nullptr);
  CHECK(std::get<StereoMonitorDisplay>(stereo.model()).eyeSeparationMm == 63.0);
  CHECK(std::get<StereoMonitorDisplay>(stereo.model()).output == StereoOutput::AnaglyphRedCyan);
}

TEST_CASE("the bundled HoloVizio layout follows the derivation in its comment") {
  const LightFieldDisplay lf =
      std::get<LightFieldDisplay>(loadDisplay(kDisplays / "holovizio-96.xml").model());
  const double deg = std::numbers::pi / 180.0;
  const double phi = 0.8 * deg;
  const double halfFov = 25.0 * deg;
  // Steps 3 and 4: a row at d = 3000 mm, half-span 250 + 3000 tan 25 deg = 250 + 1398.92297 =
  // 1648.92297 mm (tan 25 deg = 0.46630766), 96 emitters evenly spaced.
  const double halfSpan = 250.0 + 3000.0 * 0.46630765815499858;
  REQUIRE(lf.projectors.size() == 96);
  for (std::size_t i = 0; i < lf.projectors.size(); ++i) {
    const glm::dvec3 e = lf.projectors[i].emitterMm;
    CHECK(e.z == -3000.0);
    CHECK(e.y == 0.0);
    CHECK(e.x == Approx(-halfSpan + static_cast<double>(i) * 2.0 * halfSpan / 95.0).margin(1e-4));
    // Step 6: every image covers the whole screen.
    CHECK(lf.projectors[i].screenRectMm.leftMm == -250.0);
    CHECK(lf.projectors[i].screenRectMm.rightMm == 250.0);
    CHECK(lf.projectors[i].screenRectMm.bottomMm == -200.0);
    CHECK(lf.projectors[i].screenRectMm.topMm == 200.0);
  }
  // Exit angle alpha = atan((S_x - E_x) / (-E_z)) of each projector's ray through S_x.
  const auto exitAngles = [&](double sx) {
    std::vector<double> alpha;
    for (const LightFieldProjector& p : lf.projectors) {
      alpha.push_back(std::atan((sx - p.emitterMm.x) / (-p.emitterMm.z)));
    }
    std::sort(alpha.begin(), alpha.end());
    return alpha;
  };
  for (double sx : {-250.0, 0.0, 250.0}) {
    INFO("screen point S_x = " << sx << " mm");
    const std::vector<double> alpha = exitAngles(sx);
    // Steps 1 and 4: the exit angles reach the whole field of view, +-25 deg (the half-span
    // 1648.92297 mm is rounded up to 1648.9230 mm, so the edge is reached, not missed).
    CHECK(alpha.front() <= -halfFov);
    CHECK(alpha.back() >= halfFov);
    // Step 5: neighbouring exit angles are at most 2 atan(34.7142 / 2 / 3000) = 0.66298 deg
    // apart, below PHI = 0.8 deg.
    double largest = 0.0;
    for (std::size_t k = 1; k < alpha.size(); ++k) {
      largest = std::max(largest, alpha[k] - alpha[k - 1]);
    }
    CHECK(largest < phi);
    CHECK(largest == Approx(2.0 * std::atan(34.7142 / 2.0 / 3000.0)).epsilon(1e-4));
  }
  // Step 4's ranges: from the left edge atan(-1898.923 / 3000) = -32.3328 deg to
  // atan(1398.923 / 3000) = 25.0000 deg; from the centre +-atan(1648.923 / 3000) = 28.7950 deg.
  CHECK(exitAngles(-250.0).front() / deg == Approx(-32.3328).margin(1e-4));
  CHECK(exitAngles(-250.0).back() / deg == Approx(25.0).margin(1e-4));
  CHECK(exitAngles(0.0).back() / deg == Approx(28.7950).margin(1e-4));
}

namespace {

// The two-projector file with one view per framelet (two framelets) and `outputs` added.
std::string withOutputs(const std::string& outputs) {
  return replaced(replaced(kLightField, R"(columns="4" rows="4")", R"(columns="1" rows="1")"),
                  "</projectors>\n", "</projectors>\n  " + outputs + "\n");
}

} // namespace

TEST_CASE("a light field's outputs name the framelets each carries, every framelet once") {
  const DisplayDescription none = parseDisplay(kLightField, "t.xml", ".");
  CHECK(none.lightField()->outputs.empty());
  const DisplayDescription two = parseDisplay(
      withOutputs(
          R"(<outputs><output framelets="1" screen="DP-2"/><output framelets=" 0 "/></outputs>)"),
      "t.xml", ".");
  const auto& outputs = two.lightField()->outputs;
  REQUIRE(outputs.size() == 2);
  CHECK(outputs[0].framelets == std::vector<int>{1});
  CHECK(outputs[0].screen == "DP-2");
  CHECK(outputs[1].framelets == std::vector<int>{0});
  CHECK(outputs[1].screen.empty());

  // As shown: without <outputs>, one output carries every framelet in order; a 3D frame
  // takes as many refreshes as the longest output's list.
  const DisplayDescription oneViewEach = parseDisplay(withOutputs(""), "t.xml", ".");
  const auto shownNone = oneViewEach.lightField()->routedOutputs();
  REQUIRE(shownNone.size() == 1);
  CHECK(shownNone[0].framelets == std::vector<int>{0, 1});
  CHECK(oneViewEach.lightField()->refreshesPerFrame() == 2);
  CHECK(none.lightField()->refreshesPerFrame() == 1); // both views in one framelet
  CHECK(two.lightField()->routedOutputs().size() == 2);
  CHECK(two.lightField()->refreshesPerFrame() == 1);

  CHECK(errorFor(withOutputs(R"(<outputs><output framelets="0 2"/></outputs>)")) ==
        "t.xml:10:20: element <output> attribute 'framelets': '2' is not a framelet index (0 to "
        "1)");
  CHECK(errorFor(withOutputs(
            R"(<outputs><output framelets="0"/><output framelets="0 1"/></outputs>)")) ==
        "t.xml:10:43: element <output> attribute 'framelets': framelet 0 is on two outputs");
  CHECK(errorFor(withOutputs(R"(<outputs><output framelets="1"/></outputs>)")) ==
        "t.xml:10:3: element <outputs>: framelet 0 is on no output");
  CHECK(errorFor(withOutputs(R"(<outputs><output framelets=" "/></outputs>)")) ==
        "t.xml:10:20: element <output> attribute 'framelets': lists no framelet");
  CHECK(errorFor(withOutputs(R"(<outputs/>)")) ==
        "t.xml:10:3: element <outputs>: needs at least one <output>");
}

TEST_CASE("numbers are read by core's one number parser: one sign at most, finite only") {
  // Deliberate since issue 16: the XML reader had its own parser, which read "+-500" as -500
  // (and reported it out of range); it is no number now, as in every other format.
  CHECK(errorFor(replaced(kLightField, R"(widthMm="500")", R"(widthMm="+-500")")) ==
        "t.xml:2:11: element <screen> attribute 'widthMm': '+-500' is not a number");
  CHECK(errorFor(replaced(kLightField, R"(columns="4")", R"(columns="+-4")")) ==
        "t.xml:5:45: element <framelets> attribute 'columns': '+-4' is not a whole number");
  CHECK(errorFor(replaced(kLightField, R"(widthMm="500")", R"(widthMm="inf")")) ==
        "t.xml:2:11: element <screen> attribute 'widthMm': 'inf' is not a number");
  CHECK(errorFor(replaced(kLightField, R"(widthMm="500")", R"(widthMm="nan")")) ==
        "t.xml:2:11: element <screen> attribute 'widthMm': 'nan' is not a number");
  CHECK_NOTHROW(
      parseDisplay(replaced(kLightField, R"(widthMm="500")", R"(widthMm="+500")"), "t.xml", "."));
  // Deliberate too: framelet indices had a parser of their own that refused "+1"; they are
  // whole numbers like every other now.
  const DisplayDescription plus =
      parseDisplay(withOutputs(R"(<outputs><output framelets="+1 0"/></outputs>)"), "t.xml", ".");
  CHECK(plus.lightField()->outputs.at(0).framelets == std::vector<int>{1, 0});
}

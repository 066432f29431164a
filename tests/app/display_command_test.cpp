#include "run_command.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <vector>

using depthcue::test::runDepthcue;

namespace {

const std::string kDisplays = std::string(DEPTHCUE_SOURCE_DIR) + "/protocols/displays/";

// The number after "key": in a one-key-per-line JSON text.
double jsonNumber(const std::string& json, const std::string& key) {
  const auto at = json.find("\"" + key + "\": ");
  REQUIRE(at != std::string::npos);
  return std::stod(json.substr(at + key.size() + 4));
}

// Runs `depthcue display subcommand file`, which must succeed, and returns its standard output.
std::string outputOf(const std::string& subcommand, const std::string& file) {
  const auto r = runDepthcue({"display", subcommand, file});
  CHECK(r.exitCode == 0);
  return r.out;
}

// Each of `parts` is somewhere in `text`.
void checkContainsEach(const std::string& text, const std::vector<std::string>& parts) {
  for (const std::string& part : parts) {
    CHECK_THAT(text, Catch::Contains(part));
  }
}

} // namespace

TEST_CASE("display info summarises the light field and its derived quantities") {
  checkContainsEach(
      outputOf("info", kDisplays + "holovizio-96.xml"),
      {"kind: light-field\n", "projectors: 96 of 320 x 240 px\n",
       "framelets: 6 of 1280 x 1024 px at 75 Hz, 16 views each (4 x 4), header 64 px\n",
       // 250 * cot(25 deg) = 536.127 mm.
       "closest viewing distance N: 536.127 mm\n",
       // Largest emitter pitch from the screen centre: the middle pair at x = +-17.3571 mm,
       // z = -3000 mm, 2 atan(17.3571 / 3000) = 2 * 0.33149249 deg = 0.662985 deg < 0.8 deg.
       "largest emitter pitch seen from the screen centre: 0.662985 deg (below the angular "
       "spread: views blend)\n"});
}

TEST_CASE("display info summarises monitors with their angular sizes") {
  checkContainsEach(outputOf("info", kDisplays + "stereo-monitor.xml"),
                    {"kind: stereo-monitor\n",
                     // 531.36 / 1920 = 0.27675 mm; 2 atan(265.68/600) = 2 * 23.884 = 47.768 deg.
                     "pixel pitch: 0.27675 x 0.27675 mm\n", "screen angle at the eye: 47.767",
                     "eye separation: 63 mm\n", "stereo output: anaglyph-red-cyan\n"});
}

TEST_CASE("display project prints the projection as JSON with 17 significant digits") {
  // Projector 0: E = (-1648.923, 0, -3000), rectangle relative to E: x 1398.923..1898.923,
  // y -200..200. On the screen plane P = (10, 20, 0) stays put:
  // ndc_x = (2 * 1658.923 - (1398.923 + 1898.923))/500 = (3317.846 - 3297.846)/500 = 0.04
  // (up to the rounding of those four-digit sums), ndc_y = 40/400 = 0.1 (printed with 17
  // significant digits, as the double nearest 0.1 is), depth 0.
  const auto on = runDepthcue({"display", "project", kDisplays + "holovizio-96.xml", "--projector",
                               "0", "--point", "10,20,0"});
  CHECK(on.exitCode == 0);
  CHECK(jsonNumber(on.out, "x_s_mm") == Approx(10.0).margin(1e-12));
  CHECK_THAT(on.out, Catch::Contains("\"y_s_mm\": 20,\n"));
  CHECK(jsonNumber(on.out, "ndc_x") == Approx(0.04).margin(1e-12));
  CHECK_THAT(on.out, Catch::Contains("\"ndc_y\": 0.10000000000000001,\n"));
  CHECK_THAT(on.out, Catch::Contains("\"depth\": 0,\n"));
  CHECK_THAT(on.out, Catch::Contains("\"inside_rectangle\": true\n"));

  // In front, for projector 95 (E = (1648.923, 0, -3000)): by DESIGN.md's formulas,
  // x_s = 1648.923 - (-3000)(1648.923 - 10)/(-3000 - 100) = 1648.923 - 3000 * 1638.923/3100
  //     = 1648.923 - 1586.054516 = 62.868484 mm; y_s = 1000 * 20/900 = 22.222222 mm;
  // ndc_x = (2 (62.868484 - 1648.923) - (-1898.923 - 1398.923))/500
  //       = (-3172.109032 + 3297.846)/500 = 0.2514739.
  const auto front = runDepthcue({"display", "project", kDisplays + "holovizio-96.xml",
                                  "--projector=95", "--point", "10,20,100"});
  REQUIRE(front.exitCode == 0);
  const double ex = 1648.923;
  const double ez = -3000.0;
  const double xs = ex - ez * (ex - 10.0) / (ez - 100.0);
  const double ys = 0.0 - 1000.0 * (0.0 - 20.0) / (1000.0 - 100.0);
  CHECK(jsonNumber(front.out, "x_s_mm") == Approx(xs).epsilon(1e-15));
  CHECK(jsonNumber(front.out, "y_s_mm") == Approx(ys).epsilon(1e-15));
  // The rectangle relative to E: x from -250 - E_x to 250 - E_x.
  CHECK(jsonNumber(front.out, "ndc_x") ==
        Approx((2.0 * (xs - ex) - ((250.0 - ex) + (-250.0 - ex))) / 500.0));
  CHECK(jsonNumber(front.out, "depth") == Approx(-0.1).epsilon(1e-15));
  CHECK(jsonNumber(front.out, "x_s_mm") == Approx(62.868484).margin(1e-6));
  CHECK(jsonNumber(front.out, "y_s_mm") == Approx(22.222222).margin(1e-6));
  CHECK(jsonNumber(front.out, "ndc_x") == Approx(0.2514739).margin(1e-7));
}

TEST_CASE("display project reports bad arguments in one line") {
  const std::string lf = kDisplays + "holovizio-96.xml";
  auto r = runDepthcue({"display", "project", lf, "--point", "1,2,3"});
  CHECK(r.exitCode == 2);
  CHECK(r.err == "depthcue display: missing option --projector\n");
  r = runDepthcue({"display", "project", lf, "--projector", "96", "--point", "1,2,3"});
  CHECK(r.err == "depthcue display: --projector: 96 is out of range (the display has projectors "
                 "0..95)\n");
  r = runDepthcue({"display", "project", lf, "--projector", "1", "--point", "1,2"});
  CHECK(r.err == "depthcue display: --point: '1,2' is not X,Y,Z (three numbers in mm)\n");
  r = runDepthcue({"display", "project", lf, "--projector", "1", "--point", "0,0,-3100"});
  CHECK(r.exitCode == 2);
  CHECK(r.err == "depthcue display project: point z = -3100 mm is not between the emitter plane "
                 "z = -3000 mm and the design viewer plane z = 1000 mm of projector 1\n");
  r = runDepthcue(
      {"display", "project", kDisplays + "monitor-2d.xml", "--projector", "0", "--point", "0,0,0"});
  CHECK(r.err == "depthcue display: " + kDisplays +
                     "monitor-2d.xml is a monitor-2d display; this needs a light-field display\n");
}

TEST_CASE("display analytics prints the point size table, budget and distortion") {
  // s(100) = 1.25 + 200 tan(0.4 deg) = 2.64629; D = 1.25/0.0139626 = 89.5247;
  // H = (536.1267 - 89.5247) * 400/536.1267 = 178640.8/536.1267 = 333.206.
  checkContainsEach(outputOf("analytics", kDisplays + "holovizio-96.xml"),
                    {"       100  2.64629\n", "D = 89.5247 mm, usable height H = 333.206 mm\n",
                     "largest distortion: "});

  const auto j = runDepthcue(
      {"display", "analytics", kDisplays + "holovizio-96.xml", "--point-size-mm", "3", "--json"});
  REQUIRE(j.exitCode == 0);
  // D = 1.75 / (0.8 pi/180) = 125.3345 mm.
  CHECK(jsonNumber(j.out, "closest_viewing_distance_mm") == Approx(536.1267).margin(1e-4));
  CHECK_THAT(j.out, Catch::Contains("\"depth_mm\": 125.33"));
  CHECK_THAT(j.out, Catch::Contains("\"viewer_z_mm\": [250, 500, 750, 1000, 1500, 2000, 3000, "
                                    "5000]"));
}

TEST_CASE("display analytics and info report bad input in one line") {
  auto r =
      runDepthcue({"display", "analytics", kDisplays + "holovizio-96.xml", "--point-size-mm", "1"});
  CHECK(r.exitCode == 2);
  CHECK(r.err == "wanted point size 1 mm is smaller than the point size on the screen, 1.25 mm\n");
  r = runDepthcue({"display", "info", "/nonexistent.xml"});
  CHECK(r.exitCode == 2);
  CHECK(r.err == "/nonexistent.xml: cannot open: No such file or directory\n");
  r = runDepthcue({"display", "info", DEPTHCUE_SOURCE_DIR "/protocols/schema/display.xsd"});
  CHECK(r.exitCode == 2);
  CHECK_THAT(r.err, Catch::Contains("root element is <xs:schema>, expected <depthcue-display>"));
  r = runDepthcue({"display", "frobnicate", kDisplays + "holovizio-96.xml"});
  CHECK(r.err == "depthcue display: unknown subcommand 'frobnicate' (known: info, project, "
                 "analytics, simulate, distortion-test, photograph, focus-stack, "
                 "accommodation)\n");
  r = runDepthcue({"display"});
  CHECK(r.err == "depthcue display: missing subcommand (info, project, analytics, simulate, "
                 "distortion-test, photograph, focus-stack or accommodation)\n");
}

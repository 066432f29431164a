#include "run_command.hpp"
#include "temp_files.hpp"

#include "depthcue/renderer/image.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

using depthcue::test::lineCount;
using depthcue::test::runDepthcue;
using depthcue::test::TempDir;
namespace fs = std::filesystem;

namespace {

const std::string kDisplays = std::string(DEPTHCUE_SOURCE_DIR) + "/protocols/displays/";

// A small scene file written by the real stimulus command.
std::string rectanglesScene(const TempDir& dir) {
  const std::string path = (dir.path() / "rects.json").string();
  const auto r = runDepthcue({"stimulus", "rectangles", "--base-mm", "40", "--viewing-distance-mm",
                              "800", "--depth-mm", "30", "--seed", "3", "--scene-out", path});
  REQUIRE(r.exitCode == 0);
  return path;
}

} // namespace

TEST_CASE("render-scene writes every view, the framelets and a manifest for the light field",
          "[gl]") {
  TempDir dir;
  const std::string scene = rectanglesScene(dir);
  const fs::path out = dir.path() / "lf";
  const auto r = runDepthcue({"render-scene", "--display", kDisplays + "holovizio-96.xml",
                              "--scene", scene, "--out", out.string()});
  INFO(r.err);
  REQUIRE(r.exitCode == 0);
  CHECK_THAT(r.out, Catch::Contains("96 views, 6 framelets"));
  CHECK(fs::exists(out / "views" / "view_000.png"));
  CHECK(fs::exists(out / "views" / "view_095.png"));
  CHECK(fs::exists(out / "framelets" / "framelet_5.png"));
  CHECK(fs::exists(out / "simulated_design_viewer.png"));
  CHECK(fs::exists(out / "manifest.json"));
  // The digest printed is the scene's, as the stimulus command wrote it into the file.
  std::ifstream in(scene);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto at = text.find("\"digest\": \"");
  REQUIRE(at != std::string::npos);
  CHECK_THAT(r.out, Catch::Contains("digest " + text.substr(at + 11, 16) + "\n"));
}

TEST_CASE("render-scene through the stereo monitor writes both eyes and the composition", "[gl]") {
  TempDir dir;
  const std::string scene = rectanglesScene(dir);
  const fs::path out = dir.path() / "stereo";
  const auto r = runDepthcue({"render-scene", "--display", kDisplays + "stereo-monitor.xml",
                              "--scene", scene, "--out", out.string()});
  REQUIRE(r.exitCode == 0);
  CHECK(fs::exists(out / "left.png"));
  CHECK(fs::exists(out / "right.png"));
  CHECK(fs::exists(out / "composed.png"));
}

TEST_CASE("display simulate writes what one eye, or two, would see", "[gl]") {
  TempDir dir;
  const std::string scene = rectanglesScene(dir);
  const fs::path png = dir.path() / "eye.png";
  auto r =
      runDepthcue({"display", "simulate", kDisplays + "holovizio-96.xml", "--scene", scene, "--eye",
                   "0,0,1000", "--out", png.string(), "--width", "200", "--height", "160"});
  INFO(r.err);
  REQUIRE(r.exitCode == 0);
  CHECK(fs::exists(png));
  r = runDepthcue({"display", "simulate", kDisplays + "holovizio-96.xml", "--scene", scene, "--eye",
                   "0,0,1000", "--out", png.string(), "--eye-separation-mm", "63", "--width", "200",
                   "--height", "160"});
  REQUIRE(r.exitCode == 0);
  CHECK(fs::exists(dir.path() / "eye-left.png"));
  CHECK(fs::exists(dir.path() / "eye-right.png"));
}

TEST_CASE("display distortion-test reports the screen error and writes the views", "[gl]") {
  TempDir dir;
  const fs::path out = dir.path() / "distortion";
  const auto r = runDepthcue({"display", "distortion-test", kDisplays + "holovizio-96.xml",
                              "--viewer", "200,800", "--out", out.string()});
  INFO(r.err);
  REQUIRE(r.exitCode == 0);
  // Top edge y = 50 mm at z = 50 mm. Design viewer (0, 1000): Ŝ_y = 0 - 1000 (0 - 50)/950 =
  // 52.6316 mm. Real viewer (200, 800): S_y = 200 - 800 (200 - 50)/750 = 40 mm. ΔS_y = 12.632.
  CHECK_THAT(r.out, Catch::Contains("screen error 12.632 mm"));
  CHECK(fs::exists(out / "simulated_viewer.png"));
  CHECK(fs::exists(out / "framelets" / "framelet_0.png"));
}

TEST_CASE("display analytics --plot writes the study's two figures as PNG and SVG", "[needs-gui]") {
  TempDir dir;
  const auto r = runDepthcue(
      {"display", "analytics", kDisplays + "holovizio-96.xml", "--plot", dir.path().string()});
  INFO(r.err);
  REQUIRE(r.exitCode == 0);
  for (const char* name : {"distortion_angle.svg", "point_size.svg"}) {
    INFO(name);
    CHECK(fs::file_size(dir.path() / name) > 1000);
  }
  for (const char* name : {"distortion_angle.png", "point_size.png"}) {
    INFO(name);
    // The chart fills the picture: drawn (non-white) pixels span most of its width and height.
    const auto image = depthcue::renderer::readPng(dir.path() / name);
    int minX = image.width, maxX = -1, minY = image.height, maxY = -1;
    for (int y = 0; y < image.height; ++y) {
      for (int x = 0; x < image.width; ++x) {
        if (image.at(x, y, 0) < 200 || image.at(x, y, 1) < 200 || image.at(x, y, 2) < 200) {
          minX = std::min(minX, x);
          maxX = std::max(maxX, x);
          minY = std::min(minY, y);
          maxY = std::max(maxY, y);
        }
      }
    }
    CHECK(maxX - minX > image.width * 8 / 10);
    CHECK(maxY - minY > image.height * 8 / 10);
  }
}

TEST_CASE("the rendering commands report bad input in one line") {
  TempDir dir;
  const std::string scene = rectanglesScene(dir);
  auto r = runDepthcue({"render-scene", "--scene", scene, "--out", dir.path().string()});
  CHECK(r.exitCode == 2);
  CHECK(r.err == "depthcue render-scene: --display FILE is required\n");
  r = runDepthcue({"display", "simulate", kDisplays + "monitor-2d.xml", "--scene", scene, "--eye",
                   "0,0,600", "--out", (dir.path() / "x.png").string()});
  CHECK(r.exitCode == 2);
  CHECK(r.err == "depthcue display: " + kDisplays +
                     "monitor-2d.xml: is a monitor-2d display; this needs a light field display\n");
  r = runDepthcue({"display", "simulate", kDisplays + "holovizio-96.xml", "--scene", scene, "--eye",
                   "0,1000", "--out", (dir.path() / "x.png").string()});
  CHECK(r.err == "depthcue display: --eye: '0,1000' is not X,Y,Z (numbers in mm)\n");
  r = runDepthcue({"display", "simulate", kDisplays + "holovizio-96.xml", "--scene", scene, "--eye",
                   "0,0,-5", "--out", (dir.path() / "x.png").string()});
  CHECK(r.err == "depthcue display: --eye: z = -5 mm is not in front of the screen (z > 0)\n");
  r = runDepthcue({"display", "distortion-test", kDisplays + "holovizio-96.xml", "--viewer", "0,40",
                   "--out", dir.path().string()});
  CHECK(r.err == "depthcue display: --viewer: distance 40 mm must be beyond the cube's front "
                 "face at 50 mm\n");
  CHECK(lineCount(r.err) == 1);
}

TEST_CASE("a scene file with a wrong field is reported with the field's path") {
  TempDir dir;
  const std::string bad = dir.write(
      "bad.json", "{\"kind\": \"x\", \"rectangles\": [{\"centreMm\": [0, 0], \"widthMm\": 1, "
                  "\"heightMm\": 1, \"colour\": [1, 1, 1, 1], \"filled\": true}]}");
  auto r = runDepthcue({"render-scene", "--display", kDisplays + "monitor-2d.xml", "--scene", bad,
                        "--out", (dir.path() / "o").string()});
  CHECK(r.exitCode == 2);
  CHECK(r.err == bad + ": field 'rectangles[0].centreMm': must be [x, y, z] numbers\n");
  const std::string broken = dir.write("broken.json", "{\n  \"kind\": \"x\",\n  oops\n}\n");
  r = runDepthcue({"render-scene", "--display", kDisplays + "monitor-2d.xml", "--scene", broken,
                   "--out", (dir.path() / "o").string()});
  CHECK(r.exitCode == 2);
  CHECK_THAT(r.err, Catch::StartsWith(broken + ":3: not valid JSON: "));
  const std::string edited = dir.write(
      "edited.json", "{\"kind\": \"x\", \"digest\": \"0000000000000000\", \"rectangles\": []}");
  r = runDepthcue({"render-scene", "--display", kDisplays + "monitor-2d.xml", "--scene", edited,
                   "--out", (dir.path() / "o").string()});
  CHECK(r.exitCode == 2);
  CHECK_THAT(r.err, Catch::StartsWith(edited + ": field 'digest': the file says 0000000000000000 "
                                               "but its content hashes to "));
}

TEST_CASE("render-scene refuses a scene whose volumes carry no voxels, in one line") {
  TempDir dir;
  const std::string scene = dir.write(
      "volume.json", "{\"kind\": \"cylinder\", \"volumes\": [{\"dims\": [8, 8, 8], \"spacingMm\": "
                     "[1, 1, 1], \"centreMm\": [0, 0, 0], \"spinAxis\": [0, 1, 0], "
                     "\"spinDegPerS\": 0}]}");
  const auto r = runDepthcue({"render-scene", "--display", kDisplays + "monitor-2d.xml", "--scene",
                              scene, "--out", (dir.path() / "o").string()});
  CHECK(r.exitCode == 2);
  CHECK(r.err == scene +
                     ": holds 1 volume(s) without voxels; render-scene draws geometry; volumes are "
                     "rendered by depthcue render from a protocol\n");
  CHECK_FALSE(fs::exists(dir.path() / "o" / "manifest.json"));
}

TEST_CASE("render-scene reports the light field projectors that cannot hold the scene", "[gl]") {
  TempDir dir;
  // A box x 240..245, y -1..1, z 0..100 mm. Its corner (245, y, 100) lands, for an emitter at
  // x = E_x, z = -3000, at x_s = E_x + (245 - E_x) 3000 / 3100, beyond the rectangle's right
  // edge 250 when E_x > 400 mm. Emitters at -1648.923 + 34.71416 i: i >= 60 (E_60 = 433.9,
  // E_59 = 399.2). Vertically y_s = 1000 / 900 mm stays well inside.
  const std::string scene =
      dir.write("box.json", "{\"kind\": \"x\", \"boxes\": [{\"centreMm\": [242.5, 0, 50], "
                            "\"sizeMm\": [5, 2, 100], \"colour\": [1, 1, 1, 1]}]}");
  const fs::path out = dir.path() / "lf";
  const auto r = runDepthcue({"render-scene", "--display", kDisplays + "holovizio-96.xml",
                              "--scene", scene, "--out", out.string()});
  INFO(r.err);
  REQUIRE(r.exitCode == 0);
  std::string ids;
  for (int i = 60; i < 96; ++i) {
    ids += (i == 60 ? "" : ", ") + std::to_string(i);
  }
  CHECK_THAT(r.out, Catch::Contains("projectors out of range: 36 (ids " + ids + ")\n"));
  std::ifstream in(out / "manifest.json");
  const std::string manifest{std::istreambuf_iterator<char>(in), {}};
  CHECK_THAT(manifest, Catch::Contains("\"projectorsOutOfRange\": [" + ids + "]"));
}

TEST_CASE("display distortion-test lists its options and refuses a depth no projector can show") {
  TempDir dir;
  auto r = runDepthcue({"display", "--help"});
  CHECK_THAT(r.out, Catch::Contains("--cube-mm A   side of the cubes in mm (default 100)"));
  CHECK_THAT(r.out, Catch::Contains("--depth-mm D  depth of their front face in front of the "
                                    "screen in mm (default 50)"));
  // The design viewer is at z = 1000 mm and the emitters at z = -3000 mm: a face at 1200 mm
  // (viewer beyond it at 2000 mm) or at -3500 mm lies outside what any projector can draw.
  r = runDepthcue({"display", "distortion-test", kDisplays + "holovizio-96.xml", "--viewer",
                   "0,2000", "--depth-mm", "1200", "--out", dir.path().string()});
  CHECK(r.exitCode == 2);
  CHECK(r.err == "depthcue display: --depth-mm 1200: projector 0 cannot project that depth (it "
                 "must lie between the emitter at z = -3000 mm and the design viewer at z = 1000 "
                 "mm)\n");
  r = runDepthcue({"display", "distortion-test", kDisplays + "holovizio-96.xml", "--viewer",
                   "0,800", "--depth-mm", "-3500", "--out", dir.path().string()});
  CHECK(r.exitCode == 2);
  CHECK(r.err == "depthcue display: --depth-mm -3500: projector 0 cannot project that depth (it "
                 "must lie between the emitter at z = -3000 mm and the design viewer at z = 1000 "
                 "mm)\n");
}

TEST_CASE("display analytics --box lists the projectors out of range for that box") {
  // The box of the render-scene test above: projectors 60..95 (worked out there).
  auto r = runDepthcue(
      {"display", "analytics", kDisplays + "holovizio-96.xml", "--box", "240,-1,0,245,1,100"});
  INFO(r.err);
  REQUIRE(r.exitCode == 0);
  std::string ids;
  for (int i = 60; i < 96; ++i) {
    ids += (i == 60 ? "" : ", ") + std::to_string(i);
  }
  CHECK_THAT(r.out, Catch::Contains("box (240, -1, 0) .. (245, 1, 100) mm: projectors out of "
                                    "range: 36 (ids " +
                                    ids + ")\n"));
  // A box in the screen plane maps onto itself for every projector: inside all rectangles.
  r = runDepthcue(
      {"display", "analytics", kDisplays + "holovizio-96.xml", "--box", "-10,-10,0,10,10,0"});
  CHECK_THAT(r.out, Catch::Contains("mm: projectors out of range: none\n"));
  r = runDepthcue({"display", "analytics", kDisplays + "holovizio-96.xml", "--json", "--box",
                   "240,-1,0,245,1,100"});
  CHECK_THAT(r.out, Catch::Contains("\"projectors_out_of_range\": [" + ids + "]\n}\n"));
  r = runDepthcue(
      {"display", "analytics", kDisplays + "holovizio-96.xml", "--box", "10,0,0,-10,1,1"});
  CHECK(r.exitCode == 2);
  CHECK(r.err == "depthcue display: --box: the first corner (10, 0, 0) must not exceed the "
                 "second (-10, 1, 1) in any coordinate\n");
  r = runDepthcue({"display", "analytics", kDisplays + "holovizio-96.xml", "--box", "1,2,3"});
  CHECK(r.err == "depthcue display: --box: '1,2,3' is not X0,Y0,Z0,X1,Y1,Z1 (numbers in mm)\n");
}

// The library side of `depthcue display` and `render-scene`: the analytics tables, what a
// monitor subtends, the distortion test, simulated eye pairs and the render-scene manifest.
#include "depthcue/renderer/display_analytics_tables.hpp"
#include "depthcue/renderer/distortion_test.hpp"
#include "depthcue/renderer/light_field_projection.hpp"
#include "depthcue/renderer/monitor_viewing.hpp"
#include "depthcue/renderer/scene_rendering.hpp"
#include "depthcue/renderer/simulated_eyes.hpp"
#include "file_bytes.hpp"
#include "small_displays.hpp"
#include "temp_files.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>

using namespace depthcue;
using namespace depthcue::renderer;

namespace {

protocols::DisplayDescription smallLightField() {
  return protocols::parseDisplay(test::kSmallLightFieldXml, "small.xml", ".");
}

protocols::DisplayDescription holovizio() {
  return protocols::loadDisplay(std::filesystem::path(DEPTHCUE_SOURCE_DIR) /
                                "protocols/displays/holovizio-96.xml");
}

// A 24 x 24 mm square on the screen plane, in a scene a monitor draws in a few pixels.
stimuli::Scene smallSquare() {
  stimuli::Scene scene;
  scene.kind = "test";
  stimuli::Rectangle rect;
  rect.widthMm = 24.0;
  rect.heightMm = 24.0;
  scene.rectangles.push_back(rect);
  return scene;
}

// A w x h RGBA view lit (255) in the columns [x0, x1), dark elsewhere.
Image8 litColumns(int w, int h, int x0, int x1) {
  Image8 image(w, h, 4);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const std::uint8_t v = x >= x0 && x < x1 ? 255 : 0;
      for (int c = 0; c < 3; ++c) {
        image.pixels[static_cast<std::size_t>((y * w + x) * 4 + c)] = v;
      }
      image.pixels[static_cast<std::size_t>((y * w + x) * 4 + 3)] = 255;
    }
  }
  return image;
}

} // namespace

TEST_CASE("the analytics tables list the point size at the study's depths") {
  const protocols::LightFieldDisplay lf = *holovizio().lightField();
  const AnalyticsTables tables = analyticsTables(lf, kStudyWantedPointSizeMm, std::nullopt);
  REQUIRE(tables.pointSizes.size() == kStudyPointSizeDepthsMm.size());
  for (std::size_t i = 0; i < tables.pointSizes.size(); ++i) {
    CHECK(tables.pointSizes[i].depthMm == kStudyPointSizeDepthsMm[i]);
    CHECK(tables.pointSizes[i].pointSizeMm == pointSizeMm(lf, kStudyPointSizeDepthsMm[i]));
  }
  CHECK(tables.closestViewingDistanceMm == closestViewingDistanceMm(lf));
  CHECK_FALSE(tables.outOfRange.has_value());
}

TEST_CASE("the analytics distortion grid keeps only the study's viewers in front of D") {
  const protocols::LightFieldDisplay lf = *holovizio().lightField();
  // A large wanted point size moves D beyond the nearest viewer distances of the grid.
  for (double wantedMm : {kStudyWantedPointSizeMm, 8.0}) {
    const AnalyticsTables tables = analyticsTables(lf, wantedMm, std::nullopt);
    const DepthBudget expected = depthBudget(lf, wantedMm);
    CHECK(tables.grid.budget.depthMm == expected.depthMm);
    CHECK(tables.grid.budget.usableHeightMm == expected.usableHeightMm);
    CHECK(tables.grid.viewerYMm ==
          std::vector<double>(kStudyViewerYMm.begin(), kStudyViewerYMm.end()));
    std::vector<double> inFront;
    std::copy_if(kStudyViewerZMm.begin(), kStudyViewerZMm.end(), std::back_inserter(inFront),
                 [&](double z) { return z > expected.depthMm; });
    CHECK(tables.grid.viewerZMm == inFront);
    const auto corner = fixedViewerDistortion(lf.viewer, kStudyViewerYMm.front(), inFront.front(),
                                              expected.usableHeightMm, expected.depthMm);
    CHECK(tables.grid.cell(0, 0).angleRad == corner.angleRad);
  }
  CHECK(analyticsTables(lf, 8.0, std::nullopt).grid.viewerZMm.size() < kStudyViewerZMm.size());
}

TEST_CASE("the analytics tables list the projectors that cannot hold a box") {
  const protocols::LightFieldDisplay lf = *holovizio().lightField();
  const BoxMm box{{-400.0, -100.0, -50.0}, {400.0, 100.0, 80.0}};
  const AnalyticsTables tables = analyticsTables(lf, kStudyWantedPointSizeMm, box);
  REQUIRE(tables.outOfRange.has_value());
  const auto expected = projectorsOutOfRange(lf, box);
  REQUIRE(tables.outOfRange->size() == expected.size());
  CHECK_FALSE(expected.empty());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    CHECK((*tables.outOfRange)[i].projector == expected[i].projector);
  }
}

TEST_CASE("a wanted point size below the screen's has no depth budget in the tables") {
  const protocols::LightFieldDisplay lf = *holovizio().lightField();
  CHECK_THROWS_AS(analyticsTables(lf, 0.5 * lf.pointSizeMm, std::nullopt), DomainError);
}

TEST_CASE("a monitor's pixel pitch and the angles it subtends at the viewing distance") {
  // 0.4 mm pixels on a 400 x 300 mm screen, seen from 500 mm.
  const protocols::DisplayDescription display = protocols::parseDisplay(
      R"(<depthcue-display version="1" kind="monitor-2d" name="m">
  <screen widthMm="400" heightMm="300" widthPx="1000" heightPx="750" refreshHz="60"/>
  <viewing distanceMm="500" projection="perspective"/>
</depthcue-display>)",
      "m.xml", ".");
  const MonitorViewing viewing = monitorViewing(*display.monitor2d());
  CHECK(viewing.pixelPitchMm.x == Approx(0.4).epsilon(1e-15));
  CHECK(viewing.pixelPitchMm.y == Approx(0.4).epsilon(1e-15));
  // Half the width, 200 mm, at 500 mm: tan(half angle) = 0.4.
  CHECK(std::tan(viewing.screenAngleRad.x / 2.0) == Approx(0.4).epsilon(1e-15));
  CHECK(std::tan(viewing.screenAngleRad.y / 2.0) == Approx(0.3).epsilon(1e-15));
  CHECK(std::tan(viewing.centrePixelAngleRad / 2.0) == Approx(0.2 / 500.0).epsilon(1e-12));
}

TEST_CASE("the distortion test's face is a closed square at its depth") {
  const stimuli::Scene face = distortionTestFace(60.0, 30.0, {1.0f, 1.0f, 0.0f, 1.0f});
  REQUIRE(face.polylines.size() == 1);
  const stimuli::Polyline& square = face.polylines.front();
  CHECK(square.closed);
  CHECK(square.colour == glm::vec4(1.0f, 1.0f, 0.0f, 1.0f));
  REQUIRE(square.pointsMm.size() == 4);
  for (const auto& p : square.pointsMm) {
    CHECK(std::abs(p.x) == 30.0);
    CHECK(std::abs(p.y) == 30.0);
    CHECK(p.z == 30.0);
  }
}

TEST_CASE("the distortion test names the first projector that cannot project a depth") {
  const protocols::LightFieldDisplay lf = *smallLightField().lightField();
  CHECK_FALSE(firstProjectorUnableToProject(lf, 50.0).has_value());
  // Beyond the design viewer at z = 1000 mm no projector can project.
  const auto beyond = firstProjectorUnableToProject(lf, 1200.0);
  REQUIRE(beyond.has_value());
  CHECK(beyond->projector == 0);
  CHECK(beyond->emitterZMm == lightFieldProjectionParams(lf, 0).emitterMm.z);
}

TEST_CASE("the distortion test draws both faces and writes views and the viewer's image", "[gl]") {
  GlContext context;
  const protocols::LightFieldDisplay lf = *smallLightField().lightField();
  const DistortionTestSetup setup{100.0, 1500.0, 60.0, 30.0};
  const DistortionTest test = renderDistortionTest(lf, setup);
  REQUIRE(test.frame.views.size() == lf.projectors.size());
  REQUIRE(test.frame.framelets.size() == 2);
  // Yellow has no blue: blue-free lit pixels are where only the moved face was drawn.
  bool white = false;
  bool yellowOnly = false;
  const auto& pixels = test.frame.views[1].pixels;
  for (std::size_t i = 0; i + 3 < pixels.size(); i += 4) {
    white = white || (pixels[i] > 200 && pixels[i + 2] > 200);
    yellowOnly = yellowOnly || (pixels[i] > 200 && pixels[i + 1] > 200 && pixels[i + 2] == 0);
  }
  CHECK(white);
  CHECK(yellowOnly);
  const auto expected = fixedViewerDistortion(lf.viewer, setup.viewerYMm, setup.viewerZMm,
                                              0.5 * setup.cubeMm, setup.depthMm);
  CHECK(test.topEdge.screenErrorMm == expected.screenErrorMm);
  CHECK(test.topEdge.screenErrorMm > 0.0);

  const test::TempDir dir("distortion-test");
  writeDistortionTest(lf, setup, test, dir.path());
  for (const char* file : {"views/view_000.png", "views/view_002.png", "framelets/framelet_1.png",
                           "simulated_viewer.png"}) {
    CHECK(std::filesystem::exists(dir.path() / file));
  }
  CHECK_FALSE(std::filesystem::exists(dir.path() / "simulated_design_viewer.png"));
}

TEST_CASE("a simulated eye pair sees the views from either side and composes an anaglyph") {
  const protocols::LightFieldDisplay lf = *smallLightField().lightField();
  // Only the right-hand projector (x = +300 mm, 1500 mm behind the screen) lights its view;
  // its rays through the screen centre go on to x = -200 mm at the viewer's distance, where
  // the left eye is. The right eye, at +200 mm, is in no projector's beam there.
  const std::vector<Image8> views = {litColumns(128, 96, 0, 0), litColumns(128, 96, 0, 0),
                                     litColumns(128, 96, 0, 128)};
  SimulatorOptions options;
  options.widthPx = 40;
  options.heightPx = 30;
  const glm::dvec3 centre(0.0, 0.0, 1000.0);
  const SimulatedEyePair eyes = simulateEyePair(lf, views, centre, 400.0, options);
  const auto brightness = [](const Image8& image) {
    double sum = 0.0;
    for (std::size_t i = 0; i < image.pixels.size(); i += 4) {
      sum += image.pixels[i];
    }
    return sum;
  };
  CHECK(eyes.left.pixels ==
        toImage8(simulateLightFieldView(lf, views, centre - glm::dvec3(200.0, 0.0, 0.0), options))
            .pixels);
  CHECK(brightness(eyes.left) > 0.0);
  CHECK(brightness(eyes.right) == 0.0);
  CHECK(eyes.anaglyph.pixels ==
        composeStereo(eyes.left, eyes.right, protocols::StereoOutput::AnaglyphRedCyan).pixels);
}

TEST_CASE("an eye pair's files sit beside the anaglyph, named after it") {
  const EyePairFiles files = eyePairFiles("out/sim.png");
  CHECK(files.left == std::filesystem::path("out/sim-left.png"));
  CHECK(files.right == std::filesystem::path("out/sim-right.png"));
  CHECK(files.anaglyph == std::filesystem::path("out/sim.png"));
  CHECK(eyePairFiles("sim.png").left == std::filesystem::path("sim-left.png"));
}

TEST_CASE("projector ids as JSON") {
  CHECK(projectorIdsJson({}) == "[]");
  std::vector<ProjectorRange> ranges(3);
  ranges[0].projector = 0;
  ranges[1].projector = 1;
  ranges[2].projector = 95;
  CHECK(projectorIdsJson(ranges) == "[0, 1, 95]");
}

TEST_CASE("a scene rendered through a light field lists its out-of-range projectors and a "
          "manifest names its files",
          "[gl]") {
  GlContext context;
  const protocols::DisplayDescription display = smallLightField();
  const stimuli::Scene scene = smallSquare();
  const SceneRendering rendering = renderSceneThrough(display, scene, {});
  REQUIRE(rendering.frame.lightField.has_value());
  CHECK(rendering.frame.lightField->views.size() == 3);
  REQUIRE(rendering.outOfRange.has_value());
  CHECK(rendering.outOfRange->size() ==
        projectorsOutOfRange(*display.lightField(), *sceneBoundingBox(scene)).size());

  const test::TempDir dir("scene-rendering");
  writeSceneManifest(display, rendering, {"a \"quoted\" scene.json", "0123abcd", true, {}},
                     dir.path());
  const std::string manifest = test::readBytes(dir.path() / "manifest.json");
  CHECK(manifest.find("\"scene\": \"a \\\"quoted\\\" scene.json\"") != std::string::npos);
  CHECK(manifest.find("\"digest\": \"0123abcd\"") != std::string::npos);
  CHECK(manifest.find("\"digest_verified\": true") != std::string::npos);
  CHECK(manifest.find("\"files\": [\"views/view_000.png ...\", \"framelets/framelet_0.png "
                      "...\", \"simulated_design_viewer.png\"]") != std::string::npos);
  CHECK(manifest.find("\"projectorsOutOfRange\": " + projectorIdsJson(*rendering.outOfRange)) !=
        std::string::npos);
}

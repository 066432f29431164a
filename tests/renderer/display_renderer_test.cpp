#include "depthcue/protocols/display_description.hpp"
#include "depthcue/renderer/display_renderer.hpp"
#include "depthcue/renderer/gl_context.hpp"
#include "depthcue/renderer/light_field_projection.hpp"
#include "depthcue/renderer/light_field_simulator.hpp"
#include "image_compare.hpp"

#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <map>
#include <string>

using depthcue::test::imagesMatch;
using namespace depthcue;
using namespace depthcue::renderer;

namespace {

const protocols::DisplayDescription& bundled(const char* name) {
  static std::map<std::string, protocols::DisplayDescription> cache;
  auto it = cache.find(name);
  if (it == cache.end()) {
    it = cache
             .emplace(name, protocols::loadDisplay(std::string(DEPTHCUE_SOURCE_DIR) +
                                                   "/protocols/displays/" + name))
             .first;
  }
  return it->second;
}

struct Coverage {
  double centreX = 0.0; // continuous pixel coordinates, x right, y down from the top
  double centreY = 0.0;
  int pixels = 0;
};

// Centroid of the pixel centres whose red channel is lit.
Coverage litCentroid(const Image8& image) {
  Coverage c;
  double sx = 0.0;
  double sy = 0.0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      if (image.at(x, y, 0) > 127) {
        sx += x + 0.5;
        sy += y + 0.5;
        ++c.pixels;
      }
    }
  }
  if (c.pixels > 0) {
    c.centreX = sx / c.pixels;
    c.centreY = sy / c.pixels;
  }
  return c;
}

stimuli::Scene squareAt(const glm::dvec3& centreMm, double sizeMm) {
  stimuli::Scene scene;
  scene.kind = "test";
  stimuli::Rectangle rect;
  rect.centreMm = centreMm;
  rect.widthMm = sizeMm;
  rect.heightMm = sizeMm;
  rect.colour = {1.0f, 1.0f, 1.0f, 1.0f};
  scene.rectangles.push_back(rect);
  return scene;
}

// A w × h RGBA image with every sample `value`.
Image8 filled(int w, int h, std::uint8_t value) {
  Image8 image(w, h, 4);
  std::fill(image.pixels.begin(), image.pixels.end(), value);
  return image;
}

// The red, green and blue of pixel (x, y).
std::array<int, 3> rgbAt(const Image8& image, int x, int y) {
  return {image.at(x, y, 0), image.at(x, y, 1), image.at(x, y, 2)};
}

} // namespace

TEST_CASE("the light field vertex shader puts points where the C++ projection does", "[gl]") {
  GlContext context;
  const auto& display = *bundled("holovizio-96.xml").lightField();
  for (double depthMm : {-80.0, 0.0, 80.0}) {
    const glm::dvec3 centre(37.0, -21.0, depthMm);
    const LightFieldFrame frame = renderLightField(display, squareAt(centre, 16.0));
    REQUIRE(frame.views.size() == display.projectors.size());
    REQUIRE(frame.framelets.size() == 6);
    for (int p : {0, 31, 47, 64, 95}) {
      const auto params = lightFieldProjectionParams(display, p);
      const auto hit = projectLightField(params, centre);
      const double u = 0.5 * (hit.ndc.x + 1.0) * params.widthPx;
      const double v = 0.5 * (1.0 - hit.ndc.y) * params.heightPx;
      const Coverage seen = litCentroid(frame.views[static_cast<std::size_t>(p)]);
      INFO("projector " << p << " depth " << depthMm << ": expected (" << u << ", " << v
                        << "), drawn (" << seen.centreX << ", " << seen.centreY << ")");
      REQUIRE(seen.pixels > 20);
      CHECK(std::abs(seen.centreX - u) <= 0.5);
      CHECK(std::abs(seen.centreY - v) <= 0.5);
    }
  }
}

TEST_CASE("framelets rendered on the GPU decode to the views they carry", "[gl]") {
  GlContext context;
  const auto& display = *bundled("holovizio-96.xml").lightField();
  const LightFieldFrame frame = renderLightField(display, squareAt({0, 0, 0}, 40.0));
  const auto views = unpackFramelets(frame.framelets, frameletLayoutOf(display));
  REQUIRE(views.size() == 96);
  for (std::size_t p = 0; p < views.size(); ++p) {
    CHECK(imagesMatch(views[p], frame.views[p], "gpu-framelets-view-" + std::to_string(p)));
  }
}

TEST_CASE("a GPU-rendered light field shows the geometric parallax in the simulator", "[gl]") {
  GlContext context;
  const auto& display = *bundled("holovizio-96.xml").lightField();
  const glm::dvec3 point(-15.0, 12.0, 50.0);
  const LightFieldFrame frame = renderLightField(display, squareAt(point, 6.0));
  SimulatorOptions options;
  const double pixelMm = display.screenWidthMm / options.widthPx;
  auto seenX = [&](const glm::dvec3& eye) {
    const ImageF image = simulateLightFieldView(display, frame.views, eye, options);
    double sum = 0.0;
    double sx = 0.0;
    for (int y = 0; y < image.height; ++y) {
      for (int x = 0; x < image.width; ++x) {
        if (image.at(x, y, 0) > 0.05f) {
          sum += image.at(x, y, 0);
          sx += image.at(x, y, 0) * x;
        }
      }
    }
    REQUIRE(sum > 0.0);
    return simulatedPixelCentreMm(display, options, sx / sum, 0).x;
  };
  const glm::dvec3 left(-30.0, 0.0, display.viewer.zMm);
  const glm::dvec3 right(30.0, 0.0, display.viewer.zMm);
  auto geometric = [&](const glm::dvec3& eye) {
    return eye.x + (point.x - eye.x) * eye.z / (eye.z - point.z);
  };
  const double parallax = geometric(right) - geometric(left);
  CHECK(std::abs((seenX(right) - seenX(left)) - parallax) < pixelMm);
}

TEST_CASE("the 2D monitor draws a square on the screen plane at its physical size", "[gl]") {
  GlContext context;
  const auto& monitor = *bundled("monitor-2d.xml").monitor2d();
  const double sizeMm = 100.0;
  const Image8 image = renderMonitor(monitor, squareAt({0, 0, 0}, sizeMm));
  const Coverage seen = litCentroid(image);
  const double pxPerMm = monitor.widthPx / monitor.widthMm;
  const double expectedPixels = (sizeMm * pxPerMm) * (sizeMm * monitor.heightPx / monitor.heightMm);
  CHECK(seen.pixels == Approx(expectedPixels).epsilon(0.03));
  CHECK(seen.centreX == Approx(monitor.widthPx / 2.0).margin(0.5));
  CHECK(seen.centreY == Approx(monitor.heightPx / 2.0).margin(0.5));
}

TEST_CASE("stereo eyes see a point behind the screen with uncrossed parallax", "[gl]") {
  GlContext context;
  const auto& stereo = *bundled("stereo-monitor.xml").stereoMonitor();
  const double depthMm = -100.0;
  const StereoFrame frame = renderStereo(stereo, squareAt({0, 0, depthMm}, 30.0));
  const Coverage left = litCentroid(frame.left);
  const Coverage right = litCentroid(frame.right);
  const double pxPerMm = stereo.monitor.widthPx / stereo.monitor.widthMm;
  const double D = stereo.monitor.viewingDistanceMm;
  const double expectedMm = stereo.eyeSeparationMm * (-depthMm) / (D - depthMm);
  CHECK(right.centreX - left.centreX == Approx(expectedMm * pxPerMm).margin(1.0));
  CHECK(right.centreY == Approx(left.centreY).margin(0.5));
}

TEST_CASE("a red-cyan anaglyph keeps each eye in its own channels") {
  const Image8 left = filled(4, 2, 200);
  const Image8 right = filled(4, 2, 0);
  const Image8 out = composeStereo(left, right, protocols::StereoOutput::AnaglyphRedCyan);
  CHECK(rgbAt(out, 1, 1) == std::array{200, 0, 0});
  const Image8 swapped = composeStereo(right, left, protocols::StereoOutput::AnaglyphRedCyan);
  CHECK(rgbAt(swapped, 1, 1) == std::array{0, 200, 200});
}

TEST_CASE("side-by-side, top-bottom and row-interleaved place each eye where it belongs") {
  const Image8 left = filled(4, 4, 10);
  const Image8 right = filled(4, 4, 250);
  const Image8 sbs = composeStereo(left, right, protocols::StereoOutput::SideBySide);
  CHECK(sbs.at(1, 2, 0) == 10);
  CHECK(sbs.at(2, 2, 0) == 250);
  const Image8 tb = composeStereo(left, right, protocols::StereoOutput::TopBottom);
  CHECK(tb.at(2, 1, 1) == 10);
  CHECK(tb.at(2, 2, 1) == 250);
  const Image8 rows = composeStereo(left, right, protocols::StereoOutput::RowInterleaved);
  CHECK(rows.at(0, 0, 2) == 10);
  CHECK(rows.at(0, 1, 2) == 250);
  CHECK(rows.at(0, 2, 2) == 10);
}

#include "depthcue/protocols/display_description.hpp"
#include "depthcue/renderer/light_field_projection.hpp"
#include "depthcue/renderer/light_field_simulator.hpp"

#include <catch2/catch.hpp>
#include <cmath>

using namespace depthcue;
using namespace depthcue::renderer;

namespace {

const protocols::LightFieldDisplay& holovizio() {
  static const protocols::DisplayDescription description =
      protocols::loadDisplay(DEPTHCUE_SOURCE_DIR "/protocols/displays/holovizio-96.xml");
  return *description.lightField();
}

// Projector views of one bright point, drawn on the CPU straight from projectLightField() as a
// small Gaussian spot, so this test holds the simulator alone to the geometry.
std::vector<Image8> pointViews(const protocols::LightFieldDisplay& display,
                               const glm::dvec3& pointMm) {
  std::vector<Image8> views;
  for (int p = 0; p < static_cast<int>(display.projectors.size()); ++p) {
    const auto params = lightFieldProjectionParams(display, p);
    Image8 view(params.widthPx, params.heightPx, 4);
    const auto hit = projectLightField(params, pointMm);
    const double u = 0.5 * (hit.ndc.x + 1.0) * params.widthPx; // continuous pixel coordinates
    const double v = 0.5 * (1.0 - hit.ndc.y) * params.heightPx;
    for (int y = 0; y < view.height; ++y) {
      for (int x = 0; x < view.width; ++x) {
        const double dx = x + 0.5 - u;
        const double dy = y + 0.5 - v;
        const double value = std::exp(-0.5 * (dx * dx + dy * dy) / (0.8 * 0.8));
        for (int c = 0; c < 3; ++c) {
          view.at(x, y, c) = static_cast<std::uint8_t>(std::lround(255.0 * value));
        }
        view.at(x, y, 3) = 255;
      }
    }
    views.push_back(std::move(view));
  }
  return views;
}

// Intensity-weighted centre of the red channel, in screen mm.
glm::dvec2 centroidMm(const protocols::LightFieldDisplay& display, const ImageF& image,
                      const SimulatorOptions& options) {
  double sum = 0.0;
  double sx = 0.0;
  double sy = 0.0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const double w = image.at(x, y, 0);
      if (w < 0.02) {
        continue; // ignore the far tails of the spread
      }
      sum += w;
      sx += w * x;
      sy += w * y;
    }
  }
  REQUIRE(sum > 0.0);
  return simulatedPixelCentreMm(display, options, sx / sum, sy / sum);
}

// Where the eye sees P on the screen plane: the line eye → P meets z = 0.
double eyeScreenX(const glm::dvec3& eye, const glm::dvec3& p) {
  return eye.x + (p.x - eye.x) * eye.z / (eye.z - p.z);
}
double eyeScreenY(const glm::dvec3& eye, const glm::dvec3& p) {
  return eye.y + (p.y - eye.y) * eye.z / (eye.z - p.z);
}

} // namespace

TEST_CASE("a point in front of the screen shows the geometric parallax between two eyes") {
  const auto& display = holovizio();
  SimulatorOptions options;
  const double pixelMm = display.screenWidthMm / options.widthPx;
  for (double depthMm : {60.0, -60.0}) {
    const glm::dvec3 point(20.0, 10.0, depthMm);
    const auto views = pointViews(display, point);
    const glm::dvec3 left(-32.0, display.viewer.yMm, display.viewer.zMm);
    const glm::dvec3 right(32.0, display.viewer.yMm, display.viewer.zMm);
    const glm::dvec2 seenLeft =
        centroidMm(display, simulateLightFieldView(display, views, left), options);
    const glm::dvec2 seenRight =
        centroidMm(display, simulateLightFieldView(display, views, right), options);
    INFO("depth " << depthMm << " mm: seen at x " << seenLeft.x << " / " << seenRight.x);
    CHECK(std::abs(seenLeft.x - eyeScreenX(left, point)) < pixelMm);
    CHECK(std::abs(seenRight.x - eyeScreenX(right, point)) < pixelMm);
    const double parallaxMm = eyeScreenX(right, point) - eyeScreenX(left, point);
    CHECK(std::abs((seenRight.x - seenLeft.x) - parallaxMm) < pixelMm);
    // In front of the screen (z > 0) the parallax is crossed: the right eye sees it further left.
    CHECK((depthMm > 0 ? parallaxMm < 0 : parallaxMm > 0));
  }
}

TEST_CASE("an eye away from the design viewer sees the fixed-viewer vertical distortion") {
  const auto& display = holovizio();
  SimulatorOptions options;
  const double pixelMm = display.screenHeightMm / options.heightPx;
  const glm::dvec3 point(0.0, 120.0, 80.0);
  const auto views = pointViews(display, point);
  const glm::dvec3 design(0.0, display.viewer.yMm, display.viewer.zMm);
  const glm::dvec3 raised(0.0, display.viewer.yMm + 200.0, display.viewer.zMm - 150.0);
  const glm::dvec2 seenDesign =
      centroidMm(display, simulateLightFieldView(display, views, design), options);
  const glm::dvec2 seenRaised =
      centroidMm(display, simulateLightFieldView(display, views, raised), options);
  // The vertical comes from the fixed viewer V for every eye: Ŝ_y.
  const double fixedY = display.viewer.yMm - display.viewer.zMm * (display.viewer.yMm - point.y) /
                                                 (display.viewer.zMm - point.z);
  CHECK(std::abs(seenDesign.y - fixedY) < pixelMm);
  CHECK(std::abs(seenRaised.y - fixedY) < pixelMm);
  // So the raised eye's error against where it should see the point is ΔS_y = |Ŝ_y − S_y|.
  const double deltaSy = std::abs(fixedY - eyeScreenY(raised, point));
  CHECK(deltaSy > 10 * pixelMm); // the case is a real distortion, not noise
  CHECK(std::abs(std::abs(seenRaised.y - eyeScreenY(raised, point)) - deltaSy) < pixelMm);
  // The design viewer itself sees no vertical distortion.
  CHECK(std::abs(seenDesign.y - eyeScreenY(design, point)) < pixelMm);
}

TEST_CASE("a uniformly lit light field looks uniform from any eye in its field of view") {
  const auto& display = holovizio();
  std::vector<Image8> views;
  for (const auto& projector : display.projectors) {
    Image8 view(projector.widthPx, projector.heightPx, 4);
    std::fill(view.pixels.begin(), view.pixels.end(), std::uint8_t{255});
    views.push_back(std::move(view));
  }
  SimulatorOptions options;
  options.widthPx = 100;
  options.heightPx = 80;
  const ImageF image = simulateLightFieldView(
      display, views, {0.0, display.viewer.yMm, display.viewer.zMm}, options);
  // Every screen point gets light from a dense run of projectors, so the weights sum to ~1.
  for (int x = 0; x < image.width; ++x) {
    CHECK(image.at(x, 40, 0) == Approx(1.0).margin(0.02));
  }
}

TEST_CASE("the simulator refuses views that do not match the projectors") {
  const auto& display = holovizio();
  std::vector<Image8> views(3, Image8(320, 240, 4));
  CHECK_THROWS_WITH(simulateLightFieldView(display, views, {0, 0, 500}),
                    "simulator: 3 views given for 96 projectors");
}

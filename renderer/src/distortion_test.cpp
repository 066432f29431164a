#include "depthcue/renderer/distortion_test.hpp"

#include "depthcue/renderer/frame_images.hpp"
#include "depthcue/renderer/light_field_projection.hpp"
#include "depthcue/renderer/light_field_simulator.hpp"

#include <algorithm>

namespace depthcue::renderer {

namespace {

// Each face is drawn on black, so the brighter value per channel shows both.
void keepBrighter(LightFieldFrame& into, const LightFieldFrame& other) {
  for (std::size_t p = 0; p < into.views.size(); ++p) {
    auto& pixels = into.views[p].pixels;
    const auto& otherPixels = other.views[p].pixels;
    for (std::size_t i = 0; i < pixels.size(); ++i) {
      pixels[i] = std::max(pixels[i], otherPixels[i]);
    }
  }
}

} // namespace

std::optional<UnprojectableDepth>
firstProjectorUnableToProject(const protocols::LightFieldDisplay& display, double depthMm) {
  for (std::size_t p = 0; p < display.projectors.size(); ++p) {
    const auto params = lightFieldProjectionParams(display, static_cast<int>(p));
    if (!isProjectable(params, glm::dvec3(0.0, 0.0, depthMm))) {
      return UnprojectableDepth{static_cast<int>(p), params.emitterMm.z};
    }
  }
  return std::nullopt;
}

stimuli::Scene distortionTestFace(double cubeMm, double depthMm, const glm::vec4& colour) {
  stimuli::Scene scene;
  scene.kind = "distortion-test";
  stimuli::Polyline square;
  const double h = 0.5 * cubeMm;
  square.pointsMm = {{-h, -h, depthMm}, {h, -h, depthMm}, {h, h, depthMm}, {-h, h, depthMm}};
  square.closed = true;
  square.colour = colour;
  scene.polylines.push_back(square);
  return scene;
}

DistortionTest renderDistortionTest(const protocols::LightFieldDisplay& design,
                                    const DistortionTestSetup& setup) {
  // The same front face drawn twice: white through the display as described (vertical from
  // the design viewer), yellow through a copy whose design viewer is the given position.
  protocols::LightFieldDisplay moved = design;
  moved.viewer.yMm = setup.viewerYMm;
  moved.viewer.zMm = setup.viewerZMm;
  DistortionTest test;
  test.frame =
      renderLightField(design, distortionTestFace(setup.cubeMm, setup.depthMm, {1, 1, 1, 1}));
  const auto yellow =
      renderLightField(moved, distortionTestFace(setup.cubeMm, setup.depthMm, {1, 1, 0, 1}));
  keepBrighter(test.frame, yellow);
  test.frame.framelets = packFramelets(test.frame.views, frameletLayoutOf(design));
  test.topEdge = fixedViewerDistortion(design.viewer, setup.viewerYMm, setup.viewerZMm,
                                       0.5 * setup.cubeMm, setup.depthMm);
  return test;
}

void writeDistortionTest(const protocols::LightFieldDisplay& design,
                         const DistortionTestSetup& setup, const DistortionTest& test,
                         const std::filesystem::path& directory) {
  writeLightFieldViews(test.frame, directory);
  const glm::dvec3 eye(0.0, setup.viewerYMm, setup.viewerZMm);
  writePng(directory / "simulated_viewer.png",
           toImage8(simulateLightFieldView(design, test.frame.views, eye)));
}

} // namespace depthcue::renderer

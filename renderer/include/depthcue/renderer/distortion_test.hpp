#pragma once

// The study's distortion test (`depthcue display distortion-test`): the front face of a
// wireframe cube drawn twice through a light field, white for the display's design viewer and
// yellow for a real viewer elsewhere; the gap between the two is the fixed-viewer distortion.
// Rendering needs a current GlContext.

#include "depthcue/protocols/display_description.hpp"
#include "depthcue/renderer/display_analytics.hpp"
#include "depthcue/renderer/display_renderer.hpp"
#include "depthcue/stimuli/scene.hpp"

#include <filesystem>
#include <glm/vec4.hpp>
#include <optional>

namespace depthcue::renderer {

struct DistortionTestSetup {
  double viewerYMm = 0.0; // the real viewer, at x = 0
  double viewerZMm = 0.0;
  double cubeMm = 100.0; // side of the cube
  double depthMm = 50.0; // its front face, in front of the screen
};

// A projector that cannot project a depth: the depth is not between its emitter and the
// design viewer.
struct UnprojectableDepth {
  int projector = 0;
  double emitterZMm = 0.0;
};

// The first projector (in projector order) that cannot project the point (0, 0, depthMm).
std::optional<UnprojectableDepth>
firstProjectorUnableToProject(const protocols::LightFieldDisplay& display, double depthMm);

// The cube's front face: a closed square polyline of side cubeMm centred on the axis at z =
// depthMm, in `colour`.
stimuli::Scene distortionTestFace(double cubeMm, double depthMm, const glm::vec4& colour);

struct DistortionTest {
  LightFieldFrame frame;    // both faces in every view (the brighter of the two per channel)
  ViewerDistortion topEdge; // the error at the top corners of the face, for the real viewer
};

// Renders the white face through `design` and the yellow one through a copy of it whose design
// viewer is the real viewer, and combines them.
DistortionTest renderDistortionTest(const protocols::LightFieldDisplay& design,
                                    const DistortionTestSetup& setup);

// Writes views/, framelets/ and simulated_viewer.png (what the real viewer sees) into
// `directory`.
void writeDistortionTest(const protocols::LightFieldDisplay& design,
                         const DistortionTestSetup& setup, const DistortionTest& test,
                         const std::filesystem::path& directory);

} // namespace depthcue::renderer

#pragma once

// The projector loop shared by the geometry light-field renderer (display_renderer.cpp) and
// the volume ray caster's light-field renderer (volume_display.cpp): per-projector parameters
// and correction tables, and drawing each framelet's views into their tiles of one
// framelet-sized target, read back once per framelet.

#include "depthcue/protocols/display_description.hpp"
#include "depthcue/renderer/framebuffer.hpp"
#include "depthcue/renderer/framelets.hpp"
#include "depthcue/renderer/image.hpp"
#include "depthcue/renderer/light_field_projection.hpp"
#include "depthcue/renderer/projector_correction.hpp"
#include "depthcue/renderer/volume_raycaster.hpp" // ViewportPx

#include <functional>
#include <glm/glm.hpp>
#include <optional>
#include <vector>

namespace depthcue::renderer {

struct ProjectorViews {
  std::vector<LightFieldProjectionParams> projectors;
  std::vector<std::optional<CorrectionTable>> corrections;
};

// Reads every projector's parameters and correction table; throws InputError when a projector's
// size is not the framelet view size.
ProjectorViews loadProjectorViews(const protocols::LightFieldDisplay& display,
                                  const FrameletLayout& layout);

// Clears a rectangle (GL coordinates, bottom-up) of the bound target, colour and depth.
void clearRect(const glm::vec4& colour, int x, int y, int w, int h);

// Copies a w x h block at (x, y) of a top-down image.
Image8 cropTopDown(const Image8& frame, int x, int y, int w, int h);

int frameletCount(const FrameletLayout& layout, int projectorCount);

// Draws framelet f's views into their tiles of `target`: binds it, clears the whole frame to
// opaque black and each tile to `background`, then calls draw(projector, tile viewport in GL
// coordinates) for each projector of the framelet.
void drawFrameletTiles(const Framebuffer& target, const FrameletLayout& layout, int f,
                       int projectorCount, const glm::vec4& background,
                       const std::function<void(int, const ViewportPx&)>& draw);

// Cuts framelet f's views out of its read-back `image` (top-down) into views[p], applying each
// projector's correction table; with writeBack, corrected views are also copied back into
// their tiles of `image`.
void cropFrameletViews(Image8& image, const FrameletLayout& layout, int f,
                       const std::vector<std::optional<CorrectionTable>>& corrections,
                       bool writeBack, std::vector<Image8>& views);

} // namespace depthcue::renderer

#pragma once

// A scene's geometry through any display, written to a folder with a manifest
// (`depthcue render-scene`). Needs a current GlContext.

#include "depthcue/protocols/display_description.hpp"
#include "depthcue/renderer/display_analytics.hpp"
#include "depthcue/renderer/display_renderer.hpp"
#include "depthcue/renderer/frame_images.hpp"
#include "depthcue/renderer/gl_context.hpp"
#include "depthcue/stimuli/scene.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace depthcue::renderer {

// One frame of the scene as the display shows it, and for a light field the projectors that
// would project part of the scene's bounding box outside their rectangle.
struct SceneRendering {
  PresentedFrame frame;
  std::optional<std::vector<ProjectorRange>> outOfRange; // light field only
};

SceneRendering renderSceneThrough(const protocols::DisplayDescription& display,
                                  const stimuli::Scene& scene, const RenderOptions& options);

// What the manifest records beside the images.
struct SceneManifest {
  std::string scenePath;
  std::string digestHex;
  bool digestVerified = false;
  GlInfo gl;
};

// Writes `directory`/manifest.json. Write it after the images (writeFrameImages): a folder
// with a manifest holds a complete rendering.
void writeSceneManifest(const protocols::DisplayDescription& display,
                        const SceneRendering& rendering, const SceneManifest& manifest,
                        const std::filesystem::path& directory);

// The projectors' ids as a JSON list: [0, 1, 95], or [] for none.
std::string projectorIdsJson(const std::vector<ProjectorRange>& ranges);

} // namespace depthcue::renderer

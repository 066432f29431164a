#include "depthcue/renderer/scene_rendering.hpp"

#include "depthcue/core/atomic_file.hpp"

#include <fmt/format.h>
#include <string_view>

namespace depthcue::renderer {

namespace fs = std::filesystem;

namespace {

// Quote and backslash only: the manifest's bytes stay those render-scene has always written.
std::string jsonEscape(std::string_view text) {
  std::string out;
  for (char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
    }
    out += c;
  }
  return out;
}

std::string glInfoJson(const GlInfo& info) {
  return fmt::format("{{\"vendor\": \"{}\", \"renderer\": \"{}\", \"version\": \"{}\"}}",
                     jsonEscape(info.vendor), jsonEscape(info.renderer), jsonEscape(info.version));
}

// The files writeFrameImages wrote; a light field's many views and framelets by their first.
std::vector<std::string> manifestFiles(const PresentedFrame& frame) {
  if (frame.lightField) {
    return {"views/view_000.png ...", "framelets/framelet_0.png ...",
            "simulated_design_viewer.png"};
  }
  if (frame.monitor) {
    return {"monitor.png"};
  }
  if (frame.stereo) {
    return {"left.png", "right.png", "composed.png"};
  }
  return {};
}

} // namespace

SceneRendering renderSceneThrough(const protocols::DisplayDescription& display,
                                  const stimuli::Scene& scene, const RenderOptions& options) {
  SceneRendering rendering;
  if (const auto* lightField = display.lightField()) {
    const auto box = sceneBoundingBox(scene);
    rendering.outOfRange =
        box ? projectorsOutOfRange(*lightField, *box) : std::vector<ProjectorRange>{};
    rendering.frame.lightField = renderLightField(*lightField, scene, options);
  } else if (const auto* monitor = display.monitor2d()) {
    rendering.frame.monitor = renderMonitor(*monitor, scene, options);
  } else if (const auto* stereo = display.stereoMonitor()) {
    rendering.frame.stereo = renderStereo(*stereo, scene, options);
  }
  return rendering;
}

void writeSceneManifest(const protocols::DisplayDescription& display,
                        const SceneRendering& rendering, const SceneManifest& manifest,
                        const fs::path& directory) {
  std::string fileList;
  for (const auto& f : manifestFiles(rendering.frame)) {
    fileList += fmt::format("{}\"{}\"", fileList.empty() ? "" : ", ", f);
  }
  const std::string rangeJson = rendering.outOfRange
                                    ? fmt::format(",\n  \"projectorsOutOfRange\": {}",
                                                  projectorIdsJson(*rendering.outOfRange))
                                    : std::string();
  depthcue::writeFileAtomically(
      directory / "manifest.json",
      fmt::format("{{\n  \"display\": \"{}\",\n  \"scene\": \"{}\",\n  \"digest\": \"{}\",\n"
                  "  \"digest_verified\": {},\n  \"gl\": {},\n  \"files\": [{}]{}\n}}\n",
                  jsonEscape(display.sourceName()), jsonEscape(manifest.scenePath),
                  manifest.digestHex, manifest.digestVerified, glInfoJson(manifest.gl), fileList,
                  rangeJson));
}

std::string projectorIdsJson(const std::vector<ProjectorRange>& ranges) {
  std::string ids;
  for (const auto& r : ranges) {
    ids += fmt::format("{}{}", ids.empty() ? "" : ", ", r.projector);
  }
  return "[" + ids + "]";
}

} // namespace depthcue::renderer

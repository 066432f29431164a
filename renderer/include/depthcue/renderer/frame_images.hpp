#pragma once

// One frame as a display shows it, and the image files that record it (render --trial, the
// session's --frames folder).

#include "depthcue/protocols/display_description.hpp"
#include "depthcue/renderer/display_renderer.hpp"
#include "depthcue/renderer/image.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace depthcue::renderer {

// One frame as the display would show it; exactly one member is set, by display kind.
struct PresentedFrame {
  std::optional<LightFieldFrame> lightField;
  std::optional<Image8> monitor;
  std::optional<StereoFrame> stereo;
};

// Writes a frame's images into `directory` (created): a light field gives views/ (every
// projector), framelets/ and simulated_design_viewer.png (what the design viewer sees, through
// the light field simulator); a 2D monitor monitor.png; a stereo monitor left.png, right.png,
// composed.png. Returns the files written, relative to `directory`. IoError where the folder
// cannot be created.
std::vector<std::string> writeFrameImages(const protocols::DisplayDescription& display,
                                          const PresentedFrame& frame,
                                          const std::filesystem::path& directory);

// A light field frame's views/ (view_000.png, ...) and framelets/ (framelet_0.png, ...) under
// `directory`, which must exist. Returns the files written, relative to `directory`.
std::vector<std::string> writeLightFieldViews(const LightFieldFrame& frame,
                                              const std::filesystem::path& directory);

} // namespace depthcue::renderer

#include "depthcue/renderer/frame_images.hpp"

#include "depthcue/core/error.hpp"
#include "depthcue/renderer/light_field_simulator.hpp"

#include <fmt/format.h>

namespace depthcue::renderer {

namespace fs = std::filesystem;

std::vector<std::string> writeFrameImages(const protocols::DisplayDescription& display,
                                          const PresentedFrame& frame, const fs::path& directory) {
  std::error_code ec;
  fs::create_directories(directory, ec);
  if (ec) {
    throw IoError(fmt::format("{}: cannot create folder: {}", directory.string(), ec.message()));
  }
  std::vector<std::string> files;
  if (frame.lightField) {
    const auto& lf = *frame.lightField;
    files = writeLightFieldViews(lf, directory);
    const protocols::LightFieldDisplay& d = *display.lightField();
    const glm::dvec3 eye(0.0, d.viewer.yMm, d.viewer.zMm);
    writePng(directory / "simulated_design_viewer.png",
             toImage8(simulateLightFieldView(d, lf.views, eye)));
    files.emplace_back("simulated_design_viewer.png");
  } else if (frame.monitor) {
    writePng(directory / "monitor.png", *frame.monitor);
    files.emplace_back("monitor.png");
  } else if (frame.stereo) {
    writePng(directory / "left.png", frame.stereo->left);
    writePng(directory / "right.png", frame.stereo->right);
    writePng(directory / "composed.png", frame.stereo->composed);
    files.insert(files.end(), {"left.png", "right.png", "composed.png"});
  }
  return files;
}

std::vector<std::string> writeLightFieldViews(const LightFieldFrame& frame,
                                              const fs::path& directory) {
  fs::create_directories(directory / "views");
  fs::create_directories(directory / "framelets");
  std::vector<std::string> files;
  for (std::size_t p = 0; p < frame.views.size(); ++p) {
    const std::string name = fmt::format("views/view_{:03d}.png", p);
    writePng(directory / name, frame.views[p]);
    files.push_back(name);
  }
  for (std::size_t f = 0; f < frame.framelets.size(); ++f) {
    const std::string name = fmt::format("framelets/framelet_{}.png", f);
    writePng(directory / name, frame.framelets[f]);
    files.push_back(name);
  }
  return files;
}

} // namespace depthcue::renderer

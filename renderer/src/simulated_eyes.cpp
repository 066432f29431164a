#include "depthcue/renderer/simulated_eyes.hpp"

#include "depthcue/renderer/display_renderer.hpp"

namespace depthcue::renderer {

namespace fs = std::filesystem;

SimulatedEyePair simulateEyePair(const protocols::LightFieldDisplay& display,
                                 std::span<const Image8> views, const glm::dvec3& centreMm,
                                 double eyeSeparationMm, const SimulatorOptions& options) {
  const glm::dvec3 halfSeparationMm(0.5 * eyeSeparationMm, 0.0, 0.0);
  SimulatedEyePair eyes;
  eyes.left =
      toImage8(simulateLightFieldView(display, views, centreMm - halfSeparationMm, options));
  eyes.right =
      toImage8(simulateLightFieldView(display, views, centreMm + halfSeparationMm, options));
  eyes.anaglyph = composeStereo(eyes.left, eyes.right, protocols::StereoOutput::AnaglyphRedCyan);
  return eyes;
}

EyePairFiles eyePairFiles(const fs::path& anaglyphPng) {
  const std::string stem = (anaglyphPng.parent_path() / anaglyphPng.stem()).string();
  return {stem + "-left.png", stem + "-right.png", anaglyphPng};
}

EyePairFiles writeEyePair(const SimulatedEyePair& eyes, const fs::path& anaglyphPng) {
  const EyePairFiles files = eyePairFiles(anaglyphPng);
  writePng(files.left, eyes.left);
  writePng(files.right, eyes.right);
  writePng(files.anaglyph, eyes.anaglyph);
  return files;
}

} // namespace depthcue::renderer

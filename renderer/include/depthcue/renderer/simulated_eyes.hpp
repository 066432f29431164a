#pragma once

// What one eye, or a pair of eyes, sees of a light field frame through the viewer simulator
// (`depthcue display simulate`), as 8-bit images and PNG files.

#include "depthcue/protocols/display_description.hpp"
#include "depthcue/renderer/image.hpp"
#include "depthcue/renderer/light_field_simulator.hpp"

#include <filesystem>
#include <glm/vec3.hpp>
#include <span>

namespace depthcue::renderer {

// Two eyes at `centreMm` -/+ half the separation along x, and their red-cyan anaglyph.
struct SimulatedEyePair {
  Image8 left;
  Image8 right;
  Image8 anaglyph;
};

SimulatedEyePair simulateEyePair(const protocols::LightFieldDisplay& display,
                                 std::span<const Image8> views, const glm::dvec3& centreMm,
                                 double eyeSeparationMm, const SimulatorOptions& options);

// Where writeEyePair puts each image for the anaglyph FILE.png: FILE-left.png, FILE-right.png.
struct EyePairFiles {
  std::filesystem::path left;
  std::filesystem::path right;
  std::filesystem::path anaglyph;
};

EyePairFiles eyePairFiles(const std::filesystem::path& anaglyphPng);

// Writes the left, right and anaglyph images, in that order, to eyePairFiles(anaglyphPng).
EyePairFiles writeEyePair(const SimulatedEyePair& eyes, const std::filesystem::path& anaglyphPng);

} // namespace depthcue::renderer

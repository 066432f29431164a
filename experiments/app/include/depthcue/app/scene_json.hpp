#pragma once

// Reading the scene JSON that `depthcue stimulus ...` writes (stimuli::sceneJson) back into a
// stimuli::Scene, for re-rendering. nlohmann::json parses; this file checks every field.

#include "depthcue/stimuli/scene.hpp"

#include <filesystem>
#include <string>

namespace depthcue::app {

struct LoadedScene {
  stimuli::Scene scene;
  std::string digestInFile;             // the file's "digest" field, empty when absent
  bool digestVerified = false;          // content re-hashed to the same digest
  std::size_t volumesWithoutVoxels = 0; // volumes the JSON lists by shape only
};

// Accepts a scene object, or an object with a "scene" member holding one. Throws InputError
// `FILE:LINE: field 'polylines[2].pointsMm': ...` for anything malformed, and when the file's
// digest disagrees with its content (a scene without volumes re-hashes exactly).
LoadedScene readSceneJson(const std::filesystem::path& path);

} // namespace depthcue::app

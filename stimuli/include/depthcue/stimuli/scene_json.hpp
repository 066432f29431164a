#pragma once

// A scene's geometry as JSON, both ways: sceneJson writes what `depthcue stimulus ...
// --scene-out` saves, readSceneJson reads it back into a Scene for re-rendering (nlohmann::json
// parses; the reader checks every field).

#include "depthcue/stimuli/scene.hpp"

#include <cstddef>
#include <filesystem>
#include <string>

namespace depthcue::stimuli {

// JSON of a scene's geometry (polylines, boxes, rectangles, markers; volumes by dims and
// spacing only) with its digest.
std::string sceneJson(const Scene& scene);

struct LoadedScene {
  Scene scene;
  std::string digestInFile;             // the file's "digest" field, empty when absent
  bool digestVerified = false;          // content re-hashed to the same digest
  std::size_t volumesWithoutVoxels = 0; // volumes the JSON lists by shape only
};

// Accepts a scene object, or an object with a "scene" member holding one. Throws InputError
// `FILE: field 'polylines[2].pointsMm': ...` (`FILE:LINE: not valid JSON: ...` where it does
// not parse) for anything malformed, and when the file's digest disagrees with its content (a
// scene without volumes re-hashes exactly); IoError when the file cannot be opened.
LoadedScene readSceneJson(const std::filesystem::path& path);

} // namespace depthcue::stimuli

#pragma once

// Private to the stimulus writers: how numbers, vectors, colours and voxel types are spelled
// in the JSON and NRRD files they write, and one JSON array layout.

#include "depthcue/stimuli/scene.hpp"

#include <fmt/format.h>
#include <string>
#include <string_view>
#include <vector>

namespace depthcue::stimuli::format {

// Shortest round-trip decimal (fmt's default), identical on every platform.
inline std::string number(double v) {
  return fmt::format("{}", v);
}

inline std::string vec3Json(const glm::dvec3& v) {
  return fmt::format("[{}, {}, {}]", number(v.x), number(v.y), number(v.z));
}

inline std::string colourJson(const glm::vec4& c) {
  return fmt::format("[{}, {}, {}, {}]", c.r, c.g, c.b, c.a);
}

// NRRD's name of a voxel type, also used for a volume's "type" in the scene JSON.
inline const char* nrrdType(VoxelType type) {
  switch (type) {
  case VoxelType::UInt8:
    return "uint8";
  case VoxelType::UInt16:
    return "uint16";
  case VoxelType::Float32:
    return "float";
  }
  return "uint8";
}

// `  "key": [` then each item on a line of its own, indented by four, then `  ]` and a comma
// unless the array is the object's last member ("[]" when empty).
template <typename T, typename Item>
std::string jsonArray(std::string_view key, const std::vector<T>& items, Item&& item, bool last) {
  std::string out = fmt::format("  \"{}\": [", key);
  for (std::size_t i = 0; i < items.size(); ++i) {
    out += fmt::format("{}\n    {}", i == 0 ? "" : ",", item(items[i]));
  }
  out += items.empty() ? "]" : "\n  ]";
  out += last ? "\n" : ",\n";
  return out;
}

} // namespace depthcue::stimuli::format

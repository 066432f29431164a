#include "depthcue/stimuli/nested_shells_volume.hpp"

#include "depthcue/core/error.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fmt/format.h>
#include <glm/geometric.hpp>

namespace depthcue::stimuli {

VolumeData nestedShellsVolume(int edgeVoxels) {
  if (edgeVoxels < 8 || edgeVoxels > 1024) {
    throw DomainError(
        fmt::format("nested shells volume: edge of {} voxels is outside [8, 1024]", edgeVoxels));
  }
  const int n = edgeVoxels;
  VolumeData v;
  v.dims = glm::uvec3(static_cast<unsigned>(n));
  std::vector<std::uint8_t> voxels(v.voxelCount(), 0);
  std::size_t i = 0;
  for (int z = 0; z < n; ++z) {
    for (int y = 0; y < n; ++y) {
      for (int x = 0; x < n; ++x, ++i) {
        const glm::dvec3 p = (glm::dvec3(x, y, z) + 0.5) / static_cast<double>(n) - 0.5;
        // The axes squeezed differently, so the shells are ellipsoids, not spheres.
        const double r = glm::length(p * glm::dvec3(1.0, 1.2, 1.4));
        const double shell = std::exp(-std::pow((r - 0.38) / 0.02, 2.0));
        const double core =
            r < 0.3 ? 0.35 + 0.15 * std::sin(40.0 * p.x) * std::sin(30.0 * p.y) : 0.0;
        voxels[i] =
            static_cast<std::uint8_t>(std::clamp(255.0 * std::max(shell, core), 0.0, 255.0));
      }
    }
  }
  v.voxels = std::move(voxels);
  return v;
}

} // namespace depthcue::stimuli

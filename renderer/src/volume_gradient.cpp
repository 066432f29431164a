#include "depthcue/renderer/volume_gradient.hpp"

namespace depthcue::renderer {

void gradientSlice(const stimuli::VolumeData& volume, const ValueMapping& mapping, int z,
                   std::vector<glm::vec3>& out) {
  const int nx = static_cast<int>(volume.dims.x);
  const int ny = static_cast<int>(volume.dims.y);
  const int nz = static_cast<int>(volume.dims.z);
  out.resize(static_cast<std::size_t>(nx) * ny);
  std::visit(
      [&](const auto& data) {
        auto at = [&](int x, int y, int zz) {
          return mapping.normalise(
              data[static_cast<std::size_t>(x) +
                   static_cast<std::size_t>(nx) *
                       (static_cast<std::size_t>(y) + static_cast<std::size_t>(ny) * zz)]);
        };
        const int z0 = z > 0 ? z - 1 : z;
        const int z1 = z + 1 < nz ? z + 1 : z;
        for (int y = 0; y < ny; ++y) {
          const int y0 = y > 0 ? y - 1 : y;
          const int y1 = y + 1 < ny ? y + 1 : y;
          for (int x = 0; x < nx; ++x) {
            const int x0 = x > 0 ? x - 1 : x;
            const int x1 = x + 1 < nx ? x + 1 : x;
            const glm::dvec3 g(
                x1 > x0 ? (at(x1, y, z) - at(x0, y, z)) / ((x1 - x0) * volume.spacingMm.x) : 0.0,
                y1 > y0 ? (at(x, y1, z) - at(x, y0, z)) / ((y1 - y0) * volume.spacingMm.y) : 0.0,
                z1 > z0 ? (at(x, y, z1) - at(x, y, z0)) / ((z1 - z0) * volume.spacingMm.z) : 0.0);
            out[static_cast<std::size_t>(x) + static_cast<std::size_t>(nx) * y] = glm::vec3(g);
          }
        }
      },
      volume.voxels);
}

} // namespace depthcue::renderer

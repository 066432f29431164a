#include "depthcue/renderer/volume_values.hpp"

#include "depthcue/core/error.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace depthcue::renderer {

ValueMapping valueMappingOf(const stimuli::VolumeData& volume) {
  switch (volume.type()) {
  case stimuli::VoxelType::UInt8:
    return {1.0 / 255.0, 0.0};
  case stimuli::VoxelType::UInt16:
    return {1.0 / 65535.0, 0.0};
  case stimuli::VoxelType::Float32:
    break;
  }
  const auto& data = std::get<std::vector<float>>(volume.voxels);
  double low = 0.0;
  double high = 1.0;
  for (const float v : data) {
    low = std::min(low, static_cast<double>(v));
    high = std::max(high, static_cast<double>(v));
  }
  return {1.0 / (high - low), -low / (high - low)};
}

double normalisedVoxel(const stimuli::VolumeData& volume, const ValueMapping& mapping,
                       std::size_t index) {
  return std::visit([&](const auto& data) { return mapping.normalise(data[index]); },
                    volume.voxels);
}

void validateVolume(const stimuli::VolumeData& volume) {
  if (volume.dims.x == 0 || volume.dims.y == 0 || volume.dims.z == 0) {
    throw InputError(fmt::format("volume: dimensions {}x{}x{} must all be positive", volume.dims.x,
                                 volume.dims.y, volume.dims.z));
  }
  const std::size_t stored = std::visit([](const auto& d) { return d.size(); }, volume.voxels);
  if (stored != volume.voxelCount()) {
    throw InputError(fmt::format("volume: {} voxels stored for dimensions {}x{}x{} ({} expected)",
                                 stored, volume.dims.x, volume.dims.y, volume.dims.z,
                                 volume.voxelCount()));
  }
  for (int a = 0; a < 3; ++a) {
    if (!(volume.spacingMm[a] > 0.0) || !std::isfinite(volume.spacingMm[a])) {
      throw InputError(
          fmt::format("volume: spacing {} along {} must be > 0", volume.spacingMm[a], "xyz"[a]));
    }
  }
  if (const auto* f = std::get_if<std::vector<float>>(&volume.voxels)) {
    for (const float v : *f) {
      if (!std::isfinite(v)) {
        throw InputError("volume: float voxels must be finite (found NaN or infinity)");
      }
    }
  }
}

} // namespace depthcue::renderer

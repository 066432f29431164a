#include "depthcue/stimuli/cylinder_volume.hpp"

#include "depthcue/core/error.hpp"
#include "depthcue/core/random.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace depthcue::stimuli {

const char* rotationDirectionName(RotationDirection direction) {
  return direction == RotationDirection::Left ? "left" : "right";
}

glm::dvec3 cylinderNoiseOffset(std::uint64_t seed) {
  Random rng(deriveStreamSeed(seed, kCylinderNoiseStream));
  const double ox = 256.0 * rng.uniform();
  const double oy = 256.0 * rng.uniform();
  const double oz = 256.0 * rng.uniform();
  return {ox, oy, oz};
}

RotationDirection cylinderDirection(std::uint64_t seed) {
  Random rng(deriveStreamSeed(seed, kCylinderDirectionStream));
  return rng.below(2) == 0 ? RotationDirection::Left : RotationDirection::Right;
}

void validate(const CylinderParams& params) {
  const auto fail = [](const std::string& what) {
    throw InputError(fmt::format("cylinder volume: {}", what));
  };
  if (params.size < 8 || params.size > 512) {
    fail(fmt::format("size {} is outside 8..512", params.size));
  }
  if (!(params.radius > 0.0 && params.radius <= 0.5)) {
    fail(fmt::format("radius {} must be in (0, 0.5] (a fraction of the grid's edge)",
                     params.radius));
  }
  if (!(params.height > 0.0 && params.height <= 1.0)) {
    fail(fmt::format("height {} must be in (0, 1] (a fraction of the grid's edge)", params.height));
  }
  const double axisLength2 =
      params.axis.x * params.axis.x + params.axis.y * params.axis.y + params.axis.z * params.axis.z;
  if (!(axisLength2 > 0.0) || !std::isfinite(axisLength2)) {
    fail("axis must be a non-zero vector");
  }
  if (!(params.frequency > 0.0) || !std::isfinite(params.frequency)) {
    fail(fmt::format("frequency {} must be > 0", params.frequency));
  }
  if (params.fractal.octaves < 1 || params.fractal.octaves > 16) {
    fail(fmt::format("octaves {} is outside 1..16", params.fractal.octaves));
  }
  if (!(params.fractal.lacunarity > 0.0) || !std::isfinite(params.fractal.lacunarity)) {
    fail(fmt::format("lacunarity {} must be > 0", params.fractal.lacunarity));
  }
  if (!(params.fractal.gain > 0.0) || !std::isfinite(params.fractal.gain)) {
    fail(fmt::format("gain {} must be > 0", params.fractal.gain));
  }
  if (!(params.contrast >= 0.0) || !std::isfinite(params.contrast)) {
    fail(fmt::format("contrast {} must be ≥ 0", params.contrast));
  }
  if (!(params.edgeMm > 0.0) || !std::isfinite(params.edgeMm)) {
    fail(fmt::format("edge {} mm must be > 0", params.edgeMm));
  }
}

namespace {

template <typename T>
T quantise(double value);

template <>
std::uint8_t quantise<std::uint8_t>(double value) {
  return static_cast<std::uint8_t>(value * 255.0 + 0.5);
}
template <>
std::uint16_t quantise<std::uint16_t>(double value) {
  return static_cast<std::uint16_t>(value * 65535.0 + 0.5);
}
template <>
float quantise<float>(double value) {
  return static_cast<float>(value);
}

template <typename T>
std::vector<T> fill(const CylinderParams& params) {
  const int n = params.size;
  const auto count = static_cast<std::size_t>(n) * static_cast<std::size_t>(n) * n;
  std::vector<T> voxels(count, T{0});

  // Only +, −, ×, ÷ and sqrt (correctly rounded) shape the grid, so it is bit-identical
  // everywhere.
  const glm::dvec3 a = params.axis;
  const double axisLength = std::sqrt(a.x * a.x + a.y * a.y + a.z * a.z);
  const glm::dvec3 axis = a / axisLength;
  const double r2 = params.radius * params.radius;
  const double halfHeight = 0.5 * params.height;
  const glm::dvec3 offset = cylinderNoiseOffset(params.seed);
  const double amplitude = fractalAmplitude(params.fractal);
  const double scale = 0.5 * params.contrast / amplitude;
  const double inv = 1.0 / static_cast<double>(n);

  // Per-index unit coordinates, computed once.
  std::vector<double> unit(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    unit[static_cast<std::size_t>(i)] = (static_cast<double>(i) + 0.5) * inv;
  }
  std::size_t index = 0;
  for (int k = 0; k < n; ++k) {
    const double cz = unit[static_cast<std::size_t>(k)] - 0.5;
    const double qz = params.frequency * unit[static_cast<std::size_t>(k)] + offset.z;
    for (int j = 0; j < n; ++j) {
      const double cy = unit[static_cast<std::size_t>(j)] - 0.5;
      const double qy = params.frequency * unit[static_cast<std::size_t>(j)] + offset.y;
      for (int i = 0; i < n; ++i, ++index) {
        const double cx = unit[static_cast<std::size_t>(i)] - 0.5;
        const double along = cx * axis.x + cy * axis.y + cz * axis.z;
        if (along > halfHeight || along < -halfHeight) {
          continue;
        }
        const double radial2 = cx * cx + cy * cy + cz * cz - along * along;
        if (radial2 > r2) {
          continue;
        }
        const double qx = params.frequency * unit[static_cast<std::size_t>(i)] + offset.x;
        const double f = fractalNoise(qx, qy, qz, params.fractal);
        const double value = std::clamp(0.5 + scale * f, 0.0, 1.0);
        voxels[index] = quantise<T>(value);
      }
    }
  }
  return voxels;
}

} // namespace

VolumeData generateCylinderVolume(const CylinderParams& params) {
  validate(params);
  VolumeData volume;
  const auto n = static_cast<std::uint32_t>(params.size);
  volume.dims = {n, n, n};
  const double spacing = params.edgeMm / static_cast<double>(params.size);
  volume.spacingMm = {spacing, spacing, spacing};
  switch (params.voxelType) {
  case VoxelType::UInt8:
    volume.voxels = fill<std::uint8_t>(params);
    break;
  case VoxelType::UInt16:
    volume.voxels = fill<std::uint16_t>(params);
    break;
  case VoxelType::Float32:
    volume.voxels = fill<float>(params);
    break;
  }
  return volume;
}

CylinderStimulus makeCylinderStimulus(const CylinderParams& params, double speedDegPerS) {
  if (!(speedDegPerS >= 0.0) || !std::isfinite(speedDegPerS)) {
    throw InputError(fmt::format("cylinder volume: speed {} deg/s must be ≥ 0", speedDegPerS));
  }
  CylinderStimulus stimulus;
  stimulus.direction = cylinderDirection(params.seed);
  stimulus.scene.kind = "cylinder";
  VolumeInstance instance;
  instance.volume = generateCylinderVolume(params);
  const double length = std::sqrt(params.axis.x * params.axis.x + params.axis.y * params.axis.y +
                                  params.axis.z * params.axis.z);
  instance.spinAxis = params.axis / length;
  instance.spinDegPerS =
      stimulus.direction == RotationDirection::Right ? speedDegPerS : -speedDegPerS;
  stimulus.scene.volumes.push_back(std::move(instance));
  return stimulus;
}

} // namespace depthcue::stimuli

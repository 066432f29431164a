#pragma once

// The rotating-cylinder stimulus (experiment 1): a cubic volume holding Perlin noise scaled to
// [0, 1] inside a cylinder and exactly 0 outside, which spins left or right about its axis.

#include "depthcue/stimuli/perlin_noise.hpp"
#include "depthcue/stimuli/scene.hpp"

#include <cstdint>

namespace depthcue::stimuli {

// Grid coordinates: voxel (i, j, k) has its centre at c = ((i, j, k) + 0.5) / n − 0.5, inside
// the cube [−0.5, 0.5]³; radius and height are fractions of the cube's edge.
struct CylinderParams {
  int size = 128;                         // n: the grid is n³, 8 ≤ n ≤ 512
  double radius = 0.4;                    // cylinder radius, fraction of the edge, (0, 0.5]
  double height = 0.8;                    // cylinder length along its axis, fraction of the edge
  glm::dvec3 axis{0.0, 1.0, 0.0};         // axis through the centre (normalised here; default up)
  double frequency = 8.0;                 // noise lattice cells across one edge
  FractalParams fractal{};                // octaves, lacunarity, gain
  double contrast = 1.0;                  // value = clamp(0.5 + 0.5·contrast·f/A, 0, 1)
  VoxelType voxelType = VoxelType::UInt8; // UInt8 (value·255, rounded), UInt16, Float32
  double edgeMm = 100.0;                  // physical edge of the cube: spacing = edgeMm / n
  std::uint64_t seed = 0;
};

enum class RotationDirection { Left, Right };
// "Right": a positive (right-handed) rotation about the cylinder's axis; for the default axis
// +y (up) the near side, facing the viewer at +z, moves to the viewer's right.
const char* rotationDirectionName(RotationDirection direction);

// How the seed enters: the noise is sampled at q = frequency·c' + o, c' = c + 0.5 ∈ [0, 1]³,
// with the domain offset o = 256·(u₀, u₁, u₂), u drawn from
// Random(deriveStreamSeed(seed, kCylinderNoiseStream)).uniform() (the noise has period 256,
// so the offset reaches every part of its domain); the direction is
// Random(deriveStreamSeed(seed, kCylinderDirectionStream)).below(2) (0 = left, 1 = right).
inline constexpr std::uint64_t kCylinderNoiseStream = 0x63796C2D6E6F6973ULL;     // "cyl-nois"
inline constexpr std::uint64_t kCylinderDirectionStream = 0x63796C2D64697263ULL; // "cyl-dirc"

glm::dvec3 cylinderNoiseOffset(std::uint64_t seed);
RotationDirection cylinderDirection(std::uint64_t seed);

// Throws InputError naming the parameter for any value out of range.
void validate(const CylinderParams& params);

// The volume alone (dims n³, spacing edgeMm/n).
VolumeData generateCylinderVolume(const CylinderParams& params);

struct CylinderStimulus {
  Scene scene; // one VolumeInstance at the screen centre, spinning ±speedDegPerS about its axis
  RotationDirection direction = RotationDirection::Left;
};
CylinderStimulus makeCylinderStimulus(const CylinderParams& params, double speedDegPerS);

} // namespace depthcue::stimuli

#include "depthcue/core/error.hpp"
#include "depthcue/core/random.hpp"
#include "depthcue/stimuli/cylinder_volume.hpp"
#include "depthcue/stimuli/digest.hpp"

#include <catch2/catch.hpp>

using namespace depthcue::stimuli;

namespace {

// Distance of grid point c (centred coordinates) from the cylinder surface, by a different
// route than the generator's: for the axis along a coordinate axis, radial distance is just
// the other two coordinates.
struct Classification {
  bool clearlyInside;
  bool clearlyOutside;
};

Classification classifyVertical(double cx, double cy, double cz, double radius, double height) {
  const double radial = std::sqrt(cx * cx + cz * cz);
  const double along = std::fabs(cy);
  const double eps = 1e-9;
  return {radial < radius - eps && along<0.5 * height - eps, radial> radius + eps ||
          along > 0.5 * height + eps};
}

const std::vector<float>& floats(const VolumeData& v) {
  return std::get<std::vector<float>>(v.voxels);
}

} // namespace

TEST_CASE("the cylinder holds scaled noise inside and exactly 0 outside") {
  CylinderParams params;
  params.size = 24;
  params.seed = 42;
  params.voxelType = VoxelType::Float32;
  params.contrast = 0.9; // keeps every value inside (0, 1) so none is clamped to 0
  const VolumeData volume = generateCylinderVolume(params);
  REQUIRE(volume.dims == glm::u32vec3(24, 24, 24));
  CHECK(volume.spacingMm.x == Approx(100.0 / 24));
  const auto& v = floats(volume);
  REQUIRE(v.size() == 24u * 24u * 24u);

  // The documented noise domain: q = frequency·(i + 0.5)/n + 256·u_k.
  depthcue::Random rng(depthcue::deriveStreamSeed(42, kCylinderNoiseStream));
  const double ox = 256.0 * rng.uniform();
  const double oy = 256.0 * rng.uniform();
  const double oz = 256.0 * rng.uniform();
  int inside = 0;
  for (int k = 0; k < 24; ++k) {
    for (int j = 0; j < 24; ++j) {
      for (int i = 0; i < 24; ++i) {
        const double ux = (i + 0.5) / 24, uy = (j + 0.5) / 24, uz = (k + 0.5) / 24;
        const auto c = classifyVertical(ux - 0.5, uy - 0.5, uz - 0.5, 0.4, 0.8);
        const float value = v[static_cast<std::size_t>(i + 24 * (j + 24 * k))];
        if (c.clearlyOutside) {
          REQUIRE(value == 0.0f);
        } else if (c.clearlyInside) {
          ++inside;
          const double n = perlinNoise(8.0 * ux + ox, 8.0 * uy + oy, 8.0 * uz + oz);
          REQUIRE(value == Approx(0.5 + 0.5 * 0.9 * n).margin(1e-6));
          REQUIRE(value > 0.0f);
          REQUIRE(value < 1.0f);
        }
      }
    }
  }
  // π r² h of the cube: 0.16π·0.8 ≈ 0.402 of 13824 voxels.
  CHECK(inside == Approx(0.402 * 13824).epsilon(0.05));
}

TEST_CASE("8-bit voxels are the float values times 255, rounded") {
  CylinderParams params;
  params.size = 16;
  params.seed = 5;
  params.fractal.octaves = 3;
  params.contrast = 2.0;
  const VolumeData bytes = generateCylinderVolume(params);
  params.voxelType = VoxelType::Float32;
  const VolumeData reals = generateCylinderVolume(params);
  const auto& b = std::get<std::vector<std::uint8_t>>(bytes.voxels);
  const auto& f = floats(reals);
  REQUIRE(b.size() == f.size());
  for (std::size_t i = 0; i < b.size(); ++i) {
    REQUIRE(std::abs(static_cast<double>(b[i]) - 255.0 * f[i]) <= 0.5 + 1e-4);
  }
  // Contrast 2 saturates some voxels at both ends.
  CHECK(std::count(b.begin(), b.end(), std::uint8_t{255}) > 0);
}

TEST_CASE("a horizontal axis lays the cylinder along x") {
  CylinderParams params;
  params.size = 20;
  params.voxelType = VoxelType::Float32;
  params.contrast = 0.9; // no voxel inside is clamped to 0
  const auto vertical = floats(generateCylinderVolume(params));
  params.axis = {3.0, 0.0, 0.0}; // normalised by the generator
  const auto alongX = floats(generateCylinderVolume(params));
  const auto at = [](const std::vector<float>& v, int i, int j, int k) {
    return v[static_cast<std::size_t>(i + 20 * (j + 20 * k))];
  };
  // Voxel centres at (i + 0.5)/20 − 0.5. (17, 10, 17) = (0.375, 0.025, 0.375): radial 0.376
  // from the x axis and 0.375 along it (inside); radial 0.530 from the y axis (outside).
  CHECK(at(alongX, 17, 10, 17) > 0.0f);
  CHECK(at(vertical, 17, 10, 17) == 0.0f);
  // (1, 10, 10): x = −0.425, beyond the x cylinder's end cap at −0.4.
  CHECK(at(alongX, 1, 10, 10) == 0.0f);
  CHECK(at(alongX, 2, 10, 10) > 0.0f);
  // (10, 1, 10): 0.425 from the x axis.
  CHECK(at(alongX, 10, 1, 10) == 0.0f);
}

TEST_CASE("the same seed gives the same volume and digest, another seed another") {
  CylinderParams params;
  params.size = 32;
  params.seed = 7;
  const std::uint64_t first = volumeDigest(generateCylinderVolume(params));
  CHECK(volumeDigest(generateCylinderVolume(params)) == first);
  params.seed = 8;
  CHECK(volumeDigest(generateCylinderVolume(params)) != first);
  // Golden value: the stimulus must never change silently.
  params.seed = 7;
  const CylinderStimulus s = makeCylinderStimulus(params, 90.0);
  CHECK(digestHex(sceneDigest(s.scene)) == "165ee5afb15c8157");
  CHECK(digestHex(first) == "99a81def2f9e5270");
}

TEST_CASE("the rotation direction comes from the seed and sets the spin's sign") {
  int right = 0;
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    depthcue::Random rng(depthcue::deriveStreamSeed(seed, kCylinderDirectionStream));
    const RotationDirection expected =
        rng.below(2) == 0 ? RotationDirection::Left : RotationDirection::Right;
    REQUIRE(cylinderDirection(seed) == expected);
    right += expected == RotationDirection::Right ? 1 : 0;
  }
  CHECK(right > 70);
  CHECK(right < 130);
  CylinderParams params;
  params.size = 8;
  for (std::uint64_t seed = 0; seed < 4; ++seed) {
    params.seed = seed;
    const CylinderStimulus s = makeCylinderStimulus(params, 45.0);
    CHECK(s.scene.volumes.at(0).spinDegPerS ==
          (s.direction == RotationDirection::Right ? 45.0 : -45.0));
    CHECK(s.scene.volumes.at(0).spinAxis == glm::dvec3(0, 1, 0));
  }
}

TEST_CASE("impossible cylinder parameters are rejected with the parameter named") {
  CylinderParams params;
  params.size = 7;
  CHECK_THROWS_WITH(generateCylinderVolume(params), "cylinder volume: size 7 is outside 8..512");
  params.size = 513;
  CHECK_THROWS_WITH(generateCylinderVolume(params), "cylinder volume: size 513 is outside 8..512");
  params.size = -5;
  CHECK_THROWS_AS(generateCylinderVolume(params), depthcue::InputError);
  params.size = 16;
  params.radius = -0.1;
  CHECK_THROWS_WITH(generateCylinderVolume(params),
                    "cylinder volume: radius -0.1 must be in (0, 0.5] (a fraction of the "
                    "grid's edge)");
  params.radius = 0.4;
  params.axis = {0, 0, 0};
  CHECK_THROWS_WITH(generateCylinderVolume(params),
                    "cylinder volume: axis must be a non-zero vector");
  params.axis = {0, 1, 0};
  params.fractal.octaves = 0;
  CHECK_THROWS_WITH(generateCylinderVolume(params), "cylinder volume: octaves 0 is outside 1..16");
}

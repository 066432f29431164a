// The synthetic bench volume, the rectangle pair's JSON and the voxels' memory size.
#include "depthcue/core/error.hpp"
#include "depthcue/stimuli/digest.hpp"
#include "depthcue/stimuli/export.hpp"
#include "depthcue/stimuli/nested_shells_volume.hpp"
#include "depthcue/stimuli/rectangle_pair.hpp"
#include "depthcue/stimuli/volume_loader.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <fmt/format.h>

using namespace depthcue;
using namespace depthcue::stimuli;

TEST_CASE("the nested shells volume is mostly empty around a lit shell and core") {
  const VolumeData v = nestedShellsVolume(32);
  CHECK(v.dims == glm::u32vec3(32));
  CHECK(v.type() == VoxelType::UInt8);
  const auto& voxels = std::get<std::vector<std::uint8_t>>(v.voxels);
  REQUIRE(voxels.size() == 32u * 32u * 32u);
  const auto at = [&](unsigned x, unsigned y, unsigned z) { return voxels[x + 32 * (y + 32 * z)]; };
  CHECK(at(0, 0, 0) == 0);   // the corner is outside every shell
  CHECK(at(16, 16, 16) > 0); // the core
  const auto empty = std::count(voxels.begin(), voxels.end(), std::uint8_t{0});
  CHECK(static_cast<double>(empty) > 0.5 * static_cast<double>(voxels.size()));
  // No seed: the same edge gives the same voxels.
  CHECK(std::get<std::vector<std::uint8_t>>(nestedShellsVolume(32).voxels) == voxels);
}

TEST_CASE("the nested shells volume refuses an edge outside 8 to 1024 voxels") {
  CHECK_THROWS_AS(nestedShellsVolume(7), DomainError);
  CHECK_THROWS_AS(nestedShellsVolume(1025), DomainError);
  CHECK(nestedShellsVolume(8).voxelCount() == 512);
}

TEST_CASE("a rectangle pair's JSON holds its digest, sides and both rectangles") {
  RectanglePairParams params;
  params.baseSizeMm = 30.0;
  params.viewingDistanceMm = 600.0;
  params.depthMm = 20.0;
  params.seed = 3;
  const RectanglePair pair = makeRectanglePair(params);
  const std::string json = rectanglePairJson(pair, params);
  CHECK(json.starts_with("{\n  \"kind\": \"rectangles\",\n"));
  CHECK(json.ends_with("\n}\n"));
  CHECK(json.find(fmt::format("\"digest\": \"{}\"", digestHex(sceneDigest(pair.scene)))) !=
        std::string::npos);
  CHECK(json.find("\"seed\": 3,") != std::string::npos);
  CHECK(json.find(fmt::format("\"front\": \"{}\"", sideName(pair.frontSide))) != std::string::npos);
  CHECK(json.find("\"compensated\": true") != std::string::npos);
  const Rectangle& left = pair.scene.rectangles[0];
  CHECK(json.find(fmt::format("\"left\": {{\"centreMm\": [{}, {}, {}], \"widthMm\": {}",
                              left.centreMm.x, left.centreMm.y, left.centreMm.z, left.widthMm)) !=
        std::string::npos);
  CHECK(json.find(fmt::format("\"gapMm\": {}", pair.gapMm)) != std::string::npos);
}

TEST_CASE("voxels take 1, 2 or 4 bytes each in memory") {
  VolumeData v;
  v.dims = {2, 3, 4};
  v.voxels = std::vector<std::uint8_t>(24);
  CHECK(voxelMemoryBytes(v) == 24);
  v.voxels = std::vector<std::uint16_t>(24);
  CHECK(voxelMemoryBytes(v) == 48);
  v.voxels = std::vector<float>(24);
  CHECK(voxelMemoryBytes(v) == 96);
}

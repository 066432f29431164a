// The loaders against the real scans in ../shared/data/volumes, checked by reading the files'
// bytes here with plain std::ifstream (and zlib's one-shot inflate) instead of the loaders.

#include "depthcue/stimuli/volume_loader.hpp"

#include <catch2/catch.hpp>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>
#include <zlib.h>

using namespace depthcue::stimuli;
namespace fs = std::filesystem;

namespace {

fs::path volumesDir() {
  return fs::path(DEPTHCUE_SHARED_DATA_DIR) / "volumes";
}

bool haveData(const fs::path& file) {
  if (fs::exists(file)) {
    return true;
  }
  WARN("skipped: " << file.string()
                   << " is missing (the shared data folder sits beside the "
                      "clone)");
  return false;
}

std::string fileBytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  REQUIRE(in);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

const std::vector<std::uint8_t>& bytes(const VolumeData& v) {
  return std::get<std::vector<std::uint8_t>>(v.voxels);
}

} // namespace

TEST_CASE("the CT head in multi-file NRRD form loads as int16 offset into uint16") {
  const fs::path header = volumesDir() / "headsq" / "quarter.nhdr";
  if (!haveData(header)) {
    return;
  }
  const LoadedVolume loaded = loadVolumeFile(header);
  const VolumeData& volume = loaded.volume;
  REQUIRE(volume.dims == glm::u32vec3(64, 64, 93));
  CHECK(volume.spacingMm.x == 3.2);
  CHECK(volume.spacingMm.y == 3.2);
  CHECK(volume.spacingMm.z == 1.5);
  REQUIRE(volume.type() == VoxelType::UInt16);
  CHECK(loaded.info.format == "nrrd");
  CHECK(loaded.info.fileValueType == "int16");
  CHECK(loaded.info.valueOffset == -32768.0);
  const auto& voxels = std::get<std::vector<std::uint16_t>>(volume.voxels);
  REQUIRE(voxels.size() == 64u * 64u * 93u);

  // Slice k is file quarter.(k+1), little-endian int16 with x fastest.
  int lo = 1 << 20;
  int hi = -(1 << 20);
  for (int k = 0; k < 93; ++k) {
    const std::string slice =
        fileBytes(volumesDir() / "headsq" / ("quarter." + std::to_string(k + 1)));
    REQUIRE(slice.size() == 64u * 64u * 2u);
    for (int i = 0; i < 64 * 64; ++i) {
      const auto b0 = static_cast<unsigned char>(slice[static_cast<std::size_t>(2 * i)]);
      const auto b1 = static_cast<unsigned char>(slice[static_cast<std::size_t>(2 * i + 1)]);
      const int value = static_cast<std::int16_t>(static_cast<std::uint16_t>(b0 | (b1 << 8)));
      lo = std::min(lo, value);
      hi = std::max(hi, value);
      const std::size_t index = static_cast<std::size_t>(i) + 64u * 64u * static_cast<unsigned>(k);
      if (k % 23 == 0 || i % 997 == 0) { // a spread of spot checks, all slices touched
        REQUIRE(static_cast<int>(voxels[index]) - 32768 == value);
      }
    }
  }
  CHECK(loaded.info.minValue == lo);
  CHECK(loaded.info.maxValue == hi);
  CHECK(hi > lo);
}

TEST_CASE("the 256^3 embryo scan loads from its gzip-encoded attached NRRD") {
  const fs::path file = volumesDir() / "embryo.nrrd";
  if (!haveData(file)) {
    return;
  }
  const VolumeData volume = loadVolume(file);
  REQUIRE(volume.dims == glm::u32vec3(256, 256, 256));
  CHECK(volume.spacingMm == glm::dvec3(1.0, 1.0, 1.0));
  REQUIRE(volume.type() == VoxelType::UInt8);

  // Independently: the data follow the first blank line; zlib inflates them in one call.
  const std::string all = fileBytes(file);
  const std::size_t blank = all.find("\n\n");
  REQUIRE(blank != std::string::npos);
  std::vector<unsigned char> expected(256u * 256u * 256u);
  z_stream z{};
  REQUIRE(inflateInit2(&z, 16 + 15) == Z_OK); // 16: gzip wrapper only
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(all.data() + blank + 2));
  z.avail_in = static_cast<uInt>(all.size() - blank - 2);
  z.next_out = expected.data();
  z.avail_out = static_cast<uInt>(expected.size());
  const int status = inflate(&z, Z_FINISH);
  inflateEnd(&z);
  REQUIRE(status == Z_STREAM_END);
  REQUIRE(z.avail_out == 0);
  CHECK(bytes(volume) == std::vector<std::uint8_t>(expected.begin(), expected.end()));
  CHECK(bytes(volume)[128 + 256 * (128 + 256 * 128)] == expected[128 + 256 * (128 + 256 * 128)]);
}

TEST_CASE("the MR head in MetaImage form loads with its spacing and bytes") {
  const fs::path header = volumesDir() / "HeadMRVolume.mhd";
  if (!haveData(header)) {
    return;
  }
  const LoadedVolume loaded = loadVolumeFile(header);
  REQUIRE(loaded.volume.dims == glm::u32vec3(48, 62, 42));
  CHECK(loaded.volume.spacingMm == glm::dvec3(4.0, 4.0, 4.0));
  CHECK(loaded.info.format == "metaimage");
  CHECK(loaded.info.fileValueType == "uint8");
  const std::string raw = fileBytes(volumesDir() / "HeadMRVolume.raw");
  REQUIRE(raw.size() == 48u * 62u * 42u);
  const auto& v = bytes(loaded.volume);
  CHECK(std::equal(v.begin(), v.end(), raw.begin(),
                   [](std::uint8_t a, char b) { return a == static_cast<unsigned char>(b); }));
  // A voxel by its own index arithmetic: x = 20, y = 30, z = 21.
  CHECK(v[20 + 48 * (30 + 62 * 21)] == static_cast<unsigned char>(raw[20 + 48 * (30 + 62 * 21)]));
}

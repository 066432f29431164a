#include "depthcue/core/error.hpp"
#include "depthcue/stimuli/digest.hpp"
#include "depthcue/stimuli/export.hpp"

#include "temp_files.hpp"

#include <catch2/catch.hpp>
#include <filesystem>

using namespace depthcue::stimuli;
using depthcue::test::readBytes;
namespace fs = std::filesystem;

namespace {

// FNV-1a written out independently, over bytes the test assembles by hand.
std::uint64_t fnv1a(const std::vector<unsigned char>& bytes) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return h;
}

using Bytes = std::vector<unsigned char>;

void u64(Bytes& s, std::uint64_t v) {
  for (int i = 0; i < 8; ++i) {
    s.push_back(static_cast<unsigned char>(v >> (8 * i)));
  }
}

void text(Bytes& s, std::string_view t) {
  u64(s, t.size());
  s.insert(s.end(), t.begin(), t.end());
}

} // namespace

TEST_CASE("the digest is FNV-1a over the documented canonical serialisation") {
  Scene scene;
  scene.kind = "x";
  Marker m;
  m.positionMm = {1.0, 0.0, -2.0};
  m.sizeMm = 0.5;
  m.colour = {1.0f, 0.0f, 0.0f, 1.0f};
  m.label = "ab";
  scene.markers.push_back(m);

  Bytes bytes;
  text(bytes, "depthcue-scene-v1");
  text(bytes, "x");
  for (int list = 0; list < 4; ++list) {
    u64(bytes, 0); // volumes, polylines, boxes, rectangles
  }
  u64(bytes, 1);
  u64(bytes, 0x3FF0000000000000ULL); // 1.0
  u64(bytes, 0);                     // 0.0
  u64(bytes, 0xC000000000000000ULL); // −2.0
  u64(bytes, 0x3FE0000000000000ULL); // 0.5
  const auto u32 = [&bytes](std::uint32_t v) {
    for (int i = 0; i < 4; ++i) {
      bytes.push_back(static_cast<unsigned char>(v >> (8 * i)));
    }
  };
  u32(0x3F800000); // 1.0f
  u32(0);
  u32(0);
  u32(0x3F800000);
  text(bytes, "ab");
  CHECK(sceneDigest(scene) == fnv1a(bytes));
  CHECK(digestHex(0x0123456789abcdefULL) == "0123456789abcdef");
  CHECK(digestHex(sceneDigest(scene)) == "4fa8857beee65180");
}

TEST_CASE("every field of the scene enters the digest") {
  Scene base;
  base.kind = "k";
  base.polylines.push_back({{{0, 0, 0}, {1, 0, 0}}, {1, 1, 1, 1}, 1.0, false});
  base.boxes.push_back({{0, 0, 0}, {1, 1, 1}, {1, 1, 1, 1}});
  base.rectangles.push_back({{0, 0, 0}, 2.0, 3.0, {1, 1, 1, 1}, true});
  VolumeInstance v;
  v.volume.dims = {2, 1, 1};
  v.volume.voxels = std::vector<std::uint8_t>{1, 2};
  base.volumes.push_back(v);
  const std::uint64_t d = sceneDigest(base);
  std::vector<Scene> changed(8, base);
  changed[0].polylines[0].closed = true;
  changed[1].polylines[0].pointsMm[1].x = 1.0000000000000002;
  changed[2].boxes[0].colour.a = 0.5f;
  changed[3].rectangles[0].filled = false;
  changed[4].volumes[0].volume.voxels = std::vector<std::uint8_t>{1, 3};
  changed[5].volumes[0].volume.voxels = std::vector<std::uint16_t>{1, 2};
  changed[6].volumes[0].spinDegPerS = 1.0;
  changed[7].kind.push_back(std::string::value_type{0x32}); // "k2"
  for (const Scene& s : changed) {
    CHECK(sceneDigest(s) != d);
  }
  // Moving a box from one list to another is a different scene too.
  Scene swapped = base;
  swapped.boxes.clear();
  swapped.rectangles.push_back({{0, 0, 0}, 1.0, 1.0, {1, 1, 1, 1}, true});
  CHECK(sceneDigest(swapped) != d);
}

TEST_CASE("NRRD export carries type, sizes and spacing, then the raw voxels") {
  VolumeData v;
  v.dims = {2, 2, 1};
  v.spacingMm = {0.5, 0.25, 2.0};
  v.voxels = std::vector<std::uint16_t>{1, 258, 3, 65535};
  const depthcue::test::TempDir temp;
  const fs::path& dir = temp.path();
  writeNrrd(dir / "v.nrrd", v);
  const std::string text = readBytes(dir / "v.nrrd");
  const std::string header = "NRRD0004\n# depthcue stimulus volume\ntype: uint16\ndimension: 3\n"
                             "sizes: 2 2 1\nspacings: 0.5 0.25 2\nunits: \"mm\" \"mm\" \"mm\"\n"
                             "encoding: raw\nendian: little\n\n";
  REQUIRE(text.size() == header.size() + 8);
  CHECK(text.substr(0, header.size()) == header);
  CHECK(text.substr(header.size()) == std::string("\x01\x00\x02\x01\x03\x00\xff\xff", 8));
  // Only the finished file is left, no temporary.
  CHECK(std::distance(fs::directory_iterator(dir), fs::directory_iterator{}) == 1);
}

TEST_CASE("RAW + .inf export writes the bytes and the three dimensions") {
  VolumeData v;
  v.dims = {3, 1, 2};
  v.voxels = std::vector<std::uint8_t>{0, 1, 2, 253, 254, 255};
  const depthcue::test::TempDir temp;
  const fs::path& dir = temp.path();
  writeRawInf(dir / "cyl.raw", v);
  CHECK(readBytes(dir / "cyl.raw") == std::string("\x00\x01\x02\xfd\xfe\xff", 6));
  CHECK(readBytes(dir / "cyl.inf") == "3 1 2\n");
  CHECK(std::distance(fs::directory_iterator(dir), fs::directory_iterator{}) == 2);
  v.voxels = std::vector<float>(6, 0.5f);
  CHECK_THROWS_WITH(writeRawInf(dir / "f.raw", v),
                    (dir / "f.raw").string() +
                        ": the RAW + .inf format holds unsigned bytes only; write 16-bit or "
                        "float volumes as NRRD");
}

// The durable write itself is core's (tests/core/text_helpers_test.cpp); these check that the
// stimulus writers go through it.
TEST_CASE("a stimulus write into a missing folder fails naming the file and leaves nothing") {
  const depthcue::test::TempDir temp;
  const fs::path& dir = temp.path();
  const fs::path target = dir / "no-such-folder" / "x.nrrd";
  VolumeData v;
  v.dims = {1, 1, 1};
  v.voxels = std::vector<std::uint8_t>{7};
  CHECK_THROWS_AS(writeNrrd(target, v), depthcue::IoError);
  CHECK_THROWS_WITH(writeNrrd(target, v), Catch::StartsWith(target.string() + ": cannot write: "));
  CHECK(std::distance(fs::directory_iterator(dir), fs::directory_iterator{}) == 0);
}

TEST_CASE("a stimulus write replaces the old content completely") {
  const depthcue::test::TempDir temp;
  const fs::path& dir = temp.path();
  VolumeData v;
  v.dims = {4, 4, 4};
  v.voxels = std::vector<std::uint8_t>(64, 1);
  writeNrrd(dir / "a.nrrd", v);
  v.dims = {1, 1, 1};
  v.voxels = std::vector<std::uint8_t>{2};
  writeNrrd(dir / "a.nrrd", v);
  CHECK(readBytes(dir / "a.nrrd") == nrrdBytes(v));
  CHECK(std::distance(fs::directory_iterator(dir), fs::directory_iterator{}) == 1);
}

TEST_CASE("minus zero and plus zero hash alike, as they are the same position") {
  Scene plus;
  plus.kind = "rectangles";
  Rectangle r;
  r.centreMm = {0.0, 1.0, 0.0};
  r.widthMm = 10.0;
  r.heightMm = 5.0;
  plus.rectangles = {r};
  Scene minus = plus;
  minus.rectangles[0].centreMm = {-0.0, 1.0, -0.0};
  CHECK(sceneDigest(minus) == sceneDigest(plus));
  // A real difference still shows.
  Scene moved = plus;
  moved.rectangles[0].centreMm.x = 0x1p-1074;
  CHECK(sceneDigest(moved) != sceneDigest(plus));
}

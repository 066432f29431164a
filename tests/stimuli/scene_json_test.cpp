#include "depthcue/core/error.hpp"
#include "depthcue/stimuli/digest.hpp"
#include "depthcue/stimuli/rectangle_pair.hpp"
#include "depthcue/stimuli/scene_json.hpp"
#include "temp_files.hpp"

#include <catch2/catch.hpp>

using namespace depthcue::stimuli;
using depthcue::InputError;
using depthcue::IoError;
using depthcue::test::TempDir;

namespace {

Scene everyKind() {
  Scene s;
  s.kind = "mixed \"quoted\"";
  s.polylines.push_back({{{0, 0, 0}, {1, 2, 3.5}}, {1, 0, 0, 1}, 0.5, true});
  s.boxes.push_back({{1, 2, 3}, {4, 5, 6}, {0, 1, 0, 0.5f}});
  s.rectangles.push_back({{0, 0, -10}, 20, 10, {1, 1, 1, 1}, false});
  s.markers.push_back({{3, 2, 1}, 2.5, {0, 0, 1, 1}, "fixation"});
  return s;
}

} // namespace

TEST_CASE("a scene written as JSON reads back the same, digest verified") {
  TempDir dir;
  const Scene scene = everyKind();
  const std::string file = dir.write("s.json", sceneJson(scene));
  const LoadedScene loaded = readSceneJson(file);
  CHECK(loaded.digestInFile == digestHex(sceneDigest(scene)));
  CHECK(loaded.digestVerified);
  CHECK(loaded.volumesWithoutVoxels == 0);
  CHECK(sceneDigest(loaded.scene) == sceneDigest(scene));
  CHECK(loaded.scene.kind == scene.kind);
  CHECK(loaded.scene.markers.at(0).label == "fixation");
  CHECK(sceneJson(loaded.scene) == sceneJson(scene));
}

TEST_CASE("a stimulus scene round-trips, and a scene may sit under a \"scene\" member") {
  TempDir dir;
  RectanglePairParams params;
  params.baseSizeMm = 50.0;
  params.viewingDistanceMm = 600.0;
  params.depthMm = 20.0;
  params.seed = 3;
  const Scene scene = makeRectanglePair(params).scene;
  const std::string wrapped =
      dir.write("w.json", "{\"note\": \"x\", \"scene\": " + sceneJson(scene) + "}");
  const LoadedScene loaded = readSceneJson(wrapped);
  CHECK(loaded.digestVerified);
  CHECK(sceneJson(loaded.scene) == sceneJson(scene));
}

TEST_CASE("a volume is read by its shape alone and counted") {
  TempDir dir;
  Scene scene;
  scene.kind = "volume";
  VolumeInstance v;
  v.volume.dims = {4, 5, 6};
  v.volume.spacingMm = {0.5, 0.5, 1};
  v.volume.voxels = std::vector<std::uint8_t>(120, 0);
  scene.volumes.push_back(v);
  const LoadedScene loaded = readSceneJson(dir.write("v.json", sceneJson(scene)));
  CHECK(loaded.volumesWithoutVoxels == 1);
  CHECK_FALSE(loaded.digestVerified); // voxels are not in the file, so it cannot re-hash
  CHECK(loaded.scene.volumes.at(0).volume.dims == glm::u32vec3{4, 5, 6});
  CHECK(loaded.scene.volumes.at(0).volume.spacingMm == glm::dvec3{0.5, 0.5, 1});
}

TEST_CASE("a malformed scene file names the file and the field's path in one line") {
  TempDir dir;
  const auto fails = [&](const std::string& name, const std::string& text,
                         const std::string& message) {
    const std::string file = dir.write(name, text);
    INFO(text);
    CHECK_THROWS_MATCHES(readSceneJson(file), InputError, Catch::Matchers::Message(file + message));
  };
  fails("bad.json",
        "{\"kind\": \"x\", \"rectangles\": [{\"centreMm\": [0, 0], \"widthMm\": 1, "
        "\"heightMm\": 1, \"colour\": [1, 1, 1, 1], \"filled\": true}]}",
        ": field 'rectangles[0].centreMm': must be [x, y, z] numbers");
  fails("kind.json", "{\"rectangles\": []}", ": field 'kind': required");
  fails("list.json", "{\"kind\": \"x\", \"boxes\": {}}", ": field 'boxes': must be an array");
  fails("colour.json",
        "{\"kind\": \"x\", \"markers\": [{\"positionMm\": [0, 0, 0], \"sizeMm\": 1, "
        "\"colour\": [1, 1, 1], \"label\": \"m\"}]}",
        ": field 'markers[0].colour': must be [r, g, b, a]");
  fails("top.json", "[1, 2]", ": field 'scene': must be an object");
  const auto volumeWithDims = [](const std::string& dims) {
    return "{\"kind\": \"volume\", \"volumes\": [{\"dims\": " + dims +
           ", \"spacingMm\": [1, 1, 1], \"type\": \"uint8\", \"centreMm\": [0, 0, 0], "
           "\"spinAxis\": [0, 1, 0], \"spinDegPerS\": 0}]}";
  };
  const std::string badDims =
      ": field 'volumes[0].dims': must be three whole numbers of voxels, each at least 1";
  fails("dims-negative.json", volumeWithDims("[4, -1, 4]"), badDims);
  fails("dims-fraction.json", volumeWithDims("[4, 2.5, 4]"), badDims);
  fails("dims-zero.json", volumeWithDims("[0, 4, 4]"), badDims);
  fails("dims-two.json", volumeWithDims("[4, 4]"), badDims);
  fails("dims-huge.json", volumeWithDims("[4294967296, 1, 1]"), badDims);
  fails("dims-many.json", volumeWithDims("[65536, 65536, 65536]"),
        ": field 'volumes[0].dims': 65536 x 65536 x 65536 voxels is more than the 17179869184 a "
        "volume may have");
  Scene justKind;
  justKind.kind = "x";
  fails("edited.json", "{\"kind\": \"x\", \"digest\": \"0000000000000000\", \"rectangles\": []}",
        ": field 'digest': the file says 0000000000000000 but its content hashes to " +
            digestHex(sceneDigest(justKind)) + " (edited by hand?)");

  const std::string broken = dir.write("broken.json", "{\n  \"kind\": \"x\",\n  oops\n}\n");
  try {
    readSceneJson(broken);
    FAIL("accepted");
  } catch (const InputError& e) {
    CHECK_THAT(e.what(), Catch::StartsWith(broken + ":3: not valid JSON: "));
    REQUIRE(e.location().has_value());
    CHECK(e.location()->line == 3);
  }
}

TEST_CASE("a scene file that cannot be opened is an IoError naming it") {
  TempDir dir;
  const std::string missing = (dir.path() / "none.json").string();
  CHECK_THROWS_MATCHES(
      readSceneJson(missing), IoError,
      Catch::Matchers::Message(missing + ": cannot open: No such file or directory"));
}

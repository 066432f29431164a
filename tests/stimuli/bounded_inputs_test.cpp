// Inputs whose sizes or kinds the readers once trusted (issue 18): special files, numbers out
// of range in scene JSON, and volume headers that name millions of files or hold huge lines.

#include "child_process.hpp"
#include "depthcue/core/error.hpp"
#include "depthcue/stimuli/scene_json.hpp"
#include "depthcue/stimuli/volume_loader.hpp"
#include "temp_files.hpp"

#include <catch2/catch.hpp>
#include <chrono>
#include <string>
#include <sys/stat.h>

using namespace depthcue::stimuli;
using depthcue::InputError;
using depthcue::test::errorInChild;
using depthcue::test::TempDir;

namespace {

std::string makeFifo(const TempDir& dir, const std::string& name) {
  const std::string path = (dir.path() / name).string();
  REQUIRE(::mkfifo(path.c_str(), 0600) == 0);
  return path;
}

const std::string kNrrd8 = "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 2 2\nencoding: raw\n";

} // namespace

TEST_CASE("scene files and volume headers that are FIFOs are refused at once") {
  TempDir dir("special-inputs");
  for (const std::string name : {"scene.json", "v.nhdr", "v.nrrd", "v.mha", "v.mhd"}) {
    const std::string fifo = makeFifo(dir, name);
    INFO(name);
    const auto read = [&] {
      if (name == "scene.json") {
        readSceneJson(fifo);
      } else {
        loadVolume(fifo);
      }
    };
    CHECK(errorInChild(read) == fifo + ": not a regular file (a FIFO)");
  }
}

TEST_CASE("a study .inf dimensions file that is a FIFO is refused at once") {
  TempDir dir("special-inf");
  const std::string raw = dir.write("v.raw", std::string(8, '\0'));
  const std::string fifo = makeFifo(dir, "v.inf");
  CHECK(errorInChild([&] { loadVolume(raw); }) == fifo + ": not a regular file (a FIFO)");
}

TEST_CASE("a volume data file that is a FIFO is refused at once") {
  TempDir dir("special-data");
  const std::string fifo = makeFifo(dir, "d.raw");
  const std::string header = dir.write("d.nhdr", kNrrd8 + "data file: d.raw\n");
  CHECK(errorInChild([&] { loadVolume(header); }) ==
        header + ":6: data file 'd.raw': not a regular file (a FIFO)");
}

TEST_CASE("a scene number beyond double's range is a located input error") {
  TempDir dir("scene-overflow");
  const std::string file = dir.write("big.json", "{\n  \"kind\": \"x\",\n  \"n\": 1e400\n}\n");
  CHECK_THROWS_MATCHES(
      readSceneJson(file), InputError,
      Catch::Matchers::Message(file + ":3: not valid JSON: number overflow parsing '1e400'"));
}

TEST_CASE("a volume header naming more files than a volume may have fails before naming them") {
  TempDir dir("many-files");
  const std::string head = kNrrd8;
  const auto errorOf = [&](const std::string& text, const std::string& name = "p.nhdr") {
    const std::string file = dir.write(name, text);
    const auto start = std::chrono::steady_clock::now();
    std::string message;
    try {
      loadVolume(file);
      message = "accepted";
    } catch (const depthcue::Error& e) {
      message = dir.withoutPath(e.what());
    }
    // Expanding 16 M names took 5 s and 1.2 GB; the counts are checked before any name.
    CHECK(std::chrono::steady_clock::now() - start < std::chrono::seconds(1));
    return message;
  };
  CHECK(errorOf(head + "data file: s%d 1 16777216 1\n") ==
        "p.nhdr:6: field 'data file': 16777216 files named, but sizes 2 2 2 with 2 dimensions per "
        "file need 2");
  CHECK(errorOf(head + "data file: s%d -9223372036854775808 9223372036854775807 1\n") ==
        "p.nhdr:6: field 'data file': index -9223372036854775808 is beyond +-1000000000");
  CHECK(errorOf(head + "data file: s%d 1 9223372036854775807 1 1\n") ==
        "p.nhdr:6: field 'data file': index 9223372036854775807 is beyond +-1000000000");
  std::string list = head + "data file: LIST\n";
  for (int i = 0; i <= 65536; ++i) {
    list.append("s").append(std::to_string(i)).append(".raw\n");
  }
  CHECK(errorOf(list) == "p.nhdr:65543: field 'data file': LIST names more than the 65536 files "
                         "a volume may have");
  CHECK(errorOf("ObjectType = Image\nNDims = 3\nDimSize = 2 2 2\nElementType = MET_UCHAR\n"
                "ElementDataFile = LIST\n" +
                    list.substr(list.find("s0.raw")),
                "m.mhd") == "m.mhd:65542: 'ElementDataFile': LIST names more than the 65536 "
                            "files a volume may have");
}

TEST_CASE("a volume header line longer than the limit fails before it is held") {
  TempDir dir("long-line");
  std::string text = kNrrd8;
  text.append("# ").append(std::size_t{1} << 20, 'x').append("\n");
  const std::string file = dir.write("l.nhdr", text);
  CHECK_THROWS_MATCHES(
      loadVolume(file), InputError,
      Catch::Matchers::Message(file + ":6: header line is longer than 65536 bytes"));
}

// Inputs whose sizes or kinds the readers once trusted (issue 18): special files, numbers out
// of range in scene JSON, and volume headers that name millions of files or hold huge lines.

#include "child_process.hpp"
#include "depthcue/core/error.hpp"
#include "depthcue/stimuli/scene_json.hpp"
#include "depthcue/stimuli/volume_loader.hpp"
#include "hostile_files.hpp"
#include "temp_files.hpp"

#include <catch2/catch.hpp>
#include <chrono>
#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>
#include <sys/stat.h>
#include <vector>

using namespace depthcue::stimuli;
using depthcue::InputError;
using depthcue::test::errorInChild;
using depthcue::test::makeFifo;
using depthcue::test::makeSymlinkLoop;
using depthcue::test::TempDir;
using depthcue::test::utf16le;
namespace fs = std::filesystem;

namespace {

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

namespace {

// One row of the volume header table: what the case is, a function that writes its files into
// the folder and returns the header to load, and the message (the folder's path taken out).
struct BadVolume {
  std::string what;
  std::function<std::string(const TempDir&)> header;
  std::string message;
};

std::string nrrdWith(const std::string& fields) {
  return "NRRD0004\ntype: uchar\ndimension: 3\n" + fields;
}

// `lines` file names s0.raw, s1.raw, ... one a line.
std::string fileList(int lines) {
  std::string list;
  for (int i = 0; i < lines; ++i) {
    list.append("s").append(std::to_string(i)).append(".raw\n");
  }
  return list;
}

// A header `text` followed by zeros up to `bytes` (a sparse file: no disk is used for them).
std::string sparseAfter(const TempDir& dir, const std::string& name, const std::string& text,
                        std::uintmax_t bytes) {
  const std::string file = dir.write(name, text);
  fs::resize_file(file, bytes);
  return file;
}

// A gzip member's 10-byte header and nothing after it.
const std::string kGzipHeaderOnly("\x1f\x8b\x08\x00\x00\x00\x00\x00\x00\x03", 10);

const std::vector<BadVolume>& volumeHeaderTable() {
  static const std::vector<BadVolume> table = {
      {"a required field missing",
       [](const TempDir& dir) { return dir.write("v.nhdr", nrrdWith("encoding: raw\n")); },
       "v.nhdr: required field 'sizes' is missing"},
      {"a field of the wrong type",
       [](const TempDir& dir) {
         return dir.write("v.nhdr", nrrdWith("sizes: 2 two 2\nencoding: raw\n"));
       },
       "v.nhdr:4: field 'sizes': size 'two' is not a positive integer below 2^32"},
      {"a pattern naming 16 M files (fault 6: held 1.2 GB for 5 s)",
       [](const TempDir& dir) {
         return dir.write("v.nhdr", kNrrd8 + "data file: s%d 1 16777216 1\n");
       },
       "v.nhdr:6: field 'data file': 16777216 files named, but sizes 2 2 2 with 2 dimensions per "
       "file need 2"},
      {"pattern indices at the ends of int64 (fault 6: overflowed a signed int)",
       [](const TempDir& dir) {
         return dir.write("v.nhdr",
                          kNrrd8 + "data file: s%d -9223372036854775808 9223372036854775807 1\n");
       },
       "v.nhdr:6: field 'data file': index -9223372036854775808 is beyond +-1000000000"},
      {"a pattern whose last index passes int64's end",
       [](const TempDir& dir) {
         return dir.write("v.nhdr", kNrrd8 + "data file: s%d 1 9223372036854775807 1 1\n");
       },
       "v.nhdr:6: field 'data file': index 9223372036854775807 is beyond +-1000000000"},
      {"a LIST of 65 537 files (fault 6: a 10 M-line LIST held 781 MB)",
       [](const TempDir& dir) {
         return dir.write("v.nhdr", kNrrd8 + "data file: LIST\n" + fileList(65537));
       },
       "v.nhdr:65543: field 'data file': LIST names more than the 65536 files a volume may have"},
      {"a MetaImage LIST of 65 537 files",
       [](const TempDir& dir) {
         return dir.write("v.mhd", "ObjectType = Image\nNDims = 3\nDimSize = 2 2 2\n"
                                   "ElementType = MET_UCHAR\nElementDataFile = LIST\n" +
                                       fileList(65537));
       },
       "v.mhd:65542: 'ElementDataFile': LIST names more than the 65536 files a volume may have"},
      {"a 1 GiB header line (fault 6: held 2 GB)",
       [](const TempDir& dir) {
         return sparseAfter(dir, "v.nhdr", kNrrd8 + "# ", std::uintmax_t{1} << 30);
       },
       "v.nhdr:6: header line is longer than 65536 bytes"},
      {"sizes whose voxel count passes the limit",
       [](const TempDir& dir) {
         return dir.write("v.nhdr", nrrdWith("sizes: 131072 131072 1073741824\nencoding: raw\n"));
       },
       "v.nhdr:4: field 'sizes': 131072 x 131072 x 1073741824 voxels is more than the 17179869184 "
       "a volume may have"},
      {"UTF-16 with a byte-order mark",
       [](const TempDir& dir) { return dir.write("v.nhdr", utf16le(kNrrd8)); },
       "v.nhdr:1: UTF-16 text (byte-order mark FF FE); depthcue reads UTF-8: save the file as "
       "UTF-8"},
      {"a NUL byte in a header line",
       [](const TempDir& dir) {
         return dir.write("v.nhdr", nrrdWith(std::string("sizes: 2 2\0 2\nencoding: raw\n", 26)));
       },
       "v.nhdr:4:11: NUL byte: not a text file, or a damaged one"},
      {"gzip data cut after the member header",
       [](const TempDir& dir) {
         return dir.write("v.nrrd", nrrdWith("sizes: 2 2 2\nencoding: gzip\n\n") + kGzipHeaderOnly);
       },
       "v.nrrd: compressed data truncated: they decompress to 0 bytes where 8 uint8 values need 8 "
       "bytes"},
      {"zlib data that are not zlib",
       [](const TempDir& dir) {
         return dir.write("v.mha", "ObjectType = Image\nNDims = 3\nDimSize = 2 2 2\n"
                                   "ElementType = MET_UCHAR\nCompressedData = True\n"
                                   "ElementDataFile = LOCAL\nthis is not zlib");
       },
       "v.mha: compressed data corrupt: incorrect header check"},
      {"a missing data file",
       [](const TempDir& dir) { return dir.write("v.nhdr", kNrrd8 + "data file: d.raw\n"); },
       "v.nhdr:6: data file 'd.raw': cannot open: No such file or directory"},
      {"a data file that is a symlink loop",
       [](const TempDir& dir) {
         makeSymlinkLoop(dir, "d.raw");
         return dir.write("v.nhdr", kNrrd8 + "data file: d.raw\n");
       },
       "v.nhdr:6: data file 'd.raw': cannot open: Too many levels of symbolic links"},
      {"a header that is a symlink loop",
       [](const TempDir& dir) { return makeSymlinkLoop(dir, "v.nhdr"); },
       "v.nhdr: cannot open: Too many levels of symbolic links"},
      {"a header that is a symlink to /dev/zero (fault 7)",
       [](const TempDir& dir) {
         fs::create_symlink("/dev/zero", dir / "v.nhdr");
         return (dir / "v.nhdr").string();
       },
       "v.nhdr: not a regular file (a character device)"},
      {"a data file that is /dev/zero (fault 7)",
       [](const TempDir& dir) { return dir.write("v.nhdr", kNrrd8 + "data file: /dev/zero\n"); },
       "v.nhdr:6: data file '/dev/zero': not a regular file (a character device)"},
      {"a header that is a directory",
       [](const TempDir& dir) {
         fs::create_directory(dir / "v.nhdr");
         return (dir / "v.nhdr").string();
       },
       "v.nhdr: not a regular file (a directory)"},
  };
  return table;
}

} // namespace

// Each case loads in a child whose address space may grow 512 MiB and which is killed after
// 20 s: a reader that allocated by a count it was given, or read a device, fails here rather
// than taking the machine's memory or hanging the suite.
TEST_CASE("the volume header reader's bad-input table: one located error, bounded memory and "
          "time") {
  for (const BadVolume& row : volumeHeaderTable()) {
    DYNAMIC_SECTION(row.what) {
      const TempDir dir("bad-volume");
      const std::string header = row.header(dir);
      const auto outcome = depthcue::test::runCallInChild(
          [&] {
            try {
              loadVolume(header);
            } catch (const depthcue::Error& e) { // InputError and IoError alike
              throw std::runtime_error(std::string("error: ") + e.what());
            }
          },
          {std::chrono::seconds(20), std::size_t{512} << 20});
      CHECK_FALSE(outcome.timedOut);
      CHECK(dir.withoutPath(outcome.error) == "error: " + row.message);
      CHECK(outcome.error.find('\n') == std::string::npos);
      CHECK(outcome.peakResidentKiB < 256 * 1024);
    }
  }
}

// The bad-input tables of the command-line readers (issue 18): for protocols (validate),
// display files (display info), result CSVs (analyze) and scene JSON (render-scene), every
// input that once broke a reader and the ones a careless or hostile user could hand it (a
// missing or wrong-typed field, nesting a million deep, UTF-16, NUL bytes, a symlink loop, a
// FIFO, /dev/zero, a directory). Each runs the real binary under an address-space limit
// (prlimit's RLIMIT_AS, 512 MiB past the test's own size) and a 20 s kill, and must end with
// exit code 2, one line on stderr naming the file (and the line where there is one), well
// under the memory limit and without being killed.
//
// DEPTHCUE_TEST_BINARY=<an older depthcue> runs the same table against that build (see
// run_command.hpp), which is how the cases that failed before their fix were shown to.

#include "file_bytes.hpp"
#include "hostile_files.hpp"
#include "protocol_xml.hpp"
#include "run_command.hpp"
#include "session_fixtures.hpp"

#include <catch2/catch.hpp>
#include <filesystem>
#include <functional>
#include <string>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

using depthcue::test::makeDirectory;
using depthcue::test::makeFifo;
using depthcue::test::makeSymlinkLoop;
using depthcue::test::ProtocolXml;
using depthcue::test::SmallMonitorDir;
using depthcue::test::utf16le;
namespace fs = std::filesystem;

namespace {

// One row of a table: what the case is, a function that writes its files into the folder and
// returns the command's arguments, and the one line the command must print (the folder's
// path taken out, so "p.xml:3: ..." stands for "<folder>/p.xml:3: ...").
struct BadInput {
  std::string what;
  std::function<std::vector<std::string>(const SmallMonitorDir&)> command;
  std::string message;
};

constexpr std::size_t kAddressSpaceGrowthBytes = std::size_t{512} << 20;
// Far above what any of these runs takes (tens of MiB): a reader that slurps or allocates by
// a count it was given shows here even where the address-space limit is off (ASan builds).
constexpr long kPeakResidentLimitKiB = 256 * 1024;

void checkTable(const std::string& name, const std::vector<BadInput>& table) {
  for (const BadInput& row : table) {
    DYNAMIC_SECTION(name << ": " << row.what) {
      const SmallMonitorDir dir("bad-" + name);
      const auto result = depthcue::test::runDepthcueBounded(
          row.command(dir), {std::chrono::seconds(20), kAddressSpaceGrowthBytes});
      INFO("stdout: " << result.out.substr(0, 400));
      CHECK_FALSE(result.timedOut);
      CHECK(result.exitCode == 2);
      CHECK(dir.withoutPath(result.err) == row.message + "\n");
      CHECK(result.peakResidentKiB < kPeakResidentLimitKiB);
    }
  }
}

// `text` with `what` replaced by `with` (its first occurrence, which must be there).
std::string replaced(std::string text, const std::string& what, const std::string& with) {
  const auto at = text.find(what);
  REQUIRE(at != std::string::npos);
  return text.replace(at, what.size(), with);
}

// `open` + `depth` nested elements + `close`: nesting a million deep.
std::string nested(const std::string& open, const std::string& inner, const std::string& close,
                   int depth = 1000000) {
  std::string text;
  text.reserve(static_cast<std::size_t>(depth) * (open.size() + close.size()) + inner.size());
  for (int i = 0; i < depth; ++i) {
    text += open;
  }
  text += inner;
  for (int i = 0; i < depth; ++i) {
    text += close;
  }
  return text;
}

// ---- protocols: depthcue validate FILE ------------------------------------------------------

std::vector<std::string> validate(const SmallMonitorDir& dir, const std::string& text) {
  return {"validate", dir.write("p.xml", text)};
}

// The default test protocol on the small monitor beside it.
ProtocolXml smallProtocol() {
  return ProtocolXml{}.display("small.xml");
}

// The default protocol with the first `factors` of depth discrimination's parameters as
// factors of `levels` levels each, 1.000, 1.001, ...: a value every one of them accepts, so
// nothing but the count of conditions is wrong.
std::string withFactors(int factors, int levels) {
  static const char* const kParameters[] = {"depthMm",       "aspect",   "baseSizeMm",
                                            "frontZMm",      "marginMm", "viewingDistanceMm",
                                            "fieldOfViewDeg"};
  ProtocolXml protocol = smallProtocol().experiment("depth-discrimination", {});
  depthcue::test::XmlElement conditions("conditions");
  for (int f = 0; f < factors; ++f) {
    depthcue::test::XmlElement factor("factor", {{"name", kParameters[f]}}, {}, true);
    for (int l = 0; l < levels; ++l) {
      const std::string thousandths = std::to_string(1000 + l);
      const std::string value = thousandths.substr(0, thousandths.size() - 3) + "." +
                                thousandths.substr(thousandths.size() - 3);
      factor.add(depthcue::test::XmlElement("level", {{"value", value}}));
    }
    conditions.add(factor);
  }
  protocol.put(conditions);
  return protocol.text();
}

// The bundled branch-counting protocol with parameters' values changed.
std::string branchCounting(const std::vector<std::pair<std::string, std::string>>& changes) {
  const std::string bundled = depthcue::test::readBytes(
      fs::path(DEPTHCUE_SOURCE_DIR) / "protocols/experiments/branch_counting.xml");
  std::string text = replaced(bundled, "../displays/holovizio-96.xml",
                              (depthcue::test::bundledDisplays() / "holovizio-96.xml").string());
  for (const auto& [parameter, value] : changes) {
    const std::string attribute = "name=\"" + parameter + "\" value=\"";
    const auto at = text.find(attribute);
    REQUIRE(at != std::string::npos);
    const auto from = at + attribute.size();
    text = text.substr(0, from) + value + text.substr(text.find('"', from));
  }
  return text;
}

const std::vector<BadInput>& protocolTable() {
  static const std::vector<BadInput> table = {
      {"a required attribute missing",
       [](const auto& dir) {
         return validate(dir, replaced(smallProtocol().text(), " repetitions=\"4\"", ""));
       },
       "p.xml:9:3: element <design> attribute 'repetitions': required"},
      {"a number attribute that is not a number",
       [](const auto& dir) {
         return validate(dir, smallProtocol().set("exposure", "durationMs", "soon").text());
       },
       "p.xml:10:13: element <exposure> attribute 'durationMs': 'soon' is not a number"},
      {"an empty file", [](const auto& dir) { return validate(dir, ""); },
       "p.xml:1:1: not well-formed XML: No document element found"},
      {"not XML", [](const auto& dir) { return validate(dir, "\x89PNG\r\n\x1a\n\x01\x02"); },
       "p.xml:3:3: not well-formed XML: No document element found"},
      {"elements nested a million deep",
       [](const auto& dir) {
         return validate(dir, replaced(smallProtocol().text(), "</depthcue-protocol>",
                                       nested("<n>", "", "</n>") + "</depthcue-protocol>"));
       },
       "p.xml:17:1: element <n>: unknown inside <depthcue-protocol> (known: experiment, display, "
       "conditions, design, adaptive, practice, screens, exposure, responses, seed, "
       "model-observer, image-observer)"},
      {"a root nested a million deep and never closed",
       [](const auto& dir) {
         return validate(dir, "<depthcue-protocol version=\"1\" name=\"t\">" +
                                  std::string(4000000, '<'));
       },
       "p.xml:1:42: not well-formed XML: Could not determine tag type"},
      {"UTF-16 with a byte-order mark",
       [](const auto& dir) { return validate(dir, utf16le(smallProtocol().text())); },
       "p.xml: UTF-16 text (byte-order mark FF FE); depthcue reads UTF-8: save the file as UTF-8"},
      {"a NUL byte in an attribute value",
       [](const auto& dir) {
         return validate(
             dir, replaced(smallProtocol().text(), "name=\"t\"", std::string("name=\"t\0x\"", 10)));
       },
       "p.xml:1:39: NUL byte: not a text file, or a damaged one"},
      {"3 factors of 256 levels (fault 2: validate grew past 16 GB)",
       [](const auto& dir) { return validate(dir, withFactors(3, 256)); },
       "p.xml:6:5: element <factor>: with factor 'aspect' (256 levels) the protocol has 65536 "
       "conditions, more than the 10000 a protocol may have"},
      {"7 factors of 1024 levels, 2^70 conditions (fault 2: wrapped to 0, divided by zero)",
       [](const auto& dir) { return validate(dir, withFactors(7, 1024)); },
       "p.xml:6:5: element <factor>: with factor 'aspect' (1024 levels) the protocol has 1048576 "
       "conditions, more than the 10000 a protocol may have"},
      {"a billion repetitions",
       [](const auto& dir) {
         return validate(dir, smallProtocol().set("design", "repetitions", "1000000000").text());
       },
       "p.xml:9:11: element <design> attribute 'repetitions': 1000000000 is out of range (must be "
       "in [1, 100000])"},
      {"branches=2147483648 (fault 3: failed unlocated at run)",
       [](const auto& dir) {
         return validate(dir, branchCounting({{"branches", "2147483648"}}));
       },
       "p.xml:17:5: parameter 'branches': 2147483648 is out of range (must be in [1, 1000])"},
      {"branches=1e9 (fault 3: run spun for minutes)",
       [](const auto& dir) {
         return validate(dir, branchCounting({{"branches", "1e9"}}));
       },
       "p.xml:17:5: parameter 'branches': '1e9' is not a whole number"},
      {"maxLines=1e9 (fault 3: overflowed the branch generator)",
       [](const auto& dir) {
         return validate(dir, branchCounting({{"maxLines", "1e9"}}));
       },
       "p.xml:19:5: parameter 'maxLines': '1e9' is not a whole number"},
      {"1000 branches of 100 lines, 100 000 attempts each (fault 3: in range, but hours of "
       "placement)",
       [](const auto& dir) {
         return validate(dir, branchCounting({{"branches", "1000"},
                                              {"maxLines", "100"},
                                              {"maxAttemptsPerVertex", "100000"}}));
       },
       "p.xml:21:5: parameter 'maxAttemptsPerVertex': 100000 attempts for up to 101000 vertices "
       "(1000 branches of up to 100 lines) may take 1.02e+15 distance checks a trial, more than "
       "the 4e+09 allowed; lower maxAttemptsPerVertex, branches or maxLines"},
      {"1000 branches, too dense for their minimum distance (fault 3: failed only at run)",
       [](const auto& dir) {
         return validate(dir, branchCounting({{"branches", "1000"}}));
       },
       "p.xml:16:3: trial 1 (seed 15621184685966023): branch structure: min distance 0.05 leaves "
       "no room for the target branch (branch 690 has no line; 2604 vertices unplaced); use a "
       "smaller min distance"},
      {"a missing file",
       [](const auto& dir) {
         return std::vector<std::string>{"validate", (dir / "no.xml").string()};
       },
       "no.xml: cannot open: No such file or directory"},
      {"a directory",
       [](const auto& dir) {
         return std::vector<std::string>{"validate", makeDirectory(dir, "p.xml")};
       },
       "p.xml: not a regular file (a directory)"},
      {"a symlink loop",
       [](const auto& dir) {
         return std::vector<std::string>{"validate", makeSymlinkLoop(dir, "p.xml")};
       },
       "p.xml: cannot open: Too many levels of symbolic links"},
      {"a FIFO (fault 7: blocked forever)",
       [](const auto& dir) {
         return std::vector<std::string>{"validate", makeFifo(dir, "p.xml")};
       },
       "p.xml: not a regular file (a FIFO)"},
      {"/dev/zero (fault 7: grew without bound)",
       [](const auto&) {
         return std::vector<std::string>{"validate", "/dev/zero"};
       },
       "/dev/zero: not a regular file (a character device)"},
  };
  return table;
}

// Entities a DTD declares are not expanded (the XML reader reads no DTD): the reference stays
// as its literal text, so a billion laughs costs nothing and no outside file is read.
const std::vector<BadInput>& inertProtocolTable() {
  static const std::vector<BadInput> table = {
      {"a billion laughs",
       [](const auto& dir) {
         std::string doctype = "<?xml version=\"1.0\"?>\n<!DOCTYPE lolz [\n<!ENTITY l0 \"lol\">\n";
         for (int i = 1; i < 10; ++i) {
           doctype += "<!ENTITY l" + std::to_string(i) + " \"";
           for (int k = 0; k < 10; ++k) {
             doctype += "&l" + std::to_string(i - 1) + ";";
           }
           doctype += "\">\n";
         }
         doctype += "]>\n";
         return validate(dir,
                         doctype + replaced(smallProtocol().text(), "name=\"t\"", "name=\"&l9;\""));
       },
       "protocol: &l9;"},
      {"an external entity",
       [](const auto& dir) {
         return validate(dir, "<!DOCTYPE p [<!ENTITY e SYSTEM \"/etc/passwd\">]>\n" +
                                  replaced(smallProtocol().text(), "name=\"t\"", "name=\"&e;\""));
       },
       "protocol: &e;"},
  };
  return table;
}

// The small monitor that SmallMonitorDir writes.
std::string smallDisplayText(const SmallMonitorDir& dir) {
  return depthcue::test::readBytes(dir / "small.xml");
}

std::vector<std::string> displayInfo(const SmallMonitorDir& dir, const std::string& text) {
  return {"display", "info", dir.write("d.xml", text)};
}

const std::vector<BadInput>& displayTable() {
  static const std::vector<BadInput> table = {
      {"a required attribute missing",
       [](const auto& dir) {
         return displayInfo(dir, replaced(smallDisplayText(dir), " refreshHz=\"60\"", ""));
       },
       "d.xml:2:3: element <screen> attribute 'refreshHz': required"},
      {"a number attribute that is not a number",
       [](const auto& dir) {
         return displayInfo(dir,
                            replaced(smallDisplayText(dir), "widthPx=\"64\"", "widthPx=\"wide\""));
       },
       "d.xml:2:46: element <screen> attribute 'widthPx': 'wide' is not a whole number"},
      {"a pixel count out of range",
       [](const auto& dir) {
         return displayInfo(
             dir, replaced(smallDisplayText(dir), "widthPx=\"64\"", "widthPx=\"99999999999\""));
       },
       "d.xml:2:46: element <screen> attribute 'widthPx': 99999999999 is out of range (must be in "
       "[1, 65536])"},
      {"an unknown kind",
       [](const auto& dir) {
         return displayInfo(dir, replaced(smallDisplayText(dir), "monitor-2d", "hologram"));
       },
       "d.xml:1:31: element <depthcue-display> attribute 'kind': 'hologram' is not one of: "
       "light-field, monitor-2d, stereo-monitor"},
      {"an empty file", [](const auto& dir) { return displayInfo(dir, ""); },
       "d.xml:1:1: not well-formed XML: No document element found"},
      {"elements nested a million deep",
       [](const auto& dir) {
         return displayInfo(dir, replaced(smallDisplayText(dir), "</depthcue-display>",
                                          nested("<n>", "", "</n>") + "</depthcue-display>"));
       },
       "d.xml:4:1: element <n>: unknown inside <depthcue-display> (known: screen, viewing)"},
      {"UTF-16 with a byte-order mark",
       [](const auto& dir) { return displayInfo(dir, utf16le(smallDisplayText(dir))); },
       "d.xml: UTF-16 text (byte-order mark FF FE); depthcue reads UTF-8: save the file as UTF-8"},
      {"a NUL byte in an attribute value",
       [](const auto& dir) {
         return displayInfo(dir, replaced(smallDisplayText(dir), "name=\"small monitor\"",
                                          std::string("name=\"small\0monitor\"", 20)));
       },
       "d.xml:1:60: NUL byte: not a text file, or a damaged one"},
      {"a missing file",
       [](const auto& dir) {
         return std::vector<std::string>{"display", "info", (dir / "no.xml").string()};
       },
       "no.xml: cannot open: No such file or directory"},
      {"a directory",
       [](const auto& dir) {
         return std::vector<std::string>{"display", "info", makeDirectory(dir, "d.xml")};
       },
       "d.xml: not a regular file (a directory)"},
      {"a symlink loop",
       [](const auto& dir) {
         return std::vector<std::string>{"display", "info", makeSymlinkLoop(dir, "d.xml")};
       },
       "d.xml: cannot open: Too many levels of symbolic links"},
      {"a FIFO (fault 7: blocked forever)",
       [](const auto& dir) {
         return std::vector<std::string>{"display", "info", makeFifo(dir, "d.xml")};
       },
       "d.xml: not a regular file (a FIFO)"},
      {"/dev/zero (fault 7: grew without bound)",
       [](const auto&) {
         return std::vector<std::string>{"display", "info", "/dev/zero"};
       },
       "/dev/zero: not a regular file (a character device)"},
  };
  return table;
}

// ---- result CSVs: depthcue analyze FILE --dv rt --factor c ----------------------------------

std::vector<std::string> analyzeFile(const std::string& file) {
  return {"analyze", file, "--dv", "rt", "--factor", "c"};
}

std::vector<std::string> analyze(const SmallMonitorDir& dir, const std::string& text) {
  return analyzeFile(dir.write("r.csv", text));
}

// A header of `columns` columns c, rt, x2, x3, ...
std::string wideHeader(int columns) {
  std::string header = "c,rt";
  for (int i = 2; i < columns; ++i) {
    header += ",x";
    header += std::to_string(i);
  }
  return header;
}

const std::vector<BadInput>& csvTable() {
  static const std::vector<BadInput> table = {
      {"259 KB of line breaks under a wide header (fault 4: reserved cells for every line)",
       [](const auto& dir) { return analyze(dir, wideHeader(1000) + std::string(259000, '\n')); },
       "r.csv: no data rows"},
      {"100 000 columns, the last a duplicate (fault 4: quadratic check)",
       [](const auto& dir) { return analyze(dir, wideHeader(100000) + ",x7\n"); },
       "r.csv:1: header field 100001: duplicate column name 'x7' (also field 8)"},
      {"an unterminated quote", [](const auto& dir) { return analyze(dir, "c,rt\na,\"1\n"); },
       "r.csv:2: field 2 ('rt'): quoted field is not closed before the end of the file"},
      {"a row with more cells than the header",
       [](const auto& dir) { return analyze(dir, "c,rt\na,1\nb,2,3\n"); },
       "r.csv:3: row has 3 fields, the header has 2"},
      {"a NUL byte in a cell",
       [](const auto& dir) { return analyze(dir, std::string("c,rt\na\0b,1\n", 10)); },
       "r.csv:2:2: NUL byte: not a text file, or a damaged one"},
      {"UTF-16 with a byte-order mark",
       [](const auto& dir) { return analyze(dir, utf16le("c,rt\na,1\nb,2\n")); },
       "r.csv: UTF-16 text (byte-order mark FF FE); depthcue reads UTF-8: save the file as UTF-8"},
      {"the --dv column missing", [](const auto& dir) { return analyze(dir, "c,x\na,1\nb,2\n"); },
       "depthcue analyze: unknown column 'rt' in r.csv (columns: c, x)"},
      {"an empty file", [](const auto& dir) { return analyze(dir, ""); },
       "r.csv:1: empty file: expected a header row"},
      {"a missing file", [](const auto& dir) { return analyzeFile((dir / "no.csv").string()); },
       "no.csv: cannot open: No such file or directory"},
      {"a directory", [](const auto& dir) { return analyzeFile(makeDirectory(dir, "r.csv")); },
       "r.csv: not a regular file (a directory)"},
      {"a symlink loop", [](const auto& dir) { return analyzeFile(makeSymlinkLoop(dir, "r.csv")); },
       "r.csv: cannot open: Too many levels of symbolic links"},
      {"a FIFO (fault 7: blocked forever)",
       [](const auto& dir) { return analyzeFile(makeFifo(dir, "r.csv")); },
       "r.csv: not a regular file (a FIFO)"},
      {"/dev/zero (fault 7: grew without bound)",
       [](const auto&) { return analyzeFile("/dev/zero"); },
       "/dev/zero: not a regular file (a character device)"},
  };
  return table;
}

// ---- scene JSON: depthcue render-scene --display small.xml --scene FILE --out DIR -----------

std::vector<std::string> renderSceneFile(const SmallMonitorDir& dir, const std::string& file) {
  return {"render-scene", "--display", (dir / "small.xml").string(), "--scene",
          file,           "--out",     (dir / "out").string()};
}

std::vector<std::string> renderScene(const SmallMonitorDir& dir, const std::string& text) {
  return renderSceneFile(dir, dir.write("s.json", text));
}

// A scene of one volume of `dims`, as `depthcue stimulus cylinder` writes one.
std::string volumeScene(const std::string& dims) {
  return "{\n  \"kind\": \"cylinder\",\n  \"volumes\": [\n    {\"dims\": " + dims +
         ", \"spacingMm\": [1, 1, 1], \"centreMm\": [0, 0, 0], \"spinAxis\": [0, 1, 0], "
         "\"spinDegPerS\": 0}\n  ]\n}\n";
}

const std::vector<BadInput>& sceneTable() {
  static const std::vector<BadInput> table = {
      {"a number beyond double's range (fault 5: escaped as an internal error)",
       [](const auto& dir) {
         return renderScene(dir, "{\n  \"kind\": \"x\",\n  \"n\": 1e400\n}\n");
       },
       "s.json:3: not valid JSON: number overflow parsing '1e400'"},
      {"volume dims of -1 (fault 5: converted to unsigned)",
       [](const auto& dir) { return renderScene(dir, volumeScene("[-1, 4, 4]")); },
       "s.json: field 'volumes[0].dims': must be three whole numbers of voxels, each at least 1"},
      {"volume dims of 1e30 (fault 5: converted to unsigned)",
       [](const auto& dir) { return renderScene(dir, volumeScene("[1e30, 4, 4]")); },
       "s.json: field 'volumes[0].dims': must be three whole numbers of voxels, each at least 1"},
      {"a required key missing",
       [](const auto& dir) { return renderScene(dir, "{\n  \"volumes\": []\n}\n"); },
       "s.json: field 'kind': required"},
      {"a key of the wrong type",
       [](const auto& dir) { return renderScene(dir, "{\n  \"kind\": 7\n}\n"); },
       "s.json: field 'kind': must be a string"},
      {"arrays nested a million deep",
       [](const auto& dir) { return renderScene(dir, nested("[", "", "]")); },
       "s.json:1: not a scene: nested deeper than 64 levels"},
      {"objects nested a million deep",
       [](const auto& dir) { return renderScene(dir, nested("{\"a\":", "0", "}")); },
       "s.json:1: not a scene: nested deeper than 64 levels"},
      {"cut off in the middle",
       [](const auto& dir) { return renderScene(dir, "{\n  \"kind\": \"x\",\n  \"vol"); },
       "s.json:3: not valid JSON: syntax error while parsing object key - invalid string: missing "
       "closing quote; last read: '\"vol'; expected string literal"},
      {"UTF-16 with a byte-order mark",
       [](const auto& dir) { return renderScene(dir, utf16le("{\"kind\": \"x\"}\n")); },
       "s.json: UTF-16 text (byte-order mark FF FE); depthcue reads UTF-8: save the file as UTF-8"},
      {"a NUL byte in a string",
       [](const auto& dir) { return renderScene(dir, std::string("{\"kind\": \"x\0y\"}\n", 16)); },
       "s.json:1:12: NUL byte: not a text file, or a damaged one"},
      {"an empty file", [](const auto& dir) { return renderScene(dir, ""); },
       "s.json:1: not valid JSON: syntax error while parsing value - unexpected end of input; "
       "expected '[', '{', or a literal"},
      {"a missing file",
       [](const auto& dir) { return renderSceneFile(dir, (dir / "no.json").string()); },
       "no.json: cannot open: No such file or directory"},
      {"a directory",
       [](const auto& dir) { return renderSceneFile(dir, makeDirectory(dir, "s.json")); },
       "s.json: not a regular file (a directory)"},
      {"a symlink loop",
       [](const auto& dir) { return renderSceneFile(dir, makeSymlinkLoop(dir, "s.json")); },
       "s.json: cannot open: Too many levels of symbolic links"},
      {"a FIFO (fault 7: blocked forever)",
       [](const auto& dir) { return renderSceneFile(dir, makeFifo(dir, "s.json")); },
       "s.json: not a regular file (a FIFO)"},
      {"/dev/zero (fault 7: grew without bound)",
       [](const auto& dir) { return renderSceneFile(dir, "/dev/zero"); },
       "/dev/zero: not a regular file (a character device)"},
  };
  return table;
}

} // namespace

TEST_CASE("the protocol reader's bad-input table: exit 2, one located line, bounded memory "
          "and time") {
  checkTable("protocol", protocolTable());
}

TEST_CASE("a protocol's DTD entities stay inert: not expanded, no outside file read") {
  for (const BadInput& row : inertProtocolTable()) {
    DYNAMIC_SECTION(row.what) {
      const SmallMonitorDir dir("inert-protocol");
      const auto result = depthcue::test::runDepthcueBounded(
          row.command(dir), {std::chrono::seconds(20), kAddressSpaceGrowthBytes});
      INFO("stderr: " << result.err);
      CHECK(result.exitCode == 0);
      CHECK(result.out.rfind(row.message + " (", 0) == 0);
      CHECK(result.peakResidentKiB < kPeakResidentLimitKiB);
    }
  }
}

TEST_CASE("the display reader's bad-input table: exit 2, one located line, bounded memory and "
          "time") {
  checkTable("display", displayTable());
}

TEST_CASE("the result CSV reader's bad-input table: exit 2, one located line, bounded memory "
          "and time") {
  checkTable("csv", csvTable());
}

TEST_CASE("the scene JSON reader's bad-input table: exit 2, one located line, bounded memory "
          "and time") {
  checkTable("scene", sceneTable());
}

// What validate refuses of a plan, run refuses too, and before a session file exists: the
// too-dense structure once failed at its first trial, leaving an aborted session behind.
TEST_CASE("run refuses a trial its controller cannot prepare before it creates a session file",
          "[gl]") {
  const SmallMonitorDir dir("run-unplaceable");
  const std::string protocol = dir.write("p.xml", branchCounting({{"branches", "1000"}}));
  const fs::path out = dir / "results";
  depthcue::test::checkOneLineError(
      {"run", protocol, "--subject", "1", "--out", out.string()},
      dir.path().string() +
          "/p.xml:16:3: trial 1 (seed 15621184685966023): branch structure: min distance 0.05 "
          "leaves no room for the target branch (branch 690 has no line; 2604 vertices "
          "unplaced); use a smaller min distance");
  CHECK_FALSE(fs::exists(out));
}

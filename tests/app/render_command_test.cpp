#include "depthcue/results/csv_reader.hpp"
#include "file_bytes.hpp"
#include "protocol_xml.hpp"
#include "run_command.hpp"
#include "session_fixtures.hpp"

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>
#include <vector>

using depthcue::test::runDepthcue;
using depthcue::test::runDepthcueOk;
using depthcue::test::SmallMonitorDir;
namespace fs = std::filesystem;

namespace {

// The render tests' protocol without its design: its model observers answer on the 2D monitor
// and on the light field alike.
depthcue::test::ProtocolXml renderXml(const std::string& display) {
  using namespace depthcue::test;
  const auto observerOn = [](const std::string& kind, const std::string& seed) {
    return modelObserver(kind, seed, psychometric("20", "8", "0.02"), reactionTime("900", "0.3"));
  };
  ProtocolXml xml;
  xml.name("render test").display(display).set("exposure", "durationMs", "50");
  return xml.set("seed", "value", "3")
      .modelObservers({observerOn("monitor-2d", "5"), observerOn("light-field", "6")});
}

// Two depths, two shuffled repetitions.
depthcue::test::ProtocolXml fixedXml(const std::string& display = "small.xml") {
  return renderXml(display).levels("depthMm", {"40", "6"}).design("2", "shuffled");
}

// One staircase of four trials.
depthcue::test::ProtocolXml adaptiveXml() {
  return renderXml("small.xml")
      .adaptive(
          "alternate",
          {R"(<staircase id="s" parameter="depthMm" start="30" up="1" down="1" stepSizes="5" min="1" max="100" maxTrials="4" thresholdReversals="1"/>)"});
}

// Runs `depthcue run PROTOCOL --subject SUBJECT --out <dir>/out`, which must succeed; returns
// <dir>/out/<csvName>, the session file it writes.
fs::path sessionFile(const SmallMonitorDir& dir, const fs::path& protocol,
                     const std::string& subject, const std::string& csvName) {
  runDepthcueOk(
      {"run", protocol.string(), "--subject", subject, "--out", (dir.path() / "out").string()});
  return dir.path() / "out" / csvName;
}

std::string digestOfRow(const fs::path& csv, std::size_t trial) {
  const depthcue::results::Table t = depthcue::results::readCsvFile(csv);
  for (std::size_t r = 0; r < t.rowCount(); ++r) {
    if (t.cell(r, t.columnIndex("trial")) == std::to_string(trial)) {
      return std::string(t.cell(r, t.columnIndex("stimulus_digest")));
    }
  }
  return {};
}

} // namespace

TEST_CASE("render reproduces the stimulus digest of a session's row", "[gl]") {
  const SmallMonitorDir dir("render-digest");
  const fs::path protocol = fixedXml().writeTo(dir.path() / "fixed.xml");
  const fs::path csv = sessionFile(dir, protocol, "S02", "fixed_S02.csv");
  for (std::size_t trial : {0u, 3u}) {
    const std::string digest = digestOfRow(csv, trial);
    REQUIRE(digest.size() == 16);
    const auto bySubject =
        runDepthcue({"render", protocol.string(), "--trial", std::to_string(trial), "--subject",
                     "S02", "--out", (dir.path() / "r").string()});
    INFO(bySubject.err);
    REQUIRE(bySubject.exitCode == 0);
    CHECK(bySubject.out.find("digest " + digest + "\n") != std::string::npos);
    CHECK(fs::exists(dir.path() / "r" / "monitor.png"));
    CHECK(fs::exists(dir.path() / "r" / "manifest.json"));
    const auto byResults =
        runDepthcue({"render", protocol.string(), "--trial", std::to_string(trial), "--results",
                     csv.string(), "--frame", "2", "--out", (dir.path() / "r2").string()});
    REQUIRE(byResults.exitCode == 0);
    CHECK(byResults.out.find("digest matches " + csv.string() + "'s row for trial " +
                             std::to_string(trial)) != std::string::npos);
  }
}

TEST_CASE("render re-renders an adaptive trial at the level its session recorded", "[gl]") {
  const SmallMonitorDir dir("render-adaptive");
  const fs::path protocol = adaptiveXml().writeTo(dir.path() / "stair.xml");
  const fs::path csv = sessionFile(dir, protocol, "S01", "stair_S01.csv");
  const auto r = runDepthcueOk({"render", protocol.string(), "--trial", "3", "--results",
                                csv.string(), "--out", (dir.path() / "r").string()});
  CHECK(r.out.find("digest " + digestOfRow(csv, 3) + "\n") != std::string::npos);
  const auto noLevel = runDepthcue({"render", protocol.string(), "--trial", "3", "--subject", "S01",
                                    "--out", (dir.path() / "r").string()});
  CHECK(noLevel.exitCode == 2);
  CHECK(noLevel.err == "depthcue render: --trial 3: its level comes from adaptive track 's' at "
                       "run time; pass --results FILE (the session's CSV) to re-render it\n");
}

TEST_CASE("render of a light field trial writes every view, the framelets and the simulator's "
          "image",
          "[gl]") {
  const SmallMonitorDir dir("render-lightfield");
  const fs::path protocol =
      fixedXml(std::string(DEPTHCUE_SOURCE_DIR) + "/protocols/displays/holovizio-96.xml")
          .writeTo(dir.path() / "lf.xml");
  const auto r = runDepthcueOk({"render", protocol.string(), "--trial", "1", "--subject", "S01",
                                "--out", (dir.path() / "r").string()});
  CHECK(fs::exists(dir.path() / "r" / "views" / "view_000.png"));
  CHECK(fs::exists(dir.path() / "r" / "views" / "view_095.png"));
  CHECK_FALSE(fs::exists(dir.path() / "r" / "views" / "view_096.png"));
  CHECK(fs::exists(dir.path() / "r" / "framelets" / "framelet_0.png"));
  CHECK(fs::exists(dir.path() / "r" / "simulated_design_viewer.png"));
}

TEST_CASE("render reports every usage and input error in one line") {
  const SmallMonitorDir dir("render-errors");
  const std::string p = fixedXml().writeTo(dir.path() / "fixed.xml").string();
  const std::string out = (dir.path() / "r").string();
  const auto check = depthcue::test::checkOneLineError;
  check({"render"}, "depthcue render: missing PROTOCOL.xml");
  check({"render", p, "--subject", "S1", "--out", out},
        "depthcue render: --trial N is required (the trial index, 0-based, as in the results' "
        "'trial')");
  check({"render", p, "--trial", "0", "--subject", "S1"}, "depthcue render: --out DIR is required");
  check({"render", p, "--trial", "0", "--out", out},
        "depthcue render: give either --subject ID or --results FILE (the session's CSV), not "
        "both or neither");
  check({"render", p, "--trial", "0", "--subject", "S1", "--results", "x.csv", "--out", out},
        "depthcue render: give either --subject ID or --results FILE (the session's CSV), not "
        "both or neither");
  check({"render", p, "--trial", "-1", "--subject", "S1", "--out", out},
        "depthcue render: --trial -1: must be >= 0");
  check({"render", p, "--trial", "4", "--subject", "S1", "--out", out},
        "depthcue render: --trial 4: the session has 4 trials (0 to 3)");
  check({"render", p, "--trial", "0", "--frame", "3", "--subject", "S1", "--out", out},
        "depthcue render: --frame 3: the exposure has 3 frame(s) (0 to 2)");
  check({"render", p, "--trial", "x", "--subject", "S1", "--out", out},
        "depthcue render: --trial: 'x' is not a whole number");
  check({"render", p, "--trial", "0", "--subject", "abc", "--out", out},
        "subject id 'abc' has no number (needed for counterbalancing and seeding)");
  // render needs these eight columns before it looks for the row (a session file has them all).
  const std::string columns =
      "trial,subject,display,adaptive,stimulus_level,stimulus_digest,protocol_sha256,trial_seed\n";
  std::ofstream(dir.path() / "rows.csv") << columns << "1,S1,small monitor,,,0011,,\n";
  check(
      {"render", p, "--trial", "0", "--results", (dir.path() / "rows.csv").string(), "--out", out},
      (dir.path() / "rows.csv").string() + ": has no row for trial 0");
  std::ofstream(dir.path() / "cols.csv") << "trial,subject\n0,S1\n";
  check(
      {"render", p, "--trial", "0", "--results", (dir.path() / "cols.csv").string(), "--out", out},
      (dir.path() / "cols.csv").string() + ":1: no column 'display'; not a depthcue session file");
  std::ofstream(dir.path() / "disp.csv") << columns << "0,S1,big monitor,,,0011,,\n";
  check(
      {"render", p, "--trial", "0", "--results", (dir.path() / "disp.csv").string(), "--out", out},
      (dir.path() / "disp.csv").string() +
          ": trial 0 ran on display 'big monitor', not 'small monitor' (pass that display's "
          "file with --display)");
}

TEST_CASE("the rotating cylinder's frames follow time while its digest stays", "[gl]") {
  const SmallMonitorDir dir("render-cylinder");
  using depthcue::test::XmlElement;
  const fs::path protocol =
      depthcue::test::ProtocolXml{}
          .name("cylinder test")
          .experiment("rotating-cylinder", {{"speedDegPerS", "90"}, {"volumeSize", "16"}})
          .display("small.xml")
          .levels("rendering", {"xray", "mip"})
          .design("1", "sequential")
          .set("exposure", "durationMs", "50")
          .set("seed", "value", "8")
          .modelObservers({depthcue::test::modelObserver(
              "monitor-2d", "1", XmlElement{"accuracy", {{"pCorrect", "0.56"}}},
              depthcue::test::reactionTime("900", "0.3"))})
          .writeTo(dir.path() / "cyl.xml");
  const fs::path csv = sessionFile(dir, protocol, "1", "cyl_1.csv");
  std::vector<std::string> images;
  for (const char* frame : {"0", "2"}) {
    const fs::path out = dir.path() / (std::string("f") + frame);
    const auto r = runDepthcue({"render", protocol.string(), "--trial", "1", "--results",
                                csv.string(), "--frame", frame, "--out", out.string()});
    INFO(r.err);
    REQUIRE(r.exitCode == 0);
    CHECK(r.out.find("digest matches") != std::string::npos);
    images.push_back(depthcue::test::readBytes(out / "monitor.png"));
  }
  REQUIRE(images[0].size() > 0);
  // 2 frames at 60 Hz = 1/30 s at 90 deg/s: the cylinder has turned 3 degrees.
  CHECK(images[0] != images[1]);
}

TEST_CASE("render refuses a results row of another protocol or seed before writing anything",
          "[gl]") {
  const SmallMonitorDir dir("render-mismatch");
  const fs::path protocol = fixedXml().writeTo(dir.path() / "fixed.xml");
  const fs::path csv = sessionFile(dir, protocol, "S02", "fixed_S02.csv");
  const depthcue::results::Table t = depthcue::results::readCsvFile(csv);
  std::size_t row0 = t.rowCount();
  for (std::size_t r = 0; r < t.rowCount(); ++r) {
    if (t.cell(r, t.columnIndex("trial")) == "0") {
      row0 = r;
    }
  }
  REQUIRE(row0 < t.rowCount());
  const std::string line = std::to_string(row0 + 2); // the header is line 1
  const fs::path out = dir.path() / "r";

  SECTION("a protocol edited since the session") {
    const std::string sha = std::string(t.cell(row0, t.columnIndex("protocol_sha256")));
    std::ofstream(protocol, std::ios::app) << "<!-- edited -->\n";
    const auto r = runDepthcue({"render", protocol.string(), "--trial", "0", "--results",
                                csv.string(), "--out", out.string()});
    CHECK(r.exitCode == 2);
    CHECK(r.err.rfind(csv.string() + ":" + line +
                          ": column 'protocol_sha256': written by a protocol with SHA-256 " + sha +
                          "; ",
                      0) == 0);
    CHECK(r.err.find("(render with the protocol file the session ran)\n") != std::string::npos);
  }
  SECTION("a trial seed that is not the plan's") {
    const std::string seed = std::string(t.cell(row0, t.columnIndex("trial_seed")));
    std::string text = depthcue::test::readBytes(csv);
    const std::size_t at = text.find("," + seed + ",");
    REQUIRE(at != std::string::npos);
    text.replace(at, seed.size() + 2, ",12345,");
    depthcue::test::writeBytes(csv, text);
    const auto r = runDepthcue({"render", protocol.string(), "--trial", "0", "--results",
                                csv.string(), "--out", out.string()});
    CHECK(r.exitCode == 2);
    CHECK(r.err == csv.string() + ":" + line +
                       ": column 'trial_seed': '12345' differs from the plan's seed " + seed +
                       " for trial 0\n");
  }
  CHECK_FALSE(fs::exists(out));
}

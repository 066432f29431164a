#include "file_bytes.hpp"
#include "protocol_xml.hpp"
#include "run_command.hpp"
#include "temp_files.hpp"

#include "depthcue/results/csv_reader.hpp"

#include <catch2/catch.hpp>
#include <filesystem>
#include <nlohmann/json.hpp>

using depthcue::test::checkOneLineError;
using depthcue::test::runDepthcueOk;
using depthcue::test::TempDir;
namespace fs = std::filesystem;

namespace {

const std::string kSource = DEPTHCUE_SOURCE_DIR;
const std::string kHoloVizio = kSource + "/protocols/displays/holovizio-96.xml";
const std::string kFocusProtocol = kSource + "/protocols/experiments/focus_squares.xml";

// The 24-inch monitor at half its resolution: the same millimetres, a quarter of the pixels.
constexpr const char* kHalfMonitorXml =
    R"(<depthcue-display version="1" kind="monitor-2d" name="half monitor">
  <screen widthMm="531.36" heightMm="298.89" widthPx="960" heightPx="540" refreshHz="60"/>
  <viewing distanceMm="600" projection="perspective"/>
</depthcue-display>)";

nlohmann::json analyzeJson(const fs::path& dir, std::vector<std::string> extra = {}) {
  std::vector<std::string> args{"analyze",
                                "focus-stack",
                                (dir / "focus_stack.csv").string(),
                                "--photos",
                                (dir / "photos").string(),
                                "--format",
                                "json",
                                "--bootstrap",
                                "200"};
  args.insert(args.end(), extra.begin(), extra.end());
  return nlohmann::json::parse(runDepthcueOk(args).out);
}

std::vector<std::string> splitLines(const std::string& text) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t end = text.find('\n', start);
    out.push_back(text.substr(start, end - start));
    start = end == std::string::npos ? text.size() : end + 1;
  }
  return out;
}

// The line of `text` that holds `part` (empty when none does).
std::string lineWith(const std::string& text, const std::string& part) {
  const std::size_t at = text.find(part);
  if (at == std::string::npos) {
    return {};
  }
  const std::size_t begin = text.rfind('\n', at) + 1; // npos + 1 == 0
  return text.substr(begin, text.find('\n', at) - begin);
}

const nlohmann::json& measure(const nlohmann::json& report, const std::string& name) {
  for (const auto& m : report["measures"]) {
    if (m["measure"] == name) {
      return m;
    }
  }
  FAIL("no measure " << name);
  static const nlohmann::json none;
  return none;
}

} // namespace

TEST_CASE("on a 2D monitor every square of a simulated focus stack peaks at the screen", "[gl]") {
  const TempDir dir("focus-monitor");
  depthcue::test::writeBytes(dir.path() / "half.xml", kHalfMonitorXml);
  const fs::path out = dir.path() / "stack";
  const auto made =
      runDepthcueOk({"display", "focus-stack", kFocusProtocol, "--display",
                     (dir.path() / "half.xml").string(), "--aperture-mm", "25", "--samples", "12",
                     "--focus-mm", "540,570,600,630,660", "--out", out.string()});
  CHECK(made.out.find("trial_002_600mm.png (focus 600 mm)") != std::string::npos);
  const depthcue::results::Table table = depthcue::results::readCsvFile(out / "focus_stack.csv");
  REQUIRE(table.rowCount() == 5);
  CHECK(table.cell(3, table.columnIndex("response")) == "630 mm");
  CHECK(table.cell(0, table.columnIndex("experiment")) == "focus-squares");

  // The display (and so the camera at its 600 mm viewer) comes from the session's sidecar.
  const auto report = analyzeJson(out);
  CHECK(report["camera_mm"] == nlohmann::json::array({0.0, 0.0, 600.0}));
  for (const auto& m : report["measures"]) {
    INFO(m["measure"]);
    REQUIRE(m["squares"].size() == 9);
    for (const auto& square : m["squares"]) {
      CHECK(std::abs(square["peak_focus_mm"].get<double>() - 600.0) < 5.0);
    }
    const double slope = m["peak_on_depth"]["slope"];
    CHECK(std::abs(slope) < 0.02);
  }
}

TEST_CASE("through the HoloVizio model the vertical edges focus at their depth, the horizontal at "
          "the screen",
          "[gl]") {
  const TempDir dir("focus-lf");
  const fs::path out = dir.path() / "stack";
  runDepthcueOk({"display", "focus-stack", kFocusProtocol, "--aperture-mm", "60", "--samples", "24",
                 "--width", "500", "--height", "400", "--focus-mm",
                 "900,920,940,960,980,1000,1020,1040,1060,1080,1100", "--out", out.string()});
  // Squares at z = -60, 0 and 60 mm focus at 1060, 1000 and 940 mm for a camera at 1000 mm.
  const auto vertical = analyzeJson(out, {"--edges", "vertical"});
  const auto& tenengrad = measure(vertical, "tenengrad");
  for (const auto& square : tenengrad["squares"]) {
    const double depth = square["depth_mm"];
    CHECK(std::abs(square["peak_focus_mm"].get<double>() - (1000.0 - depth)) < 12.0);
  }
  const double slope = tenengrad["peak_on_depth"]["slope"];
  CHECK(slope < -0.85);
  CHECK(slope > -1.2);

  const auto horizontal = analyzeJson(out, {"--edges", "horizontal"});
  const double flat = measure(horizontal, "tenengrad")["peak_on_depth"]["slope"];
  CHECK(std::abs(flat) < 0.1);
}

TEST_CASE("a real focus-squares session with its photos is analysed from its own rows", "[gl]") {
  // `depthcue run` records the focus distance entered for each trial; the photos are named
  // after the trials.
  const TempDir dir("focus-session");
  depthcue::test::writeBytes(dir.path() / "half.xml", kHalfMonitorXml);
  const fs::path protocol = depthcue::test::ProtocolXml{}
                                .name("focus session")
                                .experiment("focus-squares", {})
                                .display("half.xml")
                                .levels("focusSetting", {"a", "b", "c", "d", "e"})
                                .design("1", "sequential")
                                .set("exposure", "durationMs", "17")
                                .set("exposure", "after", "hold")
                                .drop("responses")
                                .set("seed", "value", "1")
                                .modelObservers({})
                                .writeTo(dir.path() / "focus.xml");
  runDepthcueOk({"run", protocol.string(), "--subject", "1", "--out", (dir.path() / "out").string(),
                 "--focus-settings", "54 cm,570 mm,0.6 m,630,66cm"});
  runDepthcueOk({"display", "focus-stack", protocol.string(), "--aperture-mm", "25", "--samples",
                 "8", "--focus-mm", "540,570,600,630,660", "--out",
                 (dir.path() / "stack").string()});
  const auto r =
      runDepthcueOk({"analyze", "focus-stack", (dir.path() / "out" / "focus_1.csv").string(),
                     "--photos", (dir.path() / "stack" / "photos").string(), "--bootstrap", "0"});
  // The distances entered in cm, m and bare mm all read as millimetres.
  CHECK(lineWith(r.out, "trial_000_540mm.png").ends_with(" 540     session"));
  CHECK(lineWith(r.out, "trial_003_630mm.png").ends_with(" 630     session"));
  CHECK(lineWith(r.out, "trial_004_660mm.png").ends_with(" 660     session"));
  CHECK(r.out.find("peak focus on depth: slope") != std::string::npos);
}

TEST_CASE("analyze focus-stack names what is wrong with a session, its photos or its scene") {
  const TempDir dir("focus-errors");
  const fs::path csv = dir.path() / "s.csv";
  const fs::path photos = dir.path() / "photos";
  fs::create_directories(photos);
  depthcue::test::writeBytes(csv, "trial,experiment,response,protocol_sha256\n"
                                  "0,focus-squares,near,abc\n");
  const std::string c = csv.string();
  const std::string p = photos.string();
  checkOneLineError({"analyze", "focus-stack", c},
                    "depthcue analyze: --photos DIR is required (the folder of the session's "
                    "photos)");
  checkOneLineError({"analyze", "focus-stack", c, "--photos", p, "--edges", "diagonal"},
                    "depthcue analyze: --edges 'diagonal': expected all, vertical or horizontal");
  checkOneLineError({"analyze", "focus-stack", c, "--photos", p, "--peak-fit", "cubic"},
                    "depthcue analyze: --peak-fit 'cubic': expected gaussian or parabola");
  checkOneLineError({"analyze", "focus-stack", c, "--photos", p, "--bootstrap", "1"},
                    "depthcue analyze: --bootstrap 1: must be 0 (none) or 2 to 1000000");
  checkOneLineError({"analyze", "focus-stack", c, "--photos", p},
                    c + ":2: column 'trial': trial 0: 0 photos in " + p +
                        " named trial_000* (.png, .jpg, .jpeg, .tif, .tiff); need exactly one");
  depthcue::test::writeBytes(photos / "trial_000_near.png", "not a png");
  checkOneLineError({"analyze", "focus-stack", c, "--photos", p},
                    c + ":2: column 'response': 'near' is not a focus distance (a number in mm, "
                        "or with mm, cm or m), and trial_000_near.png has no EXIF "
                        "SubjectDistance");
  depthcue::test::writeBytes(csv, "trial,experiment,response,protocol_sha256\n"
                                  "0,depth-discrimination,600,abc\n");
  checkOneLineError({"analyze", "focus-stack", c, "--photos", p},
                    c + ":2: column 'experiment': 'depth-discrimination'; a focus stack is a "
                        "focus-squares session");
  depthcue::test::writeBytes(csv, "trial,experiment,response,protocol_sha256\n"
                                  "0,focus-squares,600,abc\n");
  checkOneLineError({"analyze", "focus-stack", c, "--photos", p},
                    "depthcue analyze: " + c +
                        ": its sidecar names no protocol; pass --protocol FILE or --scene "
                        "SCENE.json");
  // A session that did not complete is analysed with a note (here its protocol is gone too).
  depthcue::test::writeBytes(dir.path() / "s.json",
                             "{\n  \"protocol\": \"gone.xml\",\n  \"status\": \"aborted\"\n}\n");
  const auto aborted = depthcue::test::runDepthcue({"analyze", "focus-stack", c, "--photos", p});
  CHECK(aborted.exitCode == 2);
  CHECK(aborted.err.rfind(c + ": its sidecar says the session is 'aborted'; analysing the 1 row "
                              "it holds\n",
                          0) == 0);
  fs::remove(dir.path() / "s.json");
  // A scene drawn without markers cannot locate a photo.
  const auto scene = runDepthcueOk({"stimulus", "focus-squares"});
  depthcue::test::writeBytes(dir.path() / "scene.json", scene.out);
  checkOneLineError({"analyze", "focus-stack", c, "--photos", p, "--scene",
                     (dir.path() / "scene.json").string(), "--camera", "0,0,1000"},
                    "depthcue analyze: " + (dir.path() / "scene.json").string() +
                        ": the scene has 0 filled markers on the screen plane; a focus stack "
                        "needs 4 (focus-squares parameter markerSizeMm > 0)");
}

TEST_CASE("display photograph and focus-stack refuse what a camera cannot do") {
  const TempDir dir("focus-usage");
  const std::string out = (dir.path() / "o").string();
  checkOneLineError({"display", "focus-stack", kFocusProtocol, "--aperture-mm", "20", "--focus-mm",
                     "900,1000", "--out", out},
                    "depthcue display: --focus-mm: 2 setting(s); a focus stack needs 3 to 100");
  checkOneLineError({"display", "focus-stack", kFocusProtocol, "--aperture-mm", "20", "--focus-mm",
                     "900,x,1000", "--out", out},
                    "depthcue display: --focus-mm: 'x' is not a focus distance (a number of mm "
                    "> 0)");
  checkOneLineError(
      {"display", "focus-stack", kFocusProtocol, "--focus-mm", "900,950,1000", "--out", out},
      "depthcue display: --aperture-mm A is required (the lens's aperture "
      "diameter)");
  checkOneLineError({"display", "focus-stack", kFocusProtocol, "--aperture-mm", "20", "--samples",
                     "0", "--focus-mm", "900,950,1000", "--out", out},
                    "depthcue display: --samples 0: must be between 1 and 4096");
  checkOneLineError({"display", "focus-stack", kFocusProtocol, "--aperture-mm", "20", "--camera",
                     "0,0,-5", "--focus-mm", "900,950,1000", "--out", out},
                    "depthcue display: --camera: z = -5 mm is not in front of the screen (z > 0)");
  const std::string depthProtocol = kSource + "/protocols/experiments/depth_discrimination.xml";
  const auto wrong =
      depthcue::test::runDepthcue({"display", "focus-stack", depthProtocol, "--aperture-mm", "20",
                                   "--focus-mm", "900,950,1000", "--out", out});
  CHECK(wrong.exitCode == 2);
  CHECK(wrong.err.find("experiment is 'depth-discrimination'; a focus stack needs focus-squares") !=
        std::string::npos);
  CHECK_FALSE(fs::exists(out + "/focus_stack.csv"));
  checkOneLineError({"display", "photograph", kHoloVizio, "--scene", "s.json", "--aperture-mm",
                     "20", "--out", out + ".png"},
                    "depthcue display: --focus-mm F is required (the focus distance)");
  checkOneLineError({"display", "focus-stack", kFocusProtocol, "--aperture-mm", "20", "--focus-mm",
                     "900,950,900", "--out", out},
                    "depthcue display: --focus-mm: 900 mm is given twice");
  checkOneLineError({"display", "photograph", kHoloVizio, "--scene", "s.json", "--aperture-mm",
                     "20", "--focus-mm", "200000", "--out", out + ".png"},
                    "depthcue display: --focus-mm 200000: must be > 0 and at most 100 times the "
                    "camera's distance (100000 mm)");
  // An --out that already holds a stack is refused before anything is rendered or written.
  fs::create_directories(out);
  depthcue::test::writeBytes(out + "/focus_stack.csv", "kept\n");
  const auto again =
      depthcue::test::runDepthcue({"display", "focus-stack", kFocusProtocol, "--aperture-mm", "20",
                                   "--focus-mm", "900,950,1000", "--out", out});
  CHECK(again.exitCode == 2);
  CHECK(again.err == out + "/focus_stack.csv: already exists; a focus stack is never overwritten "
                           "(choose another --out)\n");
  CHECK(depthcue::test::readBytes(out + "/focus_stack.csv") == "kept\n");
  CHECK_FALSE(fs::exists(out + "/photos"));
}

TEST_CASE("display accommodation finds no cue on a 2D monitor and one on the HoloVizio model",
          "[gl]") {
  const TempDir dir("focus-accommodation");
  depthcue::test::writeBytes(dir.path() / "half.xml", kHalfMonitorXml);
  const auto monitor = runDepthcueOk(
      {"display", "accommodation", (dir.path() / "half.xml").string(), "--apertures-mm", "10,40",
       "--depths-mm", "40", "--repeats", "2", "--max-samples", "16"});
  CHECK(monitor.out.find("squares at +-40 mm: smallest aperture with a measurable cue: none up "
                         "to the widest aperture") != std::string::npos);
  const auto lightField =
      runDepthcueOk({"display", "accommodation", kHoloVizio, "--apertures-mm", "60,8",
                     "--depths-mm", "60", "--repeats", "2", "--max-samples", "32", "--width", "500",
                     "--height", "400", "--format", "csv"});
  // depth, aperture, samples, repeat, slope, ci_low, ci_high, significant, measurable: the 8 mm
  // rows first.
  const auto rows = splitLines(lightField.out);
  REQUIRE(rows.size() == 5);
  CHECK(rows[0] ==
        "depth_mm,aperture_mm,samples,repeat,slope,ci_low,ci_high,significant,measurable");
  CHECK(rows[1].rfind("60,8,16,1,", 0) == 0);
  CHECK(rows[1].ends_with(",0"));
  CHECK(rows[3].rfind("60,60,32,1,", 0) == 0);
  CHECK(rows[3].ends_with(",1"));
}

TEST_CASE("display accommodation refuses a grid it cannot photograph") {
  checkOneLineError({"display", "accommodation", kHoloVizio, "--repeats", "1"},
                    "depthcue display: --repeats 1: must be between 2 and 1000");
  checkOneLineError({"display", "accommodation", kHoloVizio, "--measure", "entropy"},
                    "depthcue display: --measure 'entropy': expected tenengrad, "
                    "laplacian_variance or normalised_brenner");
  checkOneLineError({"display", "accommodation", kHoloVizio, "--depths-mm", "30,700"},
                    "depthcue display: --depths-mm 700: the nearest focus setting, -50 mm, must "
                    "be in front of the camera; the camera is 1000 mm from the screen");
  checkOneLineError({"display", "accommodation", kSource + "/protocols/displays/monitor-2d.xml",
                     "--depths-mm", "30,120"},
                    "depthcue display: --depths-mm 120: square 3 at z = 120 mm, seen from the "
                    "camera, comes within 4.6 mm of the marker at (-225, 75) mm; move the camera "
                    "back or the squares nearer the screen");
  checkOneLineError({"display", "accommodation", kHoloVizio, "--apertures-mm", "4,0"},
                    "depthcue display: --apertures-mm: '0' is not a number of mm > 0");
}

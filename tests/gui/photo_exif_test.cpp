// Camera photos as a lab has them: JPEG files whose EXIF block records the focus distance.
// Qt writes the JPEG; the EXIF segment is spliced in after its start-of-image marker.

#include "file_bytes.hpp"
#include "run_command.hpp"
#include "temp_files.hpp"

#include <QBuffer>
#include <QByteArray>
#include <QImage>
#include <catch2/catch.hpp>
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>

namespace fs = std::filesystem;

namespace {

// A little-endian TIFF block: IFD0 with the Exif IFD pointer, the Exif IFD with one
// SubjectDistance RATIONAL (numerator / denominator metres).
std::string exifSegment(std::uint32_t numerator, std::uint32_t denominator) {
  std::string t;
  const auto u16 = [&](unsigned v) {
    t.push_back(static_cast<char>(v & 0xFF));
    t.push_back(static_cast<char>((v >> 8) & 0xFF));
  };
  const auto u32 = [&](std::uint32_t v) {
    u16(v & 0xFFFF);
    u16(v >> 16);
  };
  t += "II";
  u16(42);
  u32(8);
  u16(1); // IFD0 at 8: one entry
  u16(0x8769);
  u16(4);
  u32(1);
  u32(26);
  u32(0);
  u16(1); // Exif IFD at 26
  u16(0x9206);
  u16(5);
  u32(1);
  u32(44);
  u32(0);
  u32(numerator); // the rational at 44
  u32(denominator);
  const std::string body = std::string("Exif\0\0", 6) + t;
  const std::size_t length = body.size() + 2;
  return std::string("\xFF\xE1", 2) + static_cast<char>(length >> 8) +
         static_cast<char>(length & 0xFF) + body;
}

// A focus stack of the focus squares on the 24-inch monitor at half its resolution (its
// viewer, and so the camera, at 600 mm), written to DIR/stack; the display file is DIR/half.xml.
fs::path simulatedStack(const fs::path& dir, const std::string& focusMm) {
  depthcue::test::writeBytes(dir / "half.xml",
                             R"(<depthcue-display version="1" kind="monitor-2d" name="half">
  <screen widthMm="531.36" heightMm="298.89" widthPx="960" heightPx="540" refreshHz="60"/>
  <viewing distanceMm="600" projection="perspective"/>
</depthcue-display>)");
  const fs::path stack = dir / "stack";
  const auto made = depthcue::test::runDepthcue(
      {"display", "focus-stack",
       std::string(DEPTHCUE_SOURCE_DIR) + "/protocols/experiments/focus_squares.xml", "--display",
       (dir / "half.xml").string(), "--aperture-mm", "25", "--samples", "8", "--focus-mm", focusMm,
       "--out", stack.string()});
  REQUIRE(made.exitCode == 0);
  return stack;
}

} // namespace

TEST_CASE("analyze focus-stack reads JPEG photos and takes their EXIF focus distance", "[gl]") {
  const depthcue::test::TempDir dir("focus-jpeg");
  // Uneven settings: 600 mm is neither the middle one nor the mean.
  const fs::path stack = simulatedStack(dir.path(), "520,560,600,620,660,700");
  // The JPEGs' EXIF says the focus, in metres; the session's own response is left as it is.
  const fs::path jpegs = dir.path() / "jpegs";
  fs::create_directories(jpegs);
  const std::uint32_t centimetres[6] = {52, 56, 60, 62, 66, 70};
  for (int i = 0; i < 6; ++i) {
    const std::string name =
        "trial_00" + std::to_string(i) + "_" + std::to_string(centimetres[i] * 10) + "mm";
    QImage image(QString::fromStdString((stack / "photos" / (name + ".png")).string()));
    REQUIRE_FALSE(image.isNull());
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    REQUIRE(image.save(&buffer, "JPEG", 95));
    const std::string jpeg(bytes.constData(), static_cast<std::size_t>(bytes.size()));
    REQUIRE(jpeg.substr(0, 2) == "\xFF\xD8");
    depthcue::test::writeBytes(jpegs / (name + ".jpg"), jpeg.substr(0, 2) +
                                                            exifSegment(centimetres[i], 100) +
                                                            jpeg.substr(2));
  }
  const auto analysed = depthcue::test::runDepthcue(
      {"analyze", "focus-stack", (stack / "focus_stack.csv").string(), "--photos", jpegs.string(),
       "--display", (dir.path() / "half.xml").string(), "--bootstrap", "0", "--format", "json"});
  REQUIRE(analysed.exitCode == 0);
  const auto report = nlohmann::json::parse(analysed.out);
  REQUIRE(report["photos"].size() == 6);
  for (int i = 0; i < 6; ++i) {
    CHECK(report["photos"][i]["focus_from"] == "exif");
    CHECK(report["photos"][i]["focus_mm"].get<double>() == Approx(centimetres[i] * 10.0));
  }
  for (const auto& square : report["measures"][1]["squares"]) {
    CHECK(std::abs(square["peak_focus_mm"].get<double>() - 600.0) < 6.0);
  }
}

TEST_CASE("analyze focus-stack reads TIFF photos", "[gl]") {
  const depthcue::test::TempDir dir("focus-tiff");
  const fs::path stack = simulatedStack(dir.path(), "560,600,620,680");
  const fs::path tiffs = dir.path() / "tiffs";
  fs::create_directories(tiffs);
  for (const auto& entry : fs::directory_iterator(stack / "photos")) {
    const QImage image(QString::fromStdString(entry.path().string()));
    REQUIRE(image.save(QString::fromStdString((tiffs / entry.path().stem()).string() + ".tif"),
                       "TIFF"));
  }
  const auto analysed = depthcue::test::runDepthcue(
      {"analyze", "focus-stack", (stack / "focus_stack.csv").string(), "--photos", tiffs.string(),
       "--display", (dir.path() / "half.xml").string(), "--bootstrap", "0", "--format", "json"});
  REQUIRE(analysed.exitCode == 0);
  const auto report = nlohmann::json::parse(analysed.out);
  CHECK(report["photos"][1]["file"].get<std::string>().ends_with("trial_001_600mm.tif"));
  CHECK(report["photos"][1]["focus_from"] == "session");
  for (const auto& square : report["measures"][1]["squares"]) {
    CHECK(square["peak_focus_mm"].get<double>() == Approx(600.0).margin(8.0));
  }
}

#include "depthcue/renderer/projector_correction.hpp"
#include "image_compare.hpp"
#include "temp_files.hpp"

#include <catch2/catch.hpp>
#include <filesystem>

using depthcue::test::imagesMatch;
using depthcue::test::TempDir;
using namespace depthcue::renderer;

namespace {

// The folder the tests write their tables to (each its own file names), removed at exit.
const TempDir& scratch() {
  static const TempDir dir("correction");
  return dir;
}

Image8 gradient(int w, int h) {
  Image8 image(w, h, 4);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      image.at(x, y, 0) = static_cast<std::uint8_t>(10 * x);
      image.at(x, y, 1) = static_cast<std::uint8_t>(10 * y);
      image.at(x, y, 2) = 100;
      image.at(x, y, 3) = 255;
    }
  }
  return image;
}

} // namespace

TEST_CASE("the identity correction leaves a view unchanged") {
  const Image8 view = gradient(12, 8);
  CHECK(imagesMatch(applyCorrection(view, identityCorrection(12, 8)), view, "identity-correction"));
}

TEST_CASE("a correction table shifts content and scales colour as it says") {
  const Image8 view = gradient(12, 8);
  CorrectionTable table = identityCorrection(12, 8);
  for (std::size_t i = 0; i < table.gain.size(); ++i) {
    table.sourceXPx[i] += 2.0f; // sample two pixels to the right
    table.gain[i] = 0.5f;
  }
  const Image8 out = applyCorrection(view, table);
  CHECK(out.at(3, 4, 0) == 25);  // view red at x = 5 is 50, halved
  CHECK(out.at(3, 4, 1) == 20);  // green 40 halved
  CHECK(out.at(3, 4, 3) == 255); // alpha is not a colour
}

TEST_CASE("a correction table survives its 16-bit PNG file") {
  const auto path = scratch() / "depthcue-correction.png";
  CorrectionTable table = identityCorrection(6, 4);
  table.sourceXPx[5] = 3.25f;
  table.gain[7] = 1.5f;
  writeCorrectionTable(path, table);
  const CorrectionTable back = loadCorrectionTable(path, 6, 4);
  CHECK(back.sourceXPx == table.sourceXPx);
  CHECK(back.sourceYPx == table.sourceYPx);
  CHECK(back.gain == table.gain);
  CHECK_THROWS_WITH(loadCorrectionTable(path, 320, 240),
                    path.string() + ": correction table is 6x4, the projector is 320x240");
}

TEST_CASE("an 8-bit PNG is refused as a correction table") {
  const auto path = scratch() / "depthcue-correction8.png";
  writePng(path, Image8(6, 4, 4));
  CHECK_THROWS_WITH(loadCorrectionTable(path, 6, 4),
                    path.string() + ": a correction table must be a 16-bit RGBA PNG");
}

TEST_CASE("a gain file next to a correction table scales red, green and blue separately") {
  const auto path = scratch() / "depthcue-correction-rgb.png";
  CHECK(channelGainPath(path) == scratch() / "depthcue-correction-rgb.gain.png");
  CorrectionTable table = identityCorrection(12, 8);
  table.gain.assign(table.gain.size(), 0.5f);
  table.channelGain.assign(table.gain.size(), {1.5f, 1.0f, 0.25f});
  writeCorrectionTable(path, table);
  REQUIRE(std::filesystem::exists(channelGainPath(path)));
  const CorrectionTable back = loadCorrectionTable(path, 12, 8);
  REQUIRE(back.channelGain.size() == table.channelGain.size());
  CHECK(back.channelGain == table.channelGain);
  const Image8 out = applyCorrection(gradient(12, 8), back);
  // View at (3, 4): red 30, green 40, blue 100; gains 0.5 × (1.5, 1, 0.25).
  CHECK(out.at(3, 4, 0) == 23); // 22.5 rounds away from zero
  CHECK(out.at(3, 4, 1) == 20);
  CHECK(out.at(3, 4, 2) == 13); // 12.5 rounds away from zero
  CHECK(out.at(3, 4, 3) == 255);
  // Writing the table without channel gains removes the gain file that went with it.
  writeCorrectionTable(path, identityCorrection(12, 8));
  CHECK_FALSE(std::filesystem::exists(channelGainPath(path)));
  CHECK(loadCorrectionTable(path, 12, 8).channelGain.empty());
}

TEST_CASE("a gain file of the wrong size or format is refused naming it") {
  const auto path = scratch() / "depthcue-correction-badgain.png";
  writeCorrectionTable(path, identityCorrection(6, 4));
  const auto gainPath = channelGainPath(path);
  writePng(gainPath, Image16(5, 4, 3));
  CHECK_THROWS_WITH(loadCorrectionTable(path, 6, 4),
                    gainPath.string() + ": colour gain table is 5x4, the projector is 6x4");
  writePng(gainPath, Image16(6, 4, 4));
  CHECK_THROWS_WITH(loadCorrectionTable(path, 6, 4),
                    gainPath.string() + ": a colour gain table must be a 16-bit RGB PNG");
}

TEST_CASE("a truncated correction table is reported as corrupt, naming the file") {
  const auto path = scratch() / "depthcue-correction-cut.png";
  writeCorrectionTable(path, identityCorrection(64, 48));
  // Keep the header and the start of the pixel data only.
  std::filesystem::resize_file(path, std::filesystem::file_size(path) / 2);
  CHECK_THROWS_WITH(loadCorrectionTable(path, 64, 48),
                    path.string() + ": corrupt or truncated PNG");
  std::filesystem::resize_file(path, 20); // signature and part of the IHDR chunk
  CHECK_THROWS_WITH(loadCorrectionTable(path, 64, 48),
                    path.string() + ": corrupt or truncated PNG");
}

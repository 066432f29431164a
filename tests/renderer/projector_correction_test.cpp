#include "depthcue/renderer/projector_correction.hpp"

#include <catch2/catch.hpp>
#include <filesystem>

using namespace depthcue::renderer;

namespace {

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
  CHECK(applyCorrection(view, identityCorrection(12, 8)).pixels == view.pixels);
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
  const auto path = std::filesystem::temp_directory_path() / "depthcue-correction.png";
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
  std::filesystem::remove(path);
}

TEST_CASE("an 8-bit PNG is refused as a correction table") {
  const auto path = std::filesystem::temp_directory_path() / "depthcue-correction8.png";
  writePng(path, Image8(6, 4, 4));
  CHECK_THROWS_WITH(loadCorrectionTable(path, 6, 4),
                    path.string() + ": a correction table must be a 16-bit RGBA PNG");
  std::filesystem::remove(path);
}

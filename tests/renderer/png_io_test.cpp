#include "depthcue/renderer/image.hpp"
#include "temp_files.hpp"

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <png.h>

using namespace depthcue::renderer;
using depthcue::test::TempDir;

TEST_CASE("an 8-bit RGBA PNG round-trips exactly") {
  const TempDir dir("png");
  Image8 image(5, 3, 4);
  for (std::size_t i = 0; i < image.pixels.size(); ++i) {
    image.pixels[i] = static_cast<std::uint8_t>(i * 7 % 256);
  }
  const auto path = dir / "round.png";
  writePng(path, image);
  const Image8 back = readPng(path);
  CHECK(back.width == 5);
  CHECK(back.height == 3);
  CHECK(back.channels == 4);
  CHECK(back.pixels == image.pixels);
  // No temporary file is left beside it.
  int entries = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir.path())) {
    ++entries;
  }
  CHECK(entries == 1);
}

TEST_CASE("a 16-bit PNG stores samples big-endian as the format requires") {
  const TempDir dir("png");
  Image16 image(2, 1, 1);
  image.pixels = {0x1234, 0xFFFE};
  const auto path = dir / "deep.png";
  writePng(path, image);
  // Read it with libpng directly, untransformed, to see the stored 16-bit values.
  std::FILE* file = std::fopen(path.c_str(), "rb");
  REQUIRE(file != nullptr);
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  png_init_io(png, file);
  png_read_info(png, info);
  CHECK(png_get_bit_depth(png, info) == 16);
  png_byte row[4] = {};
  png_read_row(png, row, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  std::fclose(file);
  CHECK(row[0] == 0x12);
  CHECK(row[1] == 0x34);
  CHECK(row[2] == 0xFF);
  CHECK(row[3] == 0xFE);
}

TEST_CASE("float images quantise by rounding and clamping") {
  ImageF image(3, 1, 1);
  image.pixels = {-0.5f, 0.5f, 2.0f};
  const Image8 eight = toImage8(image);
  CHECK(eight.pixels == std::vector<std::uint8_t>{0, 128, 255});
  const Image16 sixteen = toImage16(image);
  CHECK(sixteen.pixels == std::vector<std::uint16_t>{0, 32768, 65535});
}

TEST_CASE("reading a file that is not a PNG names the file") {
  const TempDir dir("png");
  const auto path = dir / "fake.png";
  std::ofstream(path) << "not a png at all";
  CHECK_THROWS_WITH(readPng(path), path.string() + ": not a PNG file");
  CHECK_THROWS_WITH(readPng(dir / "missing.png"), (dir / "missing.png").string() + ": cannot open");
}

TEST_CASE("a truncated PNG is reported as corrupt") {
  const TempDir dir("png");
  Image8 image(64, 64, 3);
  const auto path = dir / "cut.png";
  writePng(path, image);
  std::filesystem::resize_file(path, std::filesystem::file_size(path) / 2);
  CHECK_THROWS_WITH(readPng(path), path.string() + ": corrupt or truncated PNG");
}

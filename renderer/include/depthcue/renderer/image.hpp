#pragma once

// Plain CPU images (row 0 at the top, interleaved channels) and PNG input/output.

#include "depthcue/core/error.hpp"

#include <array>
#include <cstdint>
#include <filesystem>
#include <string_view>
#include <vector>

namespace depthcue::renderer {

template <typename T>
struct Image {
  int width = 0;
  int height = 0;
  int channels = 0; // 1 grey, 3 RGB, 4 RGBA
  std::vector<T> pixels;

  Image() = default;
  Image(int w, int h, int c)
      : width(w), height(h), channels(c), pixels(static_cast<std::size_t>(w) * h * c) {}

  T& at(int x, int y, int c) {
    return pixels[(static_cast<std::size_t>(y) * width + x) * channels + c];
  }
  const T& at(int x, int y, int c) const {
    return pixels[(static_cast<std::size_t>(y) * width + x) * channels + c];
  }
};

using Image8 = Image<std::uint8_t>;
using Image16 = Image<std::uint16_t>;
using ImageF = Image<float>;

// Writes an 8- or 16-bit PNG atomically (temporary file in the same folder, then rename), so
// an interrupted write never leaves a truncated image under the final name.
void writePng(const std::filesystem::path& path, const Image8& image);
void writePng(const std::filesystem::path& path, const Image16& image);
// Reads an 8-bit PNG (16-bit files are reduced to 8 bits); throws IoError / InputError.
Image8 readPng(const std::filesystem::path& path);

// What readPng16 accepts, and the words its errors use.
struct Png16Expectation {
  int widthPx = 0;
  int heightPx = 0;
  int channels = 4;                        // 3: RGB, 4: RGBA
  std::string_view what = "16-bit image";  // "{file}: a {what} must be a 16-bit RGBA PNG"
  std::string_view sizeOwner = "expected"; // "{file}: {what} is 6x4, {sizeOwner} is 8x8"
};
// Reads a 16-bit PNG of exactly the expected size and channels, checked from the header
// before any pixel memory is allocated (samples in native byte order); throws IoError when it
// cannot be opened, InputError for anything else.
Image16 readPng16(const std::filesystem::path& path, const Png16Expectation& expected);

// Bilinear sample of an 8-bit image at continuous pixel coordinates (u right, v down, pixel
// centres at +0.5), edges clamped: every channel's value on the 0 … 255 scale (channels past
// image.channels are 0). The one resampling rule of the simulator and the projector correction.
std::array<double, 4> sampleBilinear(const Image8& image, double u, double v);

// Float [0, 1] to 8 or 16 bits, rounding to nearest, clamping outside.
Image8 toImage8(const ImageF& image);
Image16 toImage16(const ImageF& image);

} // namespace depthcue::renderer

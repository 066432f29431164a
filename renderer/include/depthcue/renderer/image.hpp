#pragma once

// Plain CPU images (row 0 at the top, interleaved channels) and PNG input/output.

#include "depthcue/core/error.hpp"

#include <cstdint>
#include <filesystem>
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

// Float [0, 1] to 8 or 16 bits, rounding to nearest, clamping outside.
Image8 toImage8(const ImageF& image);
Image16 toImage16(const ImageF& image);

} // namespace depthcue::renderer

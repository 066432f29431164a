#include "depthcue/renderer/image.hpp"

#include "png_quiet.hpp"
#include <algorithm>
#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <fmt/format.h>
#include <memory>

#include <png.h>
#include <system_error>
#include <unistd.h>

namespace depthcue::renderer {

void quietPngError(png_structp png, png_const_charp) {
  png_longjmp(png, 1);
}

void quietPngWarning(png_structp, png_const_charp) {}

namespace {

struct FileCloser {
  void operator()(std::FILE* f) const {
    if (f != nullptr) {
      std::fclose(f);
    }
  }
};

int colourType(int channels) {
  switch (channels) {
  case 1:
    return PNG_COLOR_TYPE_GRAY;
  case 2:
    return PNG_COLOR_TYPE_GRAY_ALPHA;
  case 3:
    return PNG_COLOR_TYPE_RGB;
  case 4:
    return PNG_COLOR_TYPE_RGBA;
  default:
    throw Error(fmt::format("PNG: {} channels cannot be written", channels));
  }
}

template <typename T>
void writePngImpl(const std::filesystem::path& path, const Image<T>& image, int bitDepth) {
  if (image.width <= 0 || image.height <= 0) {
    throw Error(fmt::format("{}: cannot write an empty image", path.string()));
  }
  const std::filesystem::path temporary =
      path.parent_path() / fmt::format(".{}.{}.partial", path.filename().string(), getpid());
  std::FILE* raw = std::fopen(temporary.c_str(), "wb");
  if (raw == nullptr) {
    throw IoError(fmt::format("{}: cannot open for writing", path.string()));
  }
  std::unique_ptr<std::FILE, FileCloser> file(raw);
  png_structp png =
      png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, quietPngError, quietPngWarning);
  png_infop info = png_create_info_struct(png);
  // libpng reports errors by longjmp; nothing with a destructor is created past this point.
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    file.reset();
    std::filesystem::remove(temporary);
    throw IoError(fmt::format("{}: PNG write failed", path.string()));
  }
  png_init_io(png, file.get());
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width),
               static_cast<png_uint_32>(image.height), bitDepth, colourType(image.channels),
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  if (bitDepth == 16) {
    png_set_swap(png); // PNG stores 16-bit samples big-endian; ours are native little-endian
  }
  const std::size_t rowSamples = static_cast<std::size_t>(image.width) * image.channels;
  for (int y = 0; y < image.height; ++y) {
    auto* row = const_cast<T*>(image.pixels.data() + rowSamples * static_cast<std::size_t>(y));
    png_write_row(png, reinterpret_cast<png_bytep>(row));
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  if (std::fflush(file.get()) != 0 || fsync(fileno(file.get())) != 0) {
    file.reset();
    std::filesystem::remove(temporary);
    throw IoError(fmt::format("{}: cannot flush to disk", path.string()));
  }
  file.reset();
  std::error_code ec;
  std::filesystem::rename(temporary, path, ec);
  if (ec) {
    std::filesystem::remove(temporary);
    throw IoError(fmt::format("{}: cannot rename into place: {}", path.string(), ec.message()));
  }
}

template <typename T>
Image<T> quantise(const ImageF& image, double maxValue) {
  Image<T> out(image.width, image.height, image.channels);
  for (std::size_t i = 0; i < image.pixels.size(); ++i) {
    const double v = std::clamp(static_cast<double>(image.pixels[i]), 0.0, 1.0);
    out.pixels[i] = static_cast<T>(std::lround(v * maxValue));
  }
  return out;
}

} // namespace

void writePng(const std::filesystem::path& path, const Image8& image) {
  writePngImpl(path, image, 8);
}

void writePng(const std::filesystem::path& path, const Image16& image) {
  writePngImpl(path, image, 16);
}

Image8 readPng(const std::filesystem::path& path) {
  std::FILE* raw = std::fopen(path.c_str(), "rb");
  if (raw == nullptr) {
    throw IoError(fmt::format("{}: cannot open", path.string()));
  }
  std::unique_ptr<std::FILE, FileCloser> file(raw);
  png_byte signature[8] = {};
  if (std::fread(signature, 1, 8, file.get()) != 8 || png_sig_cmp(signature, 0, 8) != 0) {
    throw InputError(fmt::format("{}: not a PNG file", path.string()));
  }
  png_structp png =
      png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, quietPngError, quietPngWarning);
  png_infop info = png_create_info_struct(png);
  Image8 image;
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw InputError(fmt::format("{}: corrupt or truncated PNG", path.string()));
  }
  png_init_io(png, file.get());
  png_set_sig_bytes(png, 8);
  png_read_info(png, info);
  png_set_strip_16(png);
  png_set_packing(png);
  if (png_get_color_type(png, info) == PNG_COLOR_TYPE_PALETTE) {
    png_set_palette_to_rgb(png);
  }
  if (png_get_color_type(png, info) == PNG_COLOR_TYPE_GRAY && png_get_bit_depth(png, info) < 8) {
    png_set_expand_gray_1_2_4_to_8(png);
  }
  png_read_update_info(png, info);
  const int width = static_cast<int>(png_get_image_width(png, info));
  const int height = static_cast<int>(png_get_image_height(png, info));
  const int channels = png_get_channels(png, info);
  image = Image8(width, height, channels);
  for (int y = 0; y < height; ++y) {
    png_read_row(png, image.pixels.data() + static_cast<std::size_t>(y) * width * channels,
                 nullptr);
  }
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return image;
}

Image8 toImage8(const ImageF& image) {
  return quantise<std::uint8_t>(image, 255.0);
}

Image16 toImage16(const ImageF& image) {
  return quantise<std::uint16_t>(image, 65535.0);
}

} // namespace depthcue::renderer

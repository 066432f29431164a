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

namespace {

// libpng reports errors by longjmp back into the function that called setjmp. The two
// functions below are the only ones that do, and they hold nothing but trivially destructible
// locals and write only into storage their caller owns, so a longjmp skips no destructor and
// leaves no non-trivial object half-modified.

struct PngShape {
  png_uint_32 widthPx = 0;
  png_uint_32 heightPx = 0;
  int bitDepth = 0;
  int colourType = 0;
};

// Reads the header into `shape`; false on a libpng error.
bool readPngHeader(png_structp png, png_infop info, std::FILE* file, PngShape* shape) {
  if (setjmp(png_jmpbuf(png))) {
    return false;
  }
  png_init_io(png, file);
  png_set_sig_bytes(png, 8);
  png_read_info(png, info);
  shape->widthPx = png_get_image_width(png, info);
  shape->heightPx = png_get_image_height(png, info);
  shape->bitDepth = png_get_bit_depth(png, info);
  shape->colourType = png_get_color_type(png, info);
  return true;
}

// Reads every row into `pixels`, rows `rowBytes` apart, and reports the channel count; false
// on a libpng error.
bool readPngPixels(png_structp png, png_infop info, unsigned char* pixels, std::size_t rowBytes,
                   png_uint_32 rows, int* channels) {
  if (setjmp(png_jmpbuf(png))) {
    return false;
  }
  for (png_uint_32 y = 0; y < rows; ++y) {
    png_read_row(png, pixels + rowBytes * y, nullptr);
  }
  png_read_end(png, nullptr);
  *channels = png_get_channels(png, info);
  return true;
}

// Sets the transforms (8 bits: strip, unpack and expand to 8-bit samples; 16 bits: native
// byte order) and returns the channel count after them; false on a libpng error.
bool preparePngTransforms(png_structp png, png_infop info, bool to8Bits, int* channels) {
  if (setjmp(png_jmpbuf(png))) {
    return false;
  }
  if (to8Bits) {
    png_set_strip_16(png);
    png_set_packing(png);
    if (png_get_color_type(png, info) == PNG_COLOR_TYPE_PALETTE) {
      png_set_palette_to_rgb(png);
    }
    if (png_get_color_type(png, info) == PNG_COLOR_TYPE_GRAY && png_get_bit_depth(png, info) < 8) {
      png_set_expand_gray_1_2_4_to_8(png);
    }
  } else {
    png_set_swap(png); // PNG stores 16-bit samples big-endian; ours are native little-endian
  }
  png_read_update_info(png, info);
  *channels = png_get_channels(png, info);
  return true;
}

// One open PNG being read: the file, libpng's structures, and their release on every path.
class PngReader {
public:
  explicit PngReader(const std::filesystem::path& path) : path_(path) {
    std::FILE* raw = std::fopen(path.c_str(), "rb");
    if (raw == nullptr) {
      throw IoError(fmt::format("{}: cannot open", path.string()));
    }
    file_.reset(raw);
    png_byte signature[8] = {};
    if (std::fread(signature, 1, 8, file_.get()) != 8 || png_sig_cmp(signature, 0, 8) != 0) {
      throw InputError(fmt::format("{}: not a PNG file", path.string()));
    }
    png_ = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, quietPngError, quietPngWarning);
    info_ = png_ == nullptr ? nullptr : png_create_info_struct(png_);
    if (png_ == nullptr || info_ == nullptr) {
      png_destroy_read_struct(&png_, &info_, nullptr);
      throw Error(fmt::format("{}: libpng could not start", path.string()));
    }
    if (!readPngHeader(png_, info_, file_.get(), &shape_)) {
      png_destroy_read_struct(&png_, &info_, nullptr); // no destructor after a throwing ctor
      corrupt();
    }
  }
  ~PngReader() { png_destroy_read_struct(&png_, &info_, nullptr); }
  PngReader(const PngReader&) = delete;
  PngReader& operator=(const PngReader&) = delete;

  const PngShape& shape() const { return shape_; }

  // The pixels, once the caller has accepted the header's size.
  template <typename T>
  Image<T> read(bool to8Bits) {
    int channels = 0;
    if (!preparePngTransforms(png_, info_, to8Bits, &channels)) {
      corrupt();
    }
    Image<T> image(static_cast<int>(shape_.widthPx), static_cast<int>(shape_.heightPx), channels);
    const std::size_t rowBytes = sizeof(T) * static_cast<std::size_t>(image.width) * channels;
    if (!readPngPixels(png_, info_, reinterpret_cast<unsigned char*>(image.pixels.data()), rowBytes,
                       shape_.heightPx, &channels)) {
      corrupt();
    }
    return image;
  }

private:
  [[noreturn]] void corrupt() const {
    throw InputError(fmt::format("{}: corrupt or truncated PNG", path_.string()));
  }

  std::filesystem::path path_;
  std::unique_ptr<std::FILE, FileCloser> file_;
  png_structp png_ = nullptr;
  png_infop info_ = nullptr;
  PngShape shape_;
};

} // namespace

Image8 readPng(const std::filesystem::path& path) {
  PngReader reader(path);
  return reader.read<std::uint8_t>(true);
}

Image16 readPng16(const std::filesystem::path& path, const Png16Expectation& expected) {
  PngReader reader(path);
  const PngShape& shape = reader.shape();
  const int colourType = expected.channels == 3 ? PNG_COLOR_TYPE_RGB : PNG_COLOR_TYPE_RGBA;
  if (shape.bitDepth != 16 || shape.colourType != colourType) {
    throw InputError(fmt::format("{}: a {} must be a 16-bit {} PNG", path.string(), expected.what,
                                 expected.channels == 3 ? "RGB" : "RGBA"));
  }
  if (shape.widthPx != static_cast<png_uint_32>(expected.widthPx) ||
      shape.heightPx != static_cast<png_uint_32>(expected.heightPx)) {
    throw InputError(fmt::format("{}: {} is {}x{}, {} is {}x{}", path.string(), expected.what,
                                 shape.widthPx, shape.heightPx, expected.sizeOwner,
                                 expected.widthPx, expected.heightPx));
  }
  return reader.read<std::uint16_t>(false);
}

std::array<double, 4> sampleBilinear(const Image8& image, double u, double v) {
  const double x = std::clamp(u - 0.5, 0.0, image.width - 1.0);
  const double y = std::clamp(v - 0.5, 0.0, image.height - 1.0);
  const int x0 = static_cast<int>(x);
  const int y0 = static_cast<int>(y);
  const int x1 = std::min(x0 + 1, image.width - 1);
  const int y1 = std::min(y0 + 1, image.height - 1);
  const double fx = x - x0;
  const double fy = y - y0;
  std::array<double, 4> out{};
  for (int c = 0; c < std::min(image.channels, 4); ++c) {
    const double top = image.at(x0, y0, c) * (1.0 - fx) + image.at(x1, y0, c) * fx;
    const double bottom = image.at(x0, y1, c) * (1.0 - fx) + image.at(x1, y1, c) * fx;
    out[static_cast<std::size_t>(c)] = top * (1.0 - fy) + bottom * fy;
  }
  return out;
}

Image8 toImage8(const ImageF& image) {
  return quantise<std::uint8_t>(image, 255.0);
}

Image16 toImage16(const ImageF& image) {
  return quantise<std::uint16_t>(image, 65535.0);
}

} // namespace depthcue::renderer

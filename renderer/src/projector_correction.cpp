#include "depthcue/renderer/projector_correction.hpp"

#include "png_quiet.hpp"
#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include <png.h>

namespace depthcue::renderer {

namespace {

Image16 readPng16(const std::filesystem::path& path) {
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (file == nullptr) {
    throw IoError(fmt::format("{}: cannot open", path.string()));
  }
  png_structp png =
      png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, quietPngError, quietPngWarning);
  png_infop info = png_create_info_struct(png);
  Image16 out;
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    std::fclose(file);
    throw InputError(fmt::format("{}: corrupt or truncated PNG", path.string()));
  }
  png_init_io(png, file);
  png_read_info(png, info);
  if (png_get_bit_depth(png, info) != 16 || png_get_color_type(png, info) != PNG_COLOR_TYPE_RGBA) {
    png_destroy_read_struct(&png, &info, nullptr);
    std::fclose(file);
    throw InputError(
        fmt::format("{}: a correction table must be a 16-bit RGBA PNG", path.string()));
  }
  png_set_swap(png);
  png_read_update_info(png, info);
  out = Image16(static_cast<int>(png_get_image_width(png, info)),
                static_cast<int>(png_get_image_height(png, info)), 4);
  for (int y = 0; y < out.height; ++y) {
    png_read_row(png,
                 reinterpret_cast<png_bytep>(out.pixels.data() +
                                             static_cast<std::size_t>(y) * out.width * 4),
                 nullptr);
  }
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  std::fclose(file);
  return out;
}

} // namespace

CorrectionTable identityCorrection(int widthPx, int heightPx) {
  CorrectionTable table{widthPx, heightPx, {}, {}, {}};
  for (int y = 0; y < heightPx; ++y) {
    for (int x = 0; x < widthPx; ++x) {
      table.sourceXPx.push_back(static_cast<float>(x) + 0.5f);
      table.sourceYPx.push_back(static_cast<float>(y) + 0.5f);
      table.gain.push_back(1.0f);
    }
  }
  return table;
}

CorrectionTable loadCorrectionTable(const std::filesystem::path& path, int widthPx, int heightPx) {
  const Image16 image = readPng16(path);
  if (image.width != widthPx || image.height != heightPx) {
    throw InputError(fmt::format("{}: correction table is {}x{}, the projector is {}x{}",
                                 path.string(), image.width, image.height, widthPx, heightPx));
  }
  CorrectionTable table{widthPx, heightPx, {}, {}, {}};
  for (int y = 0; y < heightPx; ++y) {
    for (int x = 0; x < widthPx; ++x) {
      table.sourceXPx.push_back(static_cast<float>(image.at(x, y, 0)) / 64.0f);
      table.sourceYPx.push_back(static_cast<float>(image.at(x, y, 1)) / 64.0f);
      table.gain.push_back(static_cast<float>(image.at(x, y, 2)) / 32768.0f);
    }
  }
  return table;
}

void writeCorrectionTable(const std::filesystem::path& path, const CorrectionTable& table) {
  Image16 image(table.widthPx, table.heightPx, 4);
  for (std::size_t i = 0; i < table.gain.size(); ++i) {
    auto fixed = [](float v, float scale) {
      return static_cast<std::uint16_t>(std::clamp(std::lround(v * scale), 0L, 65535L));
    };
    image.pixels[i * 4 + 0] = fixed(table.sourceXPx[i], 64.0f);
    image.pixels[i * 4 + 1] = fixed(table.sourceYPx[i], 64.0f);
    image.pixels[i * 4 + 2] = fixed(table.gain[i], 32768.0f);
    image.pixels[i * 4 + 3] = 65535;
  }
  writePng(path, image);
}

Image8 applyCorrection(const Image8& view, const CorrectionTable& table) {
  Image8 out(view.width, view.height, view.channels);
  for (int y = 0; y < view.height; ++y) {
    for (int x = 0; x < view.width; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * view.width + x;
      const double sx =
          std::clamp(static_cast<double>(table.sourceXPx[i]) - 0.5, 0.0, view.width - 1.0);
      const double sy =
          std::clamp(static_cast<double>(table.sourceYPx[i]) - 0.5, 0.0, view.height - 1.0);
      const int x0 = static_cast<int>(sx);
      const int y0 = static_cast<int>(sy);
      const int x1 = std::min(x0 + 1, view.width - 1);
      const int y1 = std::min(y0 + 1, view.height - 1);
      const double fx = sx - x0;
      const double fy = sy - y0;
      for (int c = 0; c < view.channels; ++c) {
        const double top = view.at(x0, y0, c) * (1 - fx) + view.at(x1, y0, c) * fx;
        const double bottom = view.at(x0, y1, c) * (1 - fx) + view.at(x1, y1, c) * fx;
        double v = top * (1 - fy) + bottom * fy;
        if (c < 3) {
          v *= table.gain[i];
        }
        out.at(x, y, c) = static_cast<std::uint8_t>(std::clamp(std::lround(v), 0L, 255L));
      }
    }
  }
  return out;
}

} // namespace depthcue::renderer

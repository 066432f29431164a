#include "depthcue/renderer/projector_correction.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace depthcue::renderer {

namespace {

std::uint16_t fixedPoint(float v, float scale) {
  return static_cast<std::uint16_t>(std::clamp(std::lround(v * scale), 0L, 65535L));
}

} // namespace

std::filesystem::path channelGainPath(const std::filesystem::path& table) {
  std::filesystem::path gain = table;
  gain.replace_extension(".gain.png");
  return gain;
}

CorrectionTable identityCorrection(int widthPx, int heightPx) {
  CorrectionTable table{widthPx, heightPx, {}, {}, {}, {}};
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
  const Image16 image =
      readPng16(path, {widthPx, heightPx, 4, "correction table", "the projector"});
  CorrectionTable table{widthPx, heightPx, {}, {}, {}, {}};
  for (int y = 0; y < heightPx; ++y) {
    for (int x = 0; x < widthPx; ++x) {
      table.sourceXPx.push_back(static_cast<float>(image.at(x, y, 0)) / 64.0f);
      table.sourceYPx.push_back(static_cast<float>(image.at(x, y, 1)) / 64.0f);
      table.gain.push_back(static_cast<float>(image.at(x, y, 2)) / 32768.0f);
    }
  }
  const std::filesystem::path gainPath = channelGainPath(path);
  if (std::filesystem::exists(gainPath)) {
    const Image16 gains =
        readPng16(gainPath, {widthPx, heightPx, 3, "colour gain table", "the projector"});
    table.channelGain.resize(table.gain.size());
    for (std::size_t i = 0; i < table.channelGain.size(); ++i) {
      for (int c = 0; c < 3; ++c) {
        table.channelGain[i][static_cast<std::size_t>(c)] =
            static_cast<float>(gains.pixels[i * 3 + static_cast<std::size_t>(c)]) / 32768.0f;
      }
    }
  }
  return table;
}

void writeCorrectionTable(const std::filesystem::path& path, const CorrectionTable& table) {
  Image16 image(table.widthPx, table.heightPx, 4);
  for (std::size_t i = 0; i < table.gain.size(); ++i) {
    image.pixels[i * 4 + 0] = fixedPoint(table.sourceXPx[i], 64.0f);
    image.pixels[i * 4 + 1] = fixedPoint(table.sourceYPx[i], 64.0f);
    image.pixels[i * 4 + 2] = fixedPoint(table.gain[i], 32768.0f);
    image.pixels[i * 4 + 3] = 65535;
  }
  writePng(path, image);
  const std::filesystem::path gainPath = channelGainPath(path);
  if (table.channelGain.empty()) {
    // A table and its gain file go together: a stale one would colour this table.
    std::filesystem::remove(gainPath);
    return;
  }
  Image16 gains(table.widthPx, table.heightPx, 3);
  for (std::size_t i = 0; i < table.channelGain.size(); ++i) {
    for (std::size_t c = 0; c < 3; ++c) {
      gains.pixels[i * 3 + c] = fixedPoint(table.channelGain[i][c], 32768.0f);
    }
  }
  writePng(gainPath, gains);
}

Image8 applyCorrection(const Image8& view, const CorrectionTable& table) {
  Image8 out(view.width, view.height, view.channels);
  for (int y = 0; y < view.height; ++y) {
    for (int x = 0; x < view.width; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * view.width + x;
      const std::array<double, 4> sample =
          sampleBilinear(view, table.sourceXPx[i], table.sourceYPx[i]);
      for (int c = 0; c < view.channels; ++c) {
        double v = sample[static_cast<std::size_t>(c)];
        if (c < 3) {
          v *= table.gain[i] * (table.channelGain.empty()
                                    ? 1.0f
                                    : table.channelGain[i][static_cast<std::size_t>(c)]);
        }
        out.at(x, y, c) = static_cast<std::uint8_t>(std::clamp(std::lround(v), 0L, 255L));
      }
    }
  }
  return out;
}

} // namespace depthcue::renderer

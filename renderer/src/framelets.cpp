#include "depthcue/renderer/framelets.hpp"

#include <algorithm>
#include <fmt/format.h>

namespace depthcue::renderer {

namespace {

class BitWriter {
public:
  void put(std::uint32_t value, int bits) {
    for (int i = bits - 1; i >= 0; --i) {
      bits_.push_back(((value >> i) & 1U) != 0);
    }
  }
  const std::vector<bool>& bits() const { return bits_; }
  std::vector<std::uint8_t> bytes() const {
    std::vector<std::uint8_t> out((bits_.size() + 7) / 8, 0);
    for (std::size_t i = 0; i < bits_.size(); ++i) {
      if (bits_[i]) {
        out[i / 8] = static_cast<std::uint8_t>(out[i / 8] | (0x80U >> (i % 8)));
      }
    }
    return out;
  }

private:
  std::vector<bool> bits_;
};

class BitReader {
public:
  explicit BitReader(std::vector<bool> bits) : bits_(std::move(bits)) {}
  std::uint32_t get(int bits) {
    if (position_ + static_cast<std::size_t>(bits) > bits_.size()) {
      throw FrameletDecodeError("framelet header: ends before its content");
    }
    std::uint32_t value = 0;
    for (int i = 0; i < bits; ++i) {
      value = (value << 1) | (bits_[position_++] ? 1U : 0U);
    }
    return value;
  }
  std::size_t position() const { return position_; }
  std::vector<std::uint8_t> bytesBefore(std::size_t end) const {
    std::vector<std::uint8_t> out((end + 7) / 8, 0);
    for (std::size_t i = 0; i < end; ++i) {
      if (bits_[i]) {
        out[i / 8] = static_cast<std::uint8_t>(out[i / 8] | (0x80U >> (i % 8)));
      }
    }
    return out;
  }

private:
  std::vector<bool> bits_;
  std::size_t position_ = 0;
};

int cellsPerRow(const FrameletLayout& layout) {
  return layout.widthPx / kHeaderCellWidthPx;
}

int cellHeight(const FrameletLayout& layout) {
  return layout.headerHeightPx() / 2;
}

std::size_t capacityBits(const FrameletLayout& layout) {
  return static_cast<std::size_t>(cellsPerRow(layout)) * 2 * 3;
}

} // namespace

void checkFrameletLayout(const FrameletLayout& layout) {
  if (layout.widthPx <= 0 || layout.heightPx <= 0 || layout.viewWidthPx <= 0 ||
      layout.viewHeightPx <= 0 || layout.columns <= 0 || layout.rows <= 0 ||
      layout.headerHeightPx() < 2) {
    throw InputError("framelet layout: sizes and counts must be positive, header at least 2 rows");
  }
  if (layout.columns * layout.viewWidthPx > layout.widthPx) {
    throw InputError(fmt::format(
        "framelet layout: {}x{} views of {}x{} px and a {}-row header do not fit a {}x{} frame",
        layout.columns, layout.rows, layout.viewWidthPx, layout.viewHeightPx,
        layout.headerHeightPx(), layout.widthPx, layout.heightPx));
  }
  if (layout.widthPx < kHeaderCellWidthPx) {
    throw InputError("framelet layout: frame narrower than one header cell");
  }
}

std::uint16_t crc16Ccitt(std::span<const std::uint8_t> bytes) {
  std::uint16_t crc = 0xFFFF;
  for (std::uint8_t byte : bytes) {
    crc = static_cast<std::uint16_t>(crc ^ (byte << 8));
    for (int i = 0; i < 8; ++i) {
      crc = (crc & 0x8000U) != 0 ? static_cast<std::uint16_t>((crc << 1) ^ 0x1021U)
                                 : static_cast<std::uint16_t>(crc << 1);
    }
  }
  return crc;
}

void encodeFrameletHeader(Image8& frame, const FrameletLayout& layout,
                          const FrameletHeader& header) {
  checkFrameletLayout(layout);
  if (frame.width != layout.widthPx || frame.height != layout.heightPx || frame.channels < 3) {
    throw Error("framelet header: frame does not match the layout");
  }
  if (header.frameletIndex < 0 || header.frameletIndex > 255 || header.frameletCount < 1 ||
      header.frameletCount > 255 || header.projectors.size() > 255) {
    throw Error("framelet header: index, count or view count outside 0-255");
  }
  BitWriter writer;
  writer.put(kFrameletMagic, 12);
  writer.put(kFrameletHeaderVersion, 4);
  writer.put(static_cast<std::uint32_t>(header.frameletIndex), 8);
  writer.put(static_cast<std::uint32_t>(header.frameletCount), 8);
  writer.put(static_cast<std::uint32_t>(header.projectors.size()), 8);
  for (int projector : header.projectors) {
    if (projector < 0 || projector > 255) {
      throw Error(fmt::format("framelet header: projector index {} outside 0-255", projector));
    }
    writer.put(static_cast<std::uint32_t>(projector), 8);
  }
  writer.put(crc16Ccitt(writer.bytes()), 16);
  const auto& bits = writer.bits();
  if (bits.size() > capacityBits(layout)) {
    throw Error(fmt::format("framelet header: {} bits do not fit the {}-bit header strip",
                            bits.size(), capacityBits(layout)));
  }
  const int perRow = cellsPerRow(layout);
  const int height = cellHeight(layout);
  for (int cell = 0; cell < perRow * 2; ++cell) {
    const int cellX = (cell % perRow) * kHeaderCellWidthPx;
    const int cellY = (cell / perRow) * height;
    for (int c = 0; c < 3; ++c) {
      const std::size_t bit = static_cast<std::size_t>(cell) * 3 + static_cast<std::size_t>(c);
      const std::uint8_t value = bit < bits.size() && bits[bit] ? 255 : 0;
      for (int y = cellY; y < cellY + height; ++y) {
        for (int x = cellX; x < cellX + kHeaderCellWidthPx; ++x) {
          frame.at(x, y, c) = value;
        }
      }
    }
    if (frame.channels == 4) {
      for (int y = cellY; y < cellY + height; ++y) {
        for (int x = cellX; x < cellX + kHeaderCellWidthPx; ++x) {
          frame.at(x, y, 3) = 255;
        }
      }
    }
  }
}

FrameletHeader decodeFrameletHeader(const Image8& frame, const FrameletLayout& layout) {
  checkFrameletLayout(layout);
  if (frame.width != layout.widthPx || frame.height != layout.heightPx || frame.channels < 3) {
    throw FrameletDecodeError(fmt::format("framelet header: a {}x{} frame does not match the "
                                          "{}x{} layout",
                                          frame.width, frame.height, layout.widthPx,
                                          layout.heightPx));
  }
  const int perRow = cellsPerRow(layout);
  const int height = cellHeight(layout);
  std::vector<bool> bits;
  for (int cell = 0; cell < perRow * 2; ++cell) {
    const int x = (cell % perRow) * kHeaderCellWidthPx + kHeaderCellWidthPx / 2;
    const int y = (cell / perRow) * height + height / 2;
    for (int c = 0; c < 3; ++c) {
      bits.push_back(frame.at(x, y, c) >= 128);
    }
  }
  BitReader reader(std::move(bits));
  const std::uint32_t magic = reader.get(12);
  if (magic != kFrameletMagic) {
    throw FrameletDecodeError(
        fmt::format("framelet header: magic 0x{:03X} is not 0x{:03X}", magic, kFrameletMagic));
  }
  const std::uint32_t version = reader.get(4);
  if (version != kFrameletHeaderVersion) {
    throw FrameletDecodeError(fmt::format("framelet header: version {} is not supported", version));
  }
  FrameletHeader header;
  header.frameletIndex = static_cast<int>(reader.get(8));
  header.frameletCount = static_cast<int>(reader.get(8));
  const std::uint32_t views = reader.get(8);
  for (std::uint32_t i = 0; i < views; ++i) {
    header.projectors.push_back(static_cast<int>(reader.get(8)));
  }
  const std::size_t contentEnd = reader.position();
  const std::uint32_t crc = reader.get(16);
  const std::uint16_t expected = crc16Ccitt(reader.bytesBefore(contentEnd));
  if (crc != expected) {
    throw FrameletDecodeError(
        fmt::format("framelet header: CRC 0x{:04X} does not match 0x{:04X}", crc, expected));
  }
  if (header.frameletCount == 0 || header.frameletIndex >= header.frameletCount ||
      static_cast<int>(views) > layout.viewsPerFramelet()) {
    throw FrameletDecodeError("framelet header: impossible framelet index, count or view count");
  }
  return header;
}

std::vector<Image8> packFramelets(std::span<const Image8> views, const FrameletLayout& layout) {
  checkFrameletLayout(layout);
  const int perFramelet = layout.viewsPerFramelet();
  const int count = (static_cast<int>(views.size()) + perFramelet - 1) / perFramelet;
  std::vector<Image8> framelets;
  for (int f = 0; f < count; ++f) {
    Image8 frame(layout.widthPx, layout.heightPx, 4);
    for (std::size_t i = 3; i < frame.pixels.size(); i += 4) {
      frame.pixels[i] = 255;
    }
    FrameletHeader header{f, count, {}};
    for (int slot = 0; slot < perFramelet; ++slot) {
      const int projector = f * perFramelet + slot;
      if (projector >= static_cast<int>(views.size())) {
        break;
      }
      const Image8& view = views[static_cast<std::size_t>(projector)];
      if (view.width != layout.viewWidthPx || view.height != layout.viewHeightPx ||
          view.channels != 4) {
        throw Error(fmt::format("framelets: view {} is {}x{}x{}, the layout wants {}x{}x4",
                                projector, view.width, view.height, view.channels,
                                layout.viewWidthPx, layout.viewHeightPx));
      }
      const FrameletLayout::TileOrigin tile = layout.tileOrigin(slot);
      for (int y = 0; y < view.height; ++y) {
        std::copy_n(&view.at(0, y, 0), static_cast<std::size_t>(view.width) * 4,
                    &frame.at(tile.x, tile.yTop + y, 0));
      }
      header.projectors.push_back(projector);
    }
    encodeFrameletHeader(frame, layout, header);
    framelets.push_back(std::move(frame));
  }
  return framelets;
}

std::vector<Image8> unpackFramelets(std::span<const Image8> framelets,
                                    const FrameletLayout& layout) {
  std::vector<Image8> views;
  for (const Image8& frame : framelets) {
    const FrameletHeader header = decodeFrameletHeader(frame, layout);
    for (std::size_t slot = 0; slot < header.projectors.size(); ++slot) {
      const auto projector = static_cast<std::size_t>(header.projectors[slot]);
      if (views.size() <= projector) {
        views.resize(projector + 1);
      }
      Image8 view(layout.viewWidthPx, layout.viewHeightPx, 4);
      const FrameletLayout::TileOrigin tile = layout.tileOrigin(static_cast<int>(slot));
      for (int y = 0; y < view.height; ++y) {
        std::copy_n(&frame.at(tile.x, tile.yTop + y, 0), static_cast<std::size_t>(view.width) * 4,
                    &view.at(0, y, 0));
      }
      views[projector] = std::move(view);
    }
  }
  return views;
}

} // namespace depthcue::renderer

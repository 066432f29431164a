#pragma once

// The light field display's input signal: 3D frames sent as framelets, each an ordinary video
// frame (1280 × 1024 for the seed display) holding a grid of projector views (4 × 4 views of
// 320 × 240) below a colour-coded header that names the projectors of its views.
//
// Header encoding (version 1). The header strip is the top `headerHeightPx()` rows of the
// frame. It is divided into cells of `kHeaderCellWidthPx` × (headerHeightPx() / 2) px, two
// rows of cells, read left to right, top row first. Each cell carries 3 bits, one per colour
// channel, a channel at 255 meaning 1 and at 0 meaning 0 (decoders threshold at 128 at the
// cell centre, so mild scaling or blur does not break it). The bit stream, most significant bit
// first:
//   12 bits magic 0xDC3 ("depthcue"), 4 bits version (1),
//    8 bits framelet index, 8 bits framelet count in the 3D frame,
//    8 bits number of views n, then n × 8 bits projector index (0-based) of each view slot
//    in grid order (row by row from the top-left), then 16 bits CRC-16/CCITT-FALSE over all
//    preceding bits packed into bytes.
// Unused view slots (the last framelet of a frame may be partly filled) are black and not
// listed. 1280 px / 16 px = 80 cells per row, 160 cells = 480 bits: room for 54 views.

#include "depthcue/core/error.hpp"
#include "depthcue/protocols/display_description.hpp"
#include "depthcue/renderer/image.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace depthcue::renderer {

inline constexpr int kHeaderCellWidthPx = 16;
inline constexpr std::uint16_t kFrameletMagic = 0xDC3;
inline constexpr int kFrameletHeaderVersion = 1;

// The layout is the display file's (protocols::FrameletLayout: frames of widthPx × heightPx,
// columns × rows views, the header in the rows above them).
using protocols::FrameletLayout;

// Checks that the views fit the frame below a header of at least two rows (one row of cells
// each) and that the frame is at least one header cell wide; throws InputError otherwise.
void checkFrameletLayout(const FrameletLayout& layout);

struct FrameletHeader {
  int frameletIndex = 0;
  int frameletCount = 1;
  std::vector<int> projectors; // projector index of each used view slot, in slot order
};

// A header that cannot be read back: wrong magic, version, CRC, or impossible counts.
class FrameletDecodeError : public Error {
public:
  using Error::Error;
};

void encodeFrameletHeader(Image8& frame, const FrameletLayout& layout,
                          const FrameletHeader& header);
FrameletHeader decodeFrameletHeader(const Image8& frame, const FrameletLayout& layout);

// Packs projector views (RGBA8, each viewWidthPx × viewHeightPx, in projector order) into
// ceil(n / viewsPerFramelet) framelets with headers.
std::vector<Image8> packFramelets(std::span<const Image8> views, const FrameletLayout& layout);
// The inverse: views indexed by projector, read through each framelet's header.
std::vector<Image8> unpackFramelets(std::span<const Image8> framelets,
                                    const FrameletLayout& layout);

// CRC-16/CCITT-FALSE (poly 0x1021, init 0xFFFF), exposed for tests.
std::uint16_t crc16Ccitt(std::span<const std::uint8_t> bytes);

} // namespace depthcue::renderer

#pragma once

// Per-projector colour and geometry correction: the last pass before a view goes out, so that
// a measured projector (lens distortion, misalignment, brightness fall-off) shows what the
// model intends. Identity when a projector has no table.
//
// Table file: a 16-bit RGBA PNG of the projector's resolution. For output pixel (x, y):
//   R / 64, G / 64  the view position to sample, in pixels (pixel centres at +0.5), so the
//                   table can move content by sub-pixel amounts over the whole view;
//   B / 32768       the colour gain (0 … 2) applied to R, G and B;
//   A               ignored (write 65535).
// An identity table therefore holds R = (x + 0.5)·64, G = (y + 0.5)·64, B = 32768.
//
// Per-channel colour gain: projectors differ in colour balance, not only in brightness, so an
// optional second file next to the table, the table's name with ".gain.png" for its extension
// (p07.png → p07.gain.png), a 16-bit RGB PNG of the same size, gives a gain per channel:
//   R / 32768, G / 32768, B / 32768   the gains (0 … 2) of the view's red, green and blue.
// The applied gain of channel c is then B(table) × gain file(c): the table's B stays the
// overall brightness (so existing tables keep their meaning) and the gain file balances the
// colours on top of it. Without a gain file every channel gets the table's B.

#include "depthcue/renderer/image.hpp"

#include <array>
#include <filesystem>
#include <vector>

namespace depthcue::renderer {

struct CorrectionTable {
  int widthPx = 0;
  int heightPx = 0;
  std::vector<float> sourceXPx; // per output pixel
  std::vector<float> sourceYPx;
  std::vector<float> gain;                       // all channels (the table's B)
  std::vector<std::array<float, 3>> channelGain; // per channel on top; empty: (1, 1, 1)
};

// The per-channel gain file that goes with a table file (extension replaced by ".gain.png").
std::filesystem::path channelGainPath(const std::filesystem::path& table);

// Reads and checks a table for a projector of widthPx × heightPx, with its gain file when
// there is one (InputError naming the file on a wrong size or format).
CorrectionTable loadCorrectionTable(const std::filesystem::path& path, int widthPx, int heightPx);
// The identity table (for tests and for writing a starting point for calibration).
CorrectionTable identityCorrection(int widthPx, int heightPx);
// Writes the table, and its gain file when channelGain is set (removing a stale one if not).
void writeCorrectionTable(const std::filesystem::path& path, const CorrectionTable& table);

// The corrected view: bilinear resampling at the table's positions, times its gains.
Image8 applyCorrection(const Image8& view, const CorrectionTable& table);

} // namespace depthcue::renderer

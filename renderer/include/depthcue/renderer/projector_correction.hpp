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

#include "depthcue/renderer/image.hpp"

#include <filesystem>
#include <vector>

namespace depthcue::renderer {

struct CorrectionTable {
  int widthPx = 0;
  int heightPx = 0;
  std::vector<float> sourceXPx; // per output pixel
  std::vector<float> sourceYPx;
  std::vector<float> gain;
};

// Reads and checks a table for a projector of widthPx × heightPx (InputError naming the
// file on a wrong size or format).
CorrectionTable loadCorrectionTable(const std::filesystem::path& path, int widthPx, int heightPx);
// The identity table (for tests and for writing a starting point for calibration).
CorrectionTable identityCorrection(int widthPx, int heightPx);
void writeCorrectionTable(const std::filesystem::path& path, const CorrectionTable& table);

// The corrected view: bilinear resampling at the table's positions, times its gain.
Image8 applyCorrection(const Image8& view, const CorrectionTable& table);

} // namespace depthcue::renderer

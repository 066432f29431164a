#pragma once

// Horizontal shifts between grey images, the measurements of the image-computable observers:
// motion between two frames of one eye, disparity between the two eyes' images of one frame,
// and where two bright shapes side by side are.
//
// Shifts come from phase correlation along rows (Kuglin & Hines 1975, one-dimensional here):
// each row of the block is windowed (Hann) and Fourier transformed in both images, the
// cross-power spectra of the rows are summed, whitened to unit magnitude and transformed back;
// the peak within ±maxShiftPx is the integer shift, refined to a fraction of a pixel by the
// least-squares slope of the cross-power phase over the lowest quarter of the frequencies.
// Why phase correlation and not a gradient method (Lucas–Kanade): the displays move the
// cylinder's texture by up to about 10 pixels between frames (the light field shows 12.5
// frames/s), beyond a gradient method's linear range without an image pyramid; and where
// transparent layers overlap (X-ray, MIP) the whitened spectrum peaks at the shift of the
// layer that dominates the block, where a gradient method returns a blend of the layers'
// shifts. Rows only: the cylinder's motion and every disparity these observers measure are
// horizontal.

#include "depthcue/analysis/grey_image.hpp"

#include <array>
#include <optional>

namespace depthcue::analysis {

// A block of pixels: columns x0 … x0 + widthPx − 1, rows y0 … y0 + heightPx − 1.
struct PixelBlock {
  int x0 = 0;
  int y0 = 0;
  int widthPx = 0; // a power of two, at least 8
  int heightPx = 0;
};

struct HorizontalShift {
  double shiftPx = 0.0; // b shows a's content moved right by shiftPx (b(x) ≈ a(x − shift))
  double peak = 0.0;    // the correlation peak, 1 for a pure shift, near 0 without a match
  bool textured = true; // false where either block is flat (no shift can be measured)
};

// Throws InputError when the block leaves either image, its width is not a power of two
// of at least 8, or maxShiftPx is not in [1, widthPx / 2).
HorizontalShift horizontalPhaseCorrelation(const GreyImage& a, const GreyImage& b,
                                           const PixelBlock& block, int maxShiftPx);

// The grey-weighted horizontal centroids (pixels, centres at +0.5) of two bright shapes side
// by side: the lit columns (any pixel above a quarter of the way from the image's minimum to
// its maximum) are split at the widest run of dark columns between the first and last lit
// one, and each side's pixels are weighted by their value above the minimum. nullopt when
// the image holds no two lit runs of columns.
std::optional<std::array<double, 2>> twoShapeCentroidsX(const GreyImage& image);

} // namespace depthcue::analysis

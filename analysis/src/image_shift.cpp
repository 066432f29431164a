#include "depthcue/analysis/image_shift.hpp"

#include "depthcue/core/error.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <vector>

namespace depthcue::analysis {

namespace {

using Complex = std::complex<double>;

// In-place iterative radix-2 FFT; `inverse` uses e^{+i…} and does not divide by n.
void fft(std::vector<Complex>& x, bool inverse) {
  const std::size_t n = x.size();
  for (std::size_t i = 1, j = 0; i < n; ++i) {
    std::size_t bit = n >> 1;
    for (; j & bit; bit >>= 1) {
      j ^= bit;
    }
    j ^= bit;
    if (i < j) {
      std::swap(x[i], x[j]);
    }
  }
  for (std::size_t length = 2; length <= n; length <<= 1) {
    const double angle = (inverse ? 2.0 : -2.0) * std::numbers::pi / static_cast<double>(length);
    const Complex step(std::cos(angle), std::sin(angle));
    for (std::size_t start = 0; start < n; start += length) {
      Complex w(1.0, 0.0);
      for (std::size_t k = 0; k < length / 2; ++k) {
        const Complex even = x[start + k];
        const Complex odd = x[start + k + length / 2] * w;
        x[start + k] = even + odd;
        x[start + k + length / 2] = even - odd;
        w *= step;
      }
    }
  }
}

bool isPowerOfTwo(int n) {
  return n > 0 && (n & (n - 1)) == 0;
}

void checkBlock(const GreyImage& image, const PixelBlock& block, const char* which) {
  if (block.x0 < 0 || block.y0 < 0 || block.heightPx < 1 ||
      block.x0 + block.widthPx > image.width || block.y0 + block.heightPx > image.height) {
    throw InputError(fmt::format("phase correlation: block {}x{} at ({}, {}) leaves image {} "
                                 "({}x{})",
                                 block.widthPx, block.heightPx, block.x0, block.y0, which,
                                 image.width, image.height));
  }
}

// One row of a block, mean removed and Hann-windowed, into `out`; returns the row's energy.
double windowedRow(const GreyImage& image, const PixelBlock& block, int y,
                   const std::vector<double>& window, std::vector<Complex>& out) {
  const auto n = static_cast<std::size_t>(block.widthPx);
  double mean = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    mean += image.at(block.x0 + static_cast<int>(i), y);
  }
  mean /= static_cast<double>(n);
  double energy = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double v = (image.at(block.x0 + static_cast<int>(i), y) - mean) * window[i];
    out[i] = Complex(v, 0.0);
    energy += v * v;
  }
  return energy;
}

// The shift of b's block `blockB` against a's block `blockA` (same size).
HorizontalShift correlateBlocks(const GreyImage& a, const PixelBlock& blockA, const GreyImage& b,
                                const PixelBlock& blockB, int maxShiftPx) {
  const PixelBlock& block = blockA;
  const auto n = static_cast<std::size_t>(block.widthPx);
  std::vector<double> window(n);
  for (std::size_t i = 0; i < n; ++i) {
    window[i] = 0.5 - 0.5 * std::cos(2.0 * std::numbers::pi * (static_cast<double>(i) + 0.5) /
                                     static_cast<double>(n));
  }
  std::vector<std::vector<Complex>> rowsA(static_cast<std::size_t>(block.heightPx),
                                          std::vector<Complex>(n));
  std::vector<std::vector<Complex>> rowsB = rowsA;
  double energyA = 0.0, energyB = 0.0;
  for (int r = 0; r < block.heightPx; ++r) {
    energyA += windowedRow(a, block, block.y0 + r, window, rowsA[static_cast<std::size_t>(r)]);
    energyB += windowedRow(b, blockB, blockB.y0 + r, window, rowsB[static_cast<std::size_t>(r)]);
  }
  HorizontalShift result;
  // Flat blocks (a black background, a uniform field) carry no shift; their whitened spectrum
  // would be rounding noise. Found before any transform: most of a frame is background.
  const double pixels = static_cast<double>(n) * block.heightPx;
  if (!(energyA > 1e-10 * pixels) || !(energyB > 1e-10 * pixels)) {
    result.textured = false;
    return result;
  }
  std::vector<Complex> cross(n, Complex(0.0, 0.0));
  for (std::size_t r = 0; r < rowsA.size(); ++r) {
    fft(rowsA[r], false);
    fft(rowsB[r], false);
    for (std::size_t k = 0; k < n; ++k) {
      cross[k] += rowsB[r][k] * std::conj(rowsA[r][k]);
    }
  }
  double largest = 0.0;
  for (const Complex& c : cross) {
    largest = std::max(largest, std::abs(c));
  }
  std::vector<Complex> whitened(n, Complex(0.0, 0.0));
  std::size_t used = 0;
  // k = 0 (the mean) is removed; so are frequencies with under 1 % of the largest cross
  // power, where whitening would give the window's leakage and rounding the same weight as
  // the texture.
  for (std::size_t k = 1; k < n; ++k) {
    const double magnitude = std::abs(cross[k]);
    if (magnitude > 0.01 * largest) {
      whitened[k] = cross[k] / magnitude;
      ++used;
    }
  }
  if (used == 0) {
    result.textured = false;
    return result;
  }
  std::vector<Complex> surface = whitened;
  fft(surface, true);
  int best = 0;
  double bestValue = -1e300;
  for (int s = -maxShiftPx; s <= maxShiftPx; ++s) {
    const double v = surface[static_cast<std::size_t>((s + block.widthPx) % block.widthPx)].real();
    if (v > bestValue) {
      bestValue = v;
      best = s;
    }
  }
  result.peak = bestValue / static_cast<double>(used);
  // The residual shift δ = shift − best: after undoing `best`, the cross-power phase is
  // −2π k δ / n; its least-squares slope through the origin over k = 1 … n/4, weighted by the
  // cross-power magnitude (the low frequencies, where the window distorts least and the
  // phase does not wrap for |δ| < 1).
  double numerator = 0.0, denominator = 0.0;
  for (std::size_t k = 1; k <= n / 4; ++k) {
    const double kd = static_cast<double>(k);
    const double undo = 2.0 * std::numbers::pi * kd * best / static_cast<double>(n);
    const double phase = std::arg(cross[k] * Complex(std::cos(undo), std::sin(undo)));
    const double weight = std::abs(cross[k]);
    numerator += weight * kd * phase;
    denominator += weight * kd * kd;
  }
  const double residual = denominator > 0.0 ? -numerator / denominator * static_cast<double>(n) /
                                                  (2.0 * std::numbers::pi)
                                            : 0.0;
  // A residual beyond a pixel means the phase was not a clean slope (no dominant shift):
  // keep the integer peak.
  result.shiftPx = best + (std::abs(residual) <= 1.0 ? residual : 0.0);
  return result;
}

} // namespace

HorizontalShift horizontalPhaseCorrelation(const GreyImage& a, const GreyImage& b,
                                           const PixelBlock& block, int maxShiftPx) {
  if (!isPowerOfTwo(block.widthPx) || block.widthPx < 8) {
    throw InputError(
        fmt::format("phase correlation: block width {} is not a power of two >= 8", block.widthPx));
  }
  if (maxShiftPx < 1 || maxShiftPx >= block.widthPx / 2) {
    throw InputError(fmt::format("phase correlation: largest shift {} px is not in [1, {})",
                                 maxShiftPx, block.widthPx / 2));
  }
  checkBlock(a, block, "a");
  checkBlock(b, block, "b");
  const HorizontalShift first = correlateBlocks(a, block, b, block, maxShiftPx);
  // A second pass with b's block moved by the integer shift: both windows then hold the same
  // content, so a large shift is measured as precisely as a small one.
  const auto moved = static_cast<int>(std::lround(first.shiftPx));
  PixelBlock follow = block;
  follow.x0 += moved;
  if (!first.textured || moved == 0 || follow.x0 < 0 || follow.x0 + follow.widthPx > b.width) {
    return first;
  }
  HorizontalShift second = correlateBlocks(a, block, b, follow, 2);
  if (!second.textured) {
    return first;
  }
  second.shiftPx += moved;
  return second;
}

std::optional<std::array<double, 2>> twoShapeCentroidsX(const GreyImage& image) {
  if (image.pixels.empty()) {
    return std::nullopt;
  }
  const auto [lo, hi] = std::minmax_element(image.pixels.begin(), image.pixels.end());
  const double low = *lo;
  const double high = *hi;
  if (!(high > low)) {
    return std::nullopt;
  }
  const double litLevel = low + 0.25 * (high - low);
  std::vector<char> lit(static_cast<std::size_t>(image.width), 0);
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      if (image.at(x, y) > litLevel) {
        lit[static_cast<std::size_t>(x)] = 1;
      }
    }
  }
  const auto first = std::find(lit.begin(), lit.end(), 1);
  const auto last = std::find(lit.rbegin(), lit.rend(), 1);
  const int firstX = static_cast<int>(first - lit.begin());
  const int lastX = image.width - 1 - static_cast<int>(last - lit.rbegin());
  // The widest run of dark columns strictly between the first and the last lit column.
  int bestStart = -1, bestLength = 0;
  for (int x = firstX; x <= lastX;) {
    if (lit[static_cast<std::size_t>(x)]) {
      ++x;
      continue;
    }
    const int start = x;
    while (x <= lastX && !lit[static_cast<std::size_t>(x)]) {
      ++x;
    }
    if (x - start > bestLength) {
      bestLength = x - start;
      bestStart = start;
    }
  }
  if (bestStart < 0) {
    return std::nullopt;
  }
  const int split = bestStart + bestLength / 2;
  std::array<double, 2> weight{}, moment{};
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const double v = image.at(x, y) - low;
      const std::size_t side = x < split ? 0 : 1;
      weight[side] += v;
      moment[side] += v * (x + 0.5);
    }
  }
  if (!(weight[0] > 0.0) || !(weight[1] > 0.0)) {
    return std::nullopt;
  }
  return std::array<double, 2>{moment[0] / weight[0], moment[1] / weight[1]};
}

} // namespace depthcue::analysis

#include "depthcue/analysis/focus_stack.hpp"

#include "depthcue/analysis/numerics.hpp"
#include "depthcue/core/error.hpp"
#include "depthcue/core/random.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <numeric>

namespace depthcue::analysis {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// --- homography ---------------------------------------------------------------------------

// Hartley's normalisation: centroid to the origin, mean distance √2, so the 8×8 system is
// well conditioned whether the points are photo pixels in the thousands or millimetres.
struct Normalisation {
  double cx = 0.0, cy = 0.0, scale = 1.0;
  PlanePoint apply(PlanePoint p) const { return {(p.x - cx) * scale, (p.y - cy) * scale}; }
};

Normalisation normalisationOf(const std::array<PlanePoint, 4>& points) {
  Normalisation n;
  for (const auto& p : points) {
    n.cx += p.x / 4.0;
    n.cy += p.y / 4.0;
  }
  double meanDistance = 0.0;
  for (const auto& p : points) {
    meanDistance += std::hypot(p.x - n.cx, p.y - n.cy) / 4.0;
  }
  n.scale = meanDistance > 0.0 ? std::sqrt(2.0) / meanDistance : 1.0;
  return n;
}

bool anyThreeCollinear(const std::array<PlanePoint, 4>& p) {
  const Normalisation n = normalisationOf(p);
  std::array<PlanePoint, 4> q;
  for (std::size_t i = 0; i < 4; ++i) {
    q[i] = n.apply(p[i]);
  }
  for (std::size_t skip = 0; skip < 4; ++skip) {
    std::array<PlanePoint, 3> t;
    std::size_t k = 0;
    for (std::size_t i = 0; i < 4; ++i) {
      if (i != skip) {
        t[k++] = q[i];
      }
    }
    const double twiceArea =
        (t[1].x - t[0].x) * (t[2].y - t[0].y) - (t[2].x - t[0].x) * (t[1].y - t[0].y);
    if (std::abs(twiceArea) < 1e-9) { // normalised coordinates: areas are of order 1
      return true;
    }
  }
  return false;
}

// Gaussian elimination with partial pivoting on an n×(n+1) augmented matrix; false when a
// pivot vanishes.
bool solveAugmented(std::vector<std::array<double, 9>>& m) {
  const std::size_t n = m.size();
  for (std::size_t col = 0; col < n; ++col) {
    std::size_t pivot = col;
    for (std::size_t r = col + 1; r < n; ++r) {
      if (std::abs(m[r][col]) > std::abs(m[pivot][col])) {
        pivot = r;
      }
    }
    if (std::abs(m[pivot][col]) < 1e-12) {
      return false;
    }
    std::swap(m[col], m[pivot]);
    for (std::size_t r = 0; r < n; ++r) {
      if (r == col) {
        continue;
      }
      const double f = m[r][col] / m[col][col];
      for (std::size_t c = col; c <= n; ++c) {
        m[r][c] -= f * m[col][c];
      }
    }
  }
  for (std::size_t r = 0; r < n; ++r) {
    m[r][n] /= m[r][r];
  }
  return true;
}

// --- markers --------------------------------------------------------------------------------

// Otsu's threshold over a 256-bin histogram between the image's extremes.
double otsuThreshold(const GreyImage& image) {
  const auto [lo, hi] = std::minmax_element(image.pixels.begin(), image.pixels.end());
  const double low = *lo;
  const double high = *hi;
  if (!(high > low)) {
    return high;
  }
  std::array<double, 256> histogram{};
  const double binWidth = (high - low) / 256.0;
  for (const float v : image.pixels) {
    const auto bin = std::min<std::size_t>(255, static_cast<std::size_t>((v - low) / binWidth));
    histogram[bin] += 1.0;
  }
  const double total = static_cast<double>(image.pixels.size());
  double sumAll = 0.0;
  for (std::size_t i = 0; i < 256; ++i) {
    sumAll += static_cast<double>(i) * histogram[i];
  }
  double weightBelow = 0.0, sumBelow = 0.0, bestBetween = -1.0;
  std::size_t best = 0;
  for (std::size_t i = 0; i < 256; ++i) {
    weightBelow += histogram[i];
    sumBelow += static_cast<double>(i) * histogram[i];
    const double weightAbove = total - weightBelow;
    if (weightBelow <= 0.0 || weightAbove <= 0.0) {
      continue;
    }
    const double meanBelow = sumBelow / weightBelow;
    const double meanAbove = (sumAll - sumBelow) / weightAbove;
    const double between =
        weightBelow * weightAbove * (meanBelow - meanAbove) * (meanBelow - meanAbove);
    if (between > bestBetween) {
      bestBetween = between;
      best = i;
    }
  }
  return low + (static_cast<double>(best) + 1.0) * binWidth;
}

struct Blob {
  std::size_t area = 0;
  PlanePoint centre;
};

// Connected bright regions that look like a filled marker: nearly solid (at least 60 % of
// their bounding box) and nearly square (sides within a factor 1.6). Wireframe squares and
// lines fill a few percent of their box and drop out.
std::vector<Blob> markerBlobs(const GreyImage& image) {
  const double threshold = otsuThreshold(image);
  const int w = image.width;
  const int h = image.height;
  std::vector<std::uint8_t> visited(image.pixels.size(), 0);
  std::vector<Blob> blobs;
  std::vector<std::pair<int, int>> stack;
  for (int y0 = 0; y0 < h; ++y0) {
    for (int x0 = 0; x0 < w; ++x0) {
      const std::size_t i0 = static_cast<std::size_t>(y0) * w + x0;
      if (visited[i0] || !(image.pixels[i0] > threshold)) {
        continue;
      }
      visited[i0] = 1;
      stack.assign(1, {x0, y0});
      std::size_t area = 0;
      double weight = 0.0, sx = 0.0, sy = 0.0;
      int minX = x0, maxX = x0, minY = y0, maxY = y0;
      while (!stack.empty()) {
        const auto [x, y] = stack.back();
        stack.pop_back();
        ++area;
        // Weighted by the value above the threshold: a blurred edge counts by its share.
        const double v = image.at(x, y) - threshold;
        weight += v;
        sx += v * (x + 0.5);
        sy += v * (y + 0.5);
        minX = std::min(minX, x);
        maxX = std::max(maxX, x);
        minY = std::min(minY, y);
        maxY = std::max(maxY, y);
        for (int dy = -1; dy <= 1; ++dy) {
          for (int dx = -1; dx <= 1; ++dx) {
            const int nx = x + dx;
            const int ny = y + dy;
            if (nx < 0 || ny < 0 || nx >= w || ny >= h) {
              continue;
            }
            const std::size_t ni = static_cast<std::size_t>(ny) * w + nx;
            if (!visited[ni] && image.pixels[ni] > threshold) {
              visited[ni] = 1;
              stack.emplace_back(nx, ny);
            }
          }
        }
      }
      const double boxW = maxX - minX + 1;
      const double boxH = maxY - minY + 1;
      const double fill = static_cast<double>(area) / (boxW * boxH);
      const double aspect = std::max(boxW, boxH) / std::min(boxW, boxH);
      if (area >= 9 && fill >= 0.6 && aspect <= 1.6 && weight > 0.0) {
        blobs.push_back({area, {sx / weight, sy / weight}});
      }
    }
  }
  return blobs;
}

// --- regions and sharpness sums ----------------------------------------------------------------

// Per tile and photo, the sums every measure needs.
struct TileSums {
  double n = 0.0;
  double laplacian = 0.0, laplacianSquared = 0.0;
  double tenengrad = 0.0;
  double brenner = 0.0;
  double grey = 0.0;

  void add(const TileSums& o, double times) {
    n += times * o.n;
    laplacian += times * o.laplacian;
    laplacianSquared += times * o.laplacianSquared;
    tenengrad += times * o.tenengrad;
    brenner += times * o.brenner;
    grey += times * o.grey;
  }
};

double measureOf(const TileSums& s, SharpnessMeasure measure) {
  if (!(s.n > 0.0)) {
    return kNaN;
  }
  switch (measure) {
  case SharpnessMeasure::LaplacianVariance: {
    const double mean = s.laplacian / s.n;
    return std::max(0.0, s.laplacianSquared / s.n - mean * mean);
  }
  case SharpnessMeasure::Tenengrad:
    return s.tenengrad / s.n;
  case SharpnessMeasure::NormalisedBrenner: {
    const double meanGrey = s.grey / s.n;
    return meanGrey > 0.0 ? (s.brenner / s.n) / (meanGrey * meanGrey) : 0.0;
  }
  }
  return kNaN;
}

// One square's measuring band: per edge, where along it a point lies and how far off it.
struct SquareBand {
  std::array<PlanePoint, 4> corners;
  std::array<double, 4> edgeLengthMm{};
  std::array<std::size_t, 4> edgeTiles{};
  std::array<std::size_t, 4> firstTile{}; // global tile index of each edge's first tile
  double minX = 0, maxX = 0, minY = 0, maxY = 0;
};

std::vector<SquareBand> squareBands(const std::vector<SquareOutline>& squares,
                                    const FocusStackOptions& options, std::size_t& tileCount) {
  std::vector<SquareBand> bands;
  tileCount = 0;
  for (const auto& square : squares) {
    SquareBand band;
    band.corners = square.cornersMm;
    band.minX = band.maxX = square.cornersMm[0].x;
    band.minY = band.maxY = square.cornersMm[0].y;
    for (std::size_t k = 0; k < 4; ++k) {
      const PlanePoint a = square.cornersMm[k];
      const PlanePoint b = square.cornersMm[(k + 1) % 4];
      band.edgeLengthMm[k] = std::hypot(b.x - a.x, b.y - a.y);
      const double usable = band.edgeLengthMm[k] - 2.0 * options.bandMm;
      const bool vertical = std::abs(b.y - a.y) > std::abs(b.x - a.x);
      const bool wanted = options.edges == EdgeSelection::All ||
                          (options.edges == EdgeSelection::Vertical) == vertical;
      band.edgeTiles[k] =
          usable > 0.0 && wanted
              ? std::max<std::size_t>(1, static_cast<std::size_t>(usable / options.tileMm))
              : 0;
      band.firstTile[k] = tileCount;
      tileCount += band.edgeTiles[k];
      band.minX = std::min(band.minX, a.x);
      band.maxX = std::max(band.maxX, a.x);
      band.minY = std::min(band.minY, a.y);
      band.maxY = std::max(band.maxY, a.y);
    }
    band.minX -= options.bandMm;
    band.maxX += options.bandMm;
    band.minY -= options.bandMm;
    band.maxY += options.bandMm;
    bands.push_back(band);
  }
  return bands;
}

// The global tile index of point p in `band`, or nullopt when p is outside its band.
std::optional<std::size_t> tileOf(const SquareBand& band, PlanePoint p, double bandMm) {
  if (p.x < band.minX || p.x > band.maxX || p.y < band.minY || p.y > band.maxY) {
    return std::nullopt;
  }
  for (std::size_t k = 0; k < 4; ++k) {
    if (band.edgeTiles[k] == 0) {
      continue;
    }
    const PlanePoint a = band.corners[k];
    const PlanePoint b = band.corners[(k + 1) % 4];
    const double length = band.edgeLengthMm[k];
    const double ux = (b.x - a.x) / length;
    const double uy = (b.y - a.y) / length;
    const double along = (p.x - a.x) * ux + (p.y - a.y) * uy;
    const double across = -(p.x - a.x) * uy + (p.y - a.y) * ux;
    if (std::abs(across) > bandMm || along < bandMm || along > length - bandMm) {
      continue;
    }
    const double usable = length - 2.0 * bandMm;
    const auto segment = std::min(band.edgeTiles[k] - 1,
                                  static_cast<std::size_t>((along - bandMm) / usable *
                                                           static_cast<double>(band.edgeTiles[k])));
    return band.firstTile[k] + segment;
  }
  return std::nullopt;
}

// Sums of every tile in one photo. A pixel in the bands of two squares counts for neither.
std::vector<TileSums> photoTileSums(const GreyImage& photo, const Homography& toScreenMm,
                                    const std::vector<SquareBand>& bands, std::size_t tileCount,
                                    double bandMm) {
  std::vector<TileSums> sums(tileCount);
  const int w = photo.width;
  const int h = photo.height;
  // The markers lie on the photo, so its centre is on the screen plane's near side.
  const double side = toScreenMm.weight({0.5 * w, 0.5 * h});
  for (int y = 2; y < h - 2; ++y) {
    for (int x = 2; x < w - 2; ++x) {
      const PlanePoint mm = toScreenMm.map({x + 0.5, y + 0.5});
      if (!(toScreenMm.weight({x + 0.5, y + 0.5}) * side > 0.0) || !std::isfinite(mm.x) ||
          !std::isfinite(mm.y)) {
        continue; // beyond the photo's horizon of the screen plane
      }
      std::optional<std::size_t> tile;
      bool ambiguous = false;
      for (const auto& band : bands) {
        if (const auto t = tileOf(band, mm, bandMm)) {
          if (tile) {
            ambiguous = true;
            break;
          }
          tile = t;
        }
      }
      if (!tile || ambiguous) {
        continue;
      }
      const auto I = [&](int dx, int dy) { return static_cast<double>(photo.at(x + dx, y + dy)); };
      const double centre = I(0, 0);
      const double laplacian = I(-1, 0) + I(1, 0) + I(0, -1) + I(0, 1) - 4.0 * centre;
      const double gx =
          (I(1, -1) + 2.0 * I(1, 0) + I(1, 1)) - (I(-1, -1) + 2.0 * I(-1, 0) + I(-1, 1));
      const double gy =
          (I(-1, 1) + 2.0 * I(0, 1) + I(1, 1)) - (I(-1, -1) + 2.0 * I(0, -1) + I(1, -1));
      const double bx = I(2, 0) - centre;
      const double by = I(0, 2) - centre;
      TileSums& s = sums[*tile];
      s.n += 1.0;
      s.laplacian += laplacian;
      s.laplacianSquared += laplacian * laplacian;
      s.tenengrad += gx * gx + gy * gy;
      s.brenner += bx * bx + by * by;
      s.grey += centre;
    }
  }
  return sums;
}

std::string photoName(const FocusStackInput& input, std::size_t i) {
  return i < input.photoNames.size() ? input.photoNames[i] : fmt::format("photo {}", i + 1);
}

void checkInput(const FocusStackInput& input, const FocusStackOptions& options) {
  if (input.photos.size() != input.focusMm.size()) {
    throw DomainError(fmt::format("focus stack: {} photos but {} focus settings",
                                  input.photos.size(), input.focusMm.size()));
  }
  if (input.photos.size() < 3) {
    throw DomainError(fmt::format("focus stack: needs at least 3 photos to locate a peak, has {}",
                                  input.photos.size()));
  }
  if (input.squares.empty()) {
    throw DomainError("focus stack: no squares to measure");
  }
  if (!(options.bandMm > 0.0) || !(options.tileMm > 0.0)) {
    throw DomainError("focus stack: the band and tile sizes must be > 0");
  }
  if (!(options.confidence > 0.0 && options.confidence < 1.0)) {
    throw DomainError(
        fmt::format("focus stack: confidence {} is not in (0, 1)", options.confidence));
  }
  if (options.bootstrapSamples == 1) {
    throw DomainError("focus stack: a bootstrap needs at least 2 samples (or 0 for none)");
  }
  if (anyThreeCollinear(input.markerCentresMm)) {
    throw DomainError("focus stack: three of the markers' screen positions lie on one line");
  }
  for (std::size_t i = 0; i < input.photos.size(); ++i) {
    const GreyImage& photo = input.photos[i];
    if (photo.width < 5 || photo.height < 5 ||
        photo.pixels.size() != static_cast<std::size_t>(photo.width) * photo.height) {
      throw DomainError(fmt::format("focus stack: {} is {}x{} with {} values; a photo needs at "
                                    "least 5x5 and one value per pixel",
                                    photoName(input, i), photo.width, photo.height,
                                    photo.pixels.size()));
    }
    if (!std::all_of(photo.pixels.begin(), photo.pixels.end(),
                     [](float v) { return std::isfinite(v); })) {
      throw DomainError(
          fmt::format("focus stack: {} has a pixel that is not a number", photoName(input, i)));
    }
  }
  for (std::size_t i = 0; i < input.focusMm.size(); ++i) {
    if (!std::isfinite(input.focusMm[i])) {
      throw DomainError(
          fmt::format("focus stack: {} has a non-finite focus setting", photoName(input, i)));
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (input.focusMm[i] == input.focusMm[j]) {
        throw DomainError(fmt::format("focus stack: {} and {} share the focus setting {} mm",
                                      photoName(input, j), photoName(input, i), input.focusMm[i]));
      }
    }
  }
}

} // namespace

PlanePoint Homography::map(PlanePoint p) const {
  const double w = h[6] * p.x + h[7] * p.y + h[8];
  return {(h[0] * p.x + h[1] * p.y + h[2]) / w, (h[3] * p.x + h[4] * p.y + h[5]) / w};
}

std::optional<Homography> homographyFromPoints(const std::array<PlanePoint, 4>& from,
                                               const std::array<PlanePoint, 4>& to) {
  if (anyThreeCollinear(from) || anyThreeCollinear(to)) {
    return std::nullopt;
  }
  const Normalisation nf = normalisationOf(from);
  const Normalisation nt = normalisationOf(to);
  // u = (h0 x + h1 y + h2) / (h6 x + h7 y + 1), v likewise: two linear equations per point.
  std::vector<std::array<double, 9>> m(8);
  for (std::size_t i = 0; i < 4; ++i) {
    const PlanePoint p = nf.apply(from[i]);
    const PlanePoint q = nt.apply(to[i]);
    m[2 * i] = {p.x, p.y, 1.0, 0.0, 0.0, 0.0, -q.x * p.x, -q.x * p.y, q.x};
    m[2 * i + 1] = {0.0, 0.0, 0.0, p.x, p.y, 1.0, -q.y * p.x, -q.y * p.y, q.y};
  }
  if (!solveAugmented(m)) {
    return std::nullopt;
  }
  // H = T_to⁻¹ · Hn · T_from, with T(p) = s (p − c).
  const std::array<double, 9> hn{m[0][8], m[1][8], m[2][8], m[3][8], m[4][8],
                                 m[5][8], m[6][8], m[7][8], 1.0};
  const std::array<double, 9> tFrom{
      nf.scale, 0, -nf.scale * nf.cx, 0, nf.scale, -nf.scale * nf.cy, 0, 0, 1};
  const std::array<double, 9> tToInverse{1.0 / nt.scale, 0, nt.cx, 0, 1.0 / nt.scale,
                                         nt.cy,          0, 0,     1};
  const auto multiply = [](const std::array<double, 9>& a, const std::array<double, 9>& b) {
    std::array<double, 9> c{};
    for (std::size_t r = 0; r < 3; ++r) {
      for (std::size_t k = 0; k < 3; ++k) {
        for (std::size_t col = 0; col < 3; ++col) {
          c[3 * r + col] += a[3 * r + k] * b[3 * k + col];
        }
      }
    }
    return c;
  };
  Homography result;
  result.h = multiply(tToInverse, multiply(hn, tFrom));
  const double scale = result.h[8];
  for (double& v : result.h) {
    v /= scale;
  }
  return result;
}

MarkerSearch findMarkers(const GreyImage& photo) {
  std::vector<Blob> blobs = markerBlobs(photo);
  MarkerSearch search;
  search.found = std::min<std::size_t>(blobs.size(), 4);
  if (blobs.size() < 4) {
    return search;
  }
  std::partial_sort(blobs.begin(), blobs.begin() + 4, blobs.end(),
                    [](const Blob& a, const Blob& b) { return a.area > b.area; });
  // The four markers are alike; a lamp or a reflection among them is not.
  if (blobs[0].area > 4 * blobs[3].area) {
    search.problem = fmt::format("the four largest marker-like blobs differ in size ({} and {} "
                                 "pixels)",
                                 blobs[0].area, blobs[3].area);
    return search;
  }
  std::array<PlanePoint, 4> c{blobs[0].centre, blobs[1].centre, blobs[2].centre, blobs[3].centre};
  const auto pick = [&](auto key, bool largest) {
    std::size_t best = 0;
    for (std::size_t i = 1; i < 4; ++i) {
      if (largest ? key(c[i]) > key(c[best]) : key(c[i]) < key(c[best])) {
        best = i;
      }
    }
    return best;
  };
  const auto sum = [](PlanePoint p) { return p.x + p.y; };
  const auto difference = [](PlanePoint p) { return p.x - p.y; };
  const std::array<std::size_t, 4> order{pick(sum, false), pick(difference, true), pick(sum, true),
                                         pick(difference, false)};
  for (std::size_t i = 0; i < 4; ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (order[i] == order[j]) {
        search.problem = "the four markers do not form the corners of a quadrilateral (is the "
                         "camera turned by more than 45 degrees?)";
        return search;
      }
    }
  }
  search.centresPx = std::array<PlanePoint, 4>{c[order[0]], c[order[1]], c[order[2]], c[order[3]]};
  return search;
}

std::string_view edgeSelectionName(EdgeSelection edges) {
  switch (edges) {
  case EdgeSelection::All:
    return "all";
  case EdgeSelection::Vertical:
    return "vertical";
  case EdgeSelection::Horizontal:
    return "horizontal";
  }
  return "?";
}

std::string_view sharpnessMeasureName(SharpnessMeasure measure) {
  switch (measure) {
  case SharpnessMeasure::LaplacianVariance:
    return "laplacian_variance";
  case SharpnessMeasure::Tenengrad:
    return "tenengrad";
  case SharpnessMeasure::NormalisedBrenner:
    return "normalised_brenner";
  }
  return "?";
}

double peakFocus(std::span<const double> focusMm, std::span<const double> sharpness, PeakFit fit) {
  const std::size_t n = focusMm.size();
  const auto top = static_cast<std::size_t>(std::max_element(sharpness.begin(), sharpness.end()) -
                                            sharpness.begin());
  if (top == 0 || top + 1 == n) {
    return focusMm[top];
  }
  const double x0 = focusMm[top - 1], x1 = focusMm[top], x2 = focusMm[top + 1];
  double y0 = sharpness[top - 1], y1 = sharpness[top], y2 = sharpness[top + 1];
  if (fit == PeakFit::Gaussian && y0 > 0.0 && y2 > 0.0) {
    y0 = std::log(y0);
    y1 = std::log(y1);
    y2 = std::log(y2);
  }
  // The parabola through three unequally spaced points, a x² + b x + c: its vertex −b / 2a.
  const double d01 = (y1 - y0) / (x1 - x0);
  const double d12 = (y2 - y1) / (x2 - x1);
  const double a = (d12 - d01) / (x2 - x0);
  if (!(a < 0.0)) {
    return x1; // a flat top: no curvature to place the vertex by
  }
  const double b = d01 - a * (x0 + x1);
  return std::clamp(-b / (2.0 * a), x0, x2);
}

PlanePoint projectToScreenPlane(const std::array<double, 3>& pointMm,
                                const std::array<double, 3>& cameraMm) {
  const double t = cameraMm[2] / (cameraMm[2] - pointMm[2]);
  return {cameraMm[0] + t * (pointMm[0] - cameraMm[0]),
          cameraMm[1] + t * (pointMm[1] - cameraMm[1])};
}

FocusStackAnalysis analyzeFocusStack(const FocusStackInput& input,
                                     const FocusStackOptions& options) {
  checkInput(input, options);
  const std::size_t photos = input.photos.size();
  FocusStackAnalysis analysis;
  analysis.photoOrder.resize(photos);
  std::iota(analysis.photoOrder.begin(), analysis.photoOrder.end(), std::size_t{0});
  std::sort(analysis.photoOrder.begin(), analysis.photoOrder.end(),
            [&](std::size_t a, std::size_t b) { return input.focusMm[a] < input.focusMm[b]; });
  for (const std::size_t i : analysis.photoOrder) {
    analysis.focusMm.push_back(input.focusMm[i]);
  }

  std::size_t tileCount = 0;
  const std::vector<SquareBand> bands = squareBands(input.squares, options, tileCount);
  // sums[photo in focus order][tile]
  std::vector<std::vector<TileSums>> sums;
  analysis.markersPx.resize(photos);
  for (const std::size_t i : analysis.photoOrder) {
    const MarkerSearch search = findMarkers(input.photos[i]);
    if (!search.centresPx) {
      throw InputError(search.problem.empty()
                           ? fmt::format("{}: found {} of the 4 corner markers (filled squares "
                                         "the scene draws on the screen plane)",
                                         photoName(input, i), search.found)
                           : fmt::format("{}: {}", photoName(input, i), search.problem));
    }
    analysis.markersPx[i] = *search.centresPx;
    const auto toScreen = homographyFromPoints(*search.centresPx, input.markerCentresMm);
    if (!toScreen) {
      throw InputError(
          fmt::format("{}: three of the four markers lie on one line", photoName(input, i)));
    }
    sums.push_back(photoTileSums(input.photos[i], *toScreen, bands, tileCount, options.bandMm));
  }

  // A square's tiles that hold pixels in every photo: a tile off one photo's edge, or
  // shared with another square's band, would make that photo's measure incomparable.
  const auto squareTiles = [&](std::size_t s) {
    std::vector<std::size_t> tiles;
    std::size_t emptyIn = photos; // a photo in which every tile of the square is empty
    for (std::size_t p = 0; p < photos && emptyIn == photos; ++p) {
      bool any = false;
      for (std::size_t k = 0; k < 4; ++k) {
        for (std::size_t t = 0; t < bands[s].edgeTiles[k]; ++t) {
          any = any || sums[p][bands[s].firstTile[k] + t].n > 0.0;
        }
      }
      if (!any) {
        emptyIn = p;
      }
    }
    if (emptyIn < photos) {
      throw InputError(fmt::format("{}: {} has no measuring region in this photo (off its "
                                   "edge, or its edges shorter than twice the band)",
                                   photoName(input, analysis.photoOrder[emptyIn]),
                                   input.squares[s].label));
    }
    for (std::size_t k = 0; k < 4; ++k) {
      for (std::size_t t = 0; t < bands[s].edgeTiles[k]; ++t) {
        const std::size_t tile = bands[s].firstTile[k] + t;
        bool everywhere = true;
        for (std::size_t p = 0; p < photos; ++p) {
          everywhere = everywhere && sums[p][tile].n > 0.0;
        }
        if (everywhere) {
          tiles.push_back(tile);
        }
      }
    }
    return tiles;
  };
  // The curve of every measure over the stack for a multiset of tiles (tile, times).
  const auto curves = [&](const std::vector<std::pair<std::size_t, double>>& tiles) {
    std::array<std::vector<double>, 3> out;
    for (std::size_t p = 0; p < photos; ++p) {
      TileSums total;
      for (const auto& [tile, times] : tiles) {
        total.add(sums[p][tile], times);
      }
      for (std::size_t m = 0; m < 3; ++m) {
        out[m].push_back(measureOf(total, kSharpnessMeasures[m]));
      }
    }
    return out;
  };

  analysis.measures.resize(3);
  for (std::size_t m = 0; m < 3; ++m) {
    analysis.measures[m].measure = kSharpnessMeasures[m];
  }
  for (std::size_t s = 0; s < input.squares.size(); ++s) {
    const std::vector<std::size_t> tiles = squareTiles(s);
    std::vector<std::pair<std::size_t, double>> all;
    for (const std::size_t t : tiles) {
      all.emplace_back(t, 1.0);
    }
    const auto curve = curves(all);
    std::vector<double> bootstrapPeaks[3];
    if (options.bootstrapSamples > 0 && !tiles.empty()) {
      // One stream per square: a square's interval does not depend on the others.
      Random rng(deriveStreamSeed(options.bootstrapSeed, s));
      std::vector<double> counts(tiles.size());
      for (std::size_t b = 0; b < options.bootstrapSamples; ++b) {
        std::fill(counts.begin(), counts.end(), 0.0);
        for (std::size_t k = 0; k < tiles.size(); ++k) {
          counts[rng.below(tiles.size())] += 1.0;
        }
        std::vector<std::pair<std::size_t, double>> drawn;
        for (std::size_t k = 0; k < tiles.size(); ++k) {
          if (counts[k] > 0.0) {
            drawn.emplace_back(tiles[k], counts[k]);
          }
        }
        const auto replicate = curves(drawn);
        for (std::size_t m = 0; m < 3; ++m) {
          bootstrapPeaks[m].push_back(peakFocus(analysis.focusMm, replicate[m], options.peakFit));
        }
      }
    }
    for (std::size_t m = 0; m < 3; ++m) {
      SquareFocus focus;
      focus.square = s;
      focus.tiles = tiles.size();
      const auto top = static_cast<std::size_t>(std::max_element(curve[m].begin(), curve[m].end()) -
                                                curve[m].begin());
      const double maximum = curve[m][top];
      if (tiles.empty()) {
        throw InputError(fmt::format("focus stack: {} has no tile that lies in every photo",
                                     input.squares[s].label));
      }
      if (!(maximum > 0.0)) {
        throw InputError(fmt::format("focus stack: {} shows no structure in any photo (its {} "
                                     "is 0 throughout)",
                                     input.squares[s].label,
                                     sharpnessMeasureName(kSharpnessMeasures[m])));
      }
      for (const double v : curve[m]) {
        focus.normalisedCurve.push_back(v / maximum);
      }
      TileSums sharpest;
      for (const std::size_t t : tiles) {
        sharpest.add(sums[top][t], 1.0);
      }
      focus.pixels = static_cast<std::size_t>(sharpest.n);
      focus.peakFocusMm = peakFocus(analysis.focusMm, curve[m], options.peakFit);
      focus.peakAtStackEnd = top == 0 || top + 1 == photos;
      if (!bootstrapPeaks[m].empty()) {
        const double tail = 0.5 * (1.0 - options.confidence);
        focus.ciLowMm = quantileType7(bootstrapPeaks[m], tail);
        focus.ciHighMm = quantileType7(bootstrapPeaks[m], 1.0 - tail);
      } else {
        focus.ciLowMm = focus.ciHighMm = kNaN;
      }
      analysis.measures[m].squares.push_back(std::move(focus));
    }
  }

  std::vector<double> depths;
  for (const auto& square : input.squares) {
    depths.push_back(square.depthMm);
  }
  std::vector<double> distinct = depths;
  std::sort(distinct.begin(), distinct.end());
  distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
  for (auto& measure : analysis.measures) {
    if (distinct.size() < 2) {
      continue;
    }
    // A peak at the first or last photo is censored (the true one may lie beyond the
    // stack): it stays out of the line, and the count says so.
    std::vector<double> x, peaks;
    for (std::size_t q = 0; q < measure.squares.size(); ++q) {
      if (measure.squares[q].peakAtStackEnd) {
        ++measure.peaksAtStackEnd;
        continue;
      }
      x.push_back(depths[q]);
      peaks.push_back(measure.squares[q].peakFocusMm);
    }
    std::vector<double> spread = x;
    std::sort(spread.begin(), spread.end());
    if (x.size() >= 3 && spread.front() < spread.back()) {
      measure.peakOnDepth = linearRegression(x, peaks, options.confidence);
    }
  }
  return analysis;
}

} // namespace depthcue::analysis

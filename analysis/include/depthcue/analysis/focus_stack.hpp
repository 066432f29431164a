#pragma once

// Focus-stack analysis: does a display give an accommodation cue? A camera photographs the
// focus-squares scene at a series of focus settings; a square that the display really
// reconstructs at depth z is sharpest when the camera is focused at z, so across squares the
// focus of peak sharpness moves with depth. On a flat image every square peaks at the screen.
//
// Steps, for each photo:
//  1. The four filled markers the scene draws on the screen plane are found (Otsu threshold,
//     8-connected components, the four largest nearly solid, square blobs) and a homography
//     maps photo pixels to screen-plane millimetres through their centres.
//  2. Each square's measuring region is a band of half-width `bandMm` around its outline as
//     the camera sees it on the screen plane, without the corner zones (within `bandMm` of a
//     corner along the edge), where two edges' blur overlaps and the line ends differ by
//     display. The band is cut into tiles of `tileMm` along each edge for the bootstrap.
//  3. Three sharpness measures over the region, on photo pixels (a grey value per pixel):
//       variance of the Laplacian  Var(I(x−1,y) + I(x+1,y) + I(x,y−1) + I(x,y+1) − 4 I(x,y))
//       Tenengrad                  mean(Gx² + Gy²), Gx, Gy the 3×3 Sobel responses
//       normalised Brenner         mean((I(x+2,y) − I(x,y))² + (I(x,y+2) − I(x,y))²) / mean(I)²
//     (Brenner is divided by the squared mean grey level so exposure changes cancel.)
// The bands include the dark background around each line, so every measure sees the line's
// profile; a bright scene element other than the squares (a marker) never enters a band.
// Then per square and measure: the curve over the stack normalised to its maximum, the focus
// of peak sharpness from a parabola (or Gaussian: a parabola in log sharpness) through the
// highest point and its two neighbours, a percentile bootstrap interval of that peak from
// resampling the square's tiles with replacement (the same tiles in every photo of one
// replicate), and, over squares, the least-squares line of peak focus on depth.

#include "depthcue/analysis/grey_image.hpp"
#include "depthcue/analysis/regression.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace depthcue::analysis {

struct PlanePoint {
  double x = 0.0;
  double y = 0.0;
};

// A plane projective map (row-major 3×3, h[8] = 1).
struct Homography {
  std::array<double, 9> h{1, 0, 0, 0, 1, 0, 0, 0, 1};
  PlanePoint map(PlanePoint p) const;
  // The projective weight of p: points whose weight has the other sign than the photo's own
  // lie beyond the horizon of the plane and map to mirrored positions.
  double weight(PlanePoint p) const { return h[6] * p.x + h[7] * p.y + h[8]; }
};

// The homography taking from[i] to to[i]; nullopt when three of either set are collinear.
std::optional<Homography> homographyFromPoints(const std::array<PlanePoint, 4>& from,
                                               const std::array<PlanePoint, 4>& to);

// The four markers' centres in photo pixels, ordered top-left, top-right, bottom-right,
// bottom-left as the photo shows them (the camera must be upright within 45°). nullopt
// with `found` set when fewer than four marker-like blobs are in the photo.
struct MarkerSearch {
  std::optional<std::array<PlanePoint, 4>> centresPx;
  std::size_t found = 0;
  std::string problem = {}; // when four were found but they cannot be the markers
};
MarkerSearch findMarkers(const GreyImage& photo);

// A square as the camera sees it on the screen plane (mm, y up), and its true depth.
struct SquareOutline {
  std::array<PlanePoint, 4> cornersMm; // in order around the square
  double depthMm = 0.0;
  std::string label; // "collection 1 square 2"
};

enum class SharpnessMeasure { LaplacianVariance, Tenengrad, NormalisedBrenner };
inline constexpr std::array<SharpnessMeasure, 3> kSharpnessMeasures{
    SharpnessMeasure::LaplacianVariance, SharpnessMeasure::Tenengrad,
    SharpnessMeasure::NormalisedBrenner};
std::string_view sharpnessMeasureName(SharpnessMeasure measure); // "laplacian_variance", ...

enum class PeakFit { Parabola, Gaussian };

// Which edges of each square are measured. A display with horizontal parallax only (the
// light field) reconstructs depth for vertical edges alone: its horizontal edges lie at the
// screen for every eye height, so they peak at the screen whatever the square's depth.
enum class EdgeSelection { All, Vertical, Horizontal };
std::string_view edgeSelectionName(EdgeSelection edges); // "all", "vertical", "horizontal"

struct FocusStackOptions {
  double bandMm = 4.0;
  double tileMm = 8.0;
  PeakFit peakFit = PeakFit::Gaussian;
  EdgeSelection edges = EdgeSelection::All; // vertical: |dy| > |dx| on the screen
  std::size_t bootstrapSamples = 1000;      // 0: no interval
  std::uint64_t bootstrapSeed = 1;
  double confidence = 0.95;
};

struct FocusStackInput {
  std::vector<GreyImage> photos;
  std::vector<double> focusMm;         // focus distance of each photo (any order; distinct)
  std::vector<std::string> photoNames; // for messages; may be empty
  std::vector<SquareOutline> squares;
  // Where the markers' centres lie on the screen plane (mm, y up), in the order of
  // MarkerSearch::centresPx: top-left, top-right, bottom-right, bottom-left.
  std::array<PlanePoint, 4> markerCentresMm;
};

struct SquareFocus {
  std::size_t square = 0;
  std::vector<double> normalisedCurve; // per photo in increasing focus order, max 1
  double peakFocusMm = 0.0;
  double ciLowMm = 0.0, ciHighMm = 0.0; // NaN without a bootstrap
  bool peakAtStackEnd = false;          // the sharpest photo is the first or last
  std::size_t pixels = 0;               // region pixels in the sharpest photo
  std::size_t tiles = 0;
};

struct MeasureFocus {
  SharpnessMeasure measure = SharpnessMeasure::LaplacianVariance;
  std::vector<SquareFocus> squares;
  // Over the squares whose peak lies inside the stack; nullopt when fewer than 3 do or they
  // share one depth.
  std::optional<LinearFit> peakOnDepth;
  std::size_t peaksAtStackEnd = 0; // squares left out of the line (censored peaks)
};

struct FocusStackAnalysis {
  std::vector<double> focusMm;                      // increasing
  std::vector<std::size_t> photoOrder;              // input index of each, in that order
  std::vector<std::array<PlanePoint, 4>> markersPx; // per photo, input order
  std::vector<MeasureFocus> measures;               // in kSharpnessMeasures order
};

// Throws InputError naming the photo when its markers are not found or a square's region
// holds no pixels in it; DomainError for inconsistent input (sizes, fewer than three photos,
// repeated focus settings, photos without one finite value per pixel, markers on a line,
// options out of range). A tile counts only where it holds pixels in every photo.
FocusStackAnalysis analyzeFocusStack(const FocusStackInput& input,
                                     const FocusStackOptions& options = {});

// The focus of peak sharpness from a curve sampled at increasing `focusMm`: the vertex of the
// parabola through the maximum and its neighbours (Gaussian: through log values), clamped to
// the neighbours' span; the end point itself when the maximum is at an end.
double peakFocus(std::span<const double> focusMm, std::span<const double> sharpness, PeakFit fit);

// Where `pointMm` (x, y, z; z toward the viewer) appears on the screen plane z = 0 seen from
// `cameraMm` (z > pointMm's z): the intersection of the line camera → point with the plane.
PlanePoint projectToScreenPlane(const std::array<double, 3>& pointMm,
                                const std::array<double, 3>& cameraMm);

} // namespace depthcue::analysis

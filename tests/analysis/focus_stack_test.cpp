#include "depthcue/analysis/focus_stack.hpp"
#include "depthcue/analysis/regression.hpp"
#include "depthcue/core/error.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

using namespace depthcue::analysis;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

// A synthetic photo of a focus-squares layout: the screen plane (mm, y up) seen through a
// known homography (screen mm -> photo px), four filled markers, and square outlines whose
// blur (Gaussian, sd in mm) each caller chooses. Rendered by integrating each pixel's centre
// through the inverse map, so the photo is a perspective view, not an axis-aligned raster.
struct SyntheticLayout {
  std::array<PlanePoint, 4> markersMm{PlanePoint{-120, 60}, PlanePoint{120, 60},
                                      PlanePoint{120, -60}, PlanePoint{-120, -60}};
  double markerMm = 16.0;
  std::vector<SquareOutline> squares;
};

SquareOutline square(double cx, double cy, double edge, double depth, const std::string& label) {
  const double h = 0.5 * edge;
  return {{PlanePoint{cx - h, cy - h}, PlanePoint{cx + h, cy - h}, PlanePoint{cx + h, cy + h},
           PlanePoint{cx - h, cy + h}},
          depth,
          label};
}

// Distance from p to segment a-b.
double segmentDistance(PlanePoint p, PlanePoint a, PlanePoint b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double t =
      std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
  return std::hypot(p.x - (a.x + t * dx), p.y - (a.y + t * dy));
}

// `blurMm` per square for its vertical edges, `horizontalBlurMm` (when given) for its
// horizontal ones: a display with horizontal parallax only blurs the two differently.
GreyImage photo(const SyntheticLayout& layout, const Homography& photoToScreen, int w, int h,
                const std::vector<double>& blurMm,
                const std::vector<double>& horizontalBlurMm = {}) {
  GreyImage image{w, h, std::vector<float>(static_cast<std::size_t>(w) * h, 0.05f)};
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const PlanePoint p = photoToScreen.map({x + 0.5, y + 0.5});
      double v = 0.05;
      for (const auto& m : layout.markersMm) {
        if (std::abs(p.x - m.x) <= 0.5 * layout.markerMm &&
            std::abs(p.y - m.y) <= 0.5 * layout.markerMm) {
          v = 1.0;
        }
      }
      for (std::size_t s = 0; s < layout.squares.size(); ++s) {
        const auto& c = layout.squares[s].cornersMm;
        double line = 0.0;
        for (std::size_t k = 0; k < 4; ++k) {
          const double d = segmentDistance(p, c[k], c[(k + 1) % 4]);
          const bool horizontal = k % 2 == 0; // bottom, right, top, left
          const double blur =
              horizontal && !horizontalBlurMm.empty() ? horizontalBlurMm[s] : blurMm[s];
          // A 1 mm line blurred by a Gaussian of sd blur (sd 0.3 mm at best focus).
          const double sd = std::hypot(0.3, blur);
          line = std::max(line, 0.8 * (0.4 / sd) * std::exp(-0.5 * d * d / (sd * sd)));
        }
        v += line;
      }
      image.pixels[static_cast<std::size_t>(y) * w + x] = static_cast<float>(std::min(v, 1.0));
    }
  }
  return image;
}

} // namespace

TEST_CASE("a homography from four point pairs maps them and the points between them") {
  // A known projective map: rotation, scale, shear and perspective terms.
  Homography known;
  known.h = {2.1, 0.3, 40.0, -0.2, 1.9, 25.0, 0.0004, -0.0003, 1.0};
  const std::array<PlanePoint, 4> from{PlanePoint{-120, 60}, PlanePoint{120, 60},
                                       PlanePoint{120, -60}, PlanePoint{-120, -60}};
  std::array<PlanePoint, 4> to;
  for (std::size_t i = 0; i < 4; ++i) {
    to[i] = known.map(from[i]);
  }
  const auto fitted = homographyFromPoints(from, to);
  REQUIRE(fitted);
  for (const PlanePoint p : {PlanePoint{0, 0}, PlanePoint{37.5, -12.25}, PlanePoint{-100, 55}}) {
    CHECK_THAT(fitted->map(p).x, WithinAbs(known.map(p).x, 1e-9));
    CHECK_THAT(fitted->map(p).y, WithinAbs(known.map(p).y, 1e-9));
  }
  std::array<PlanePoint, 4> collinear = from;
  collinear[2] = {0.0, 60.0}; // on the line through the first two
  CHECK_FALSE(homographyFromPoints(collinear, to));
}

TEST_CASE("the four corner markers are found in order and wireframe squares are not taken") {
  SyntheticLayout layout;
  layout.squares = {square(0, 0, 60, 0, "a"), square(0, 0, 90, 0, "b")};
  const auto toPhoto =
      homographyFromPoints(layout.markersMm, {PlanePoint{60, 40}, PlanePoint{560, 52},
                                              PlanePoint{548, 330}, PlanePoint{70, 318}});
  REQUIRE(toPhoto);
  const auto toScreen = homographyFromPoints(
      {PlanePoint{60, 40}, PlanePoint{560, 52}, PlanePoint{548, 330}, PlanePoint{70, 318}},
      layout.markersMm);
  const GreyImage image = photo(layout, *toScreen, 640, 380, {0.0, 0.0});
  const MarkerSearch search = findMarkers(image);
  REQUIRE(search.centresPx);
  const std::array<PlanePoint, 4> expected{PlanePoint{60, 40}, PlanePoint{560, 52},
                                           PlanePoint{548, 330}, PlanePoint{70, 318}};
  for (std::size_t i = 0; i < 4; ++i) {
    // The centroid of a projected square is not the image of its centre; within a pixel here.
    CHECK_THAT((*search.centresPx)[i].x, WithinAbs(expected[i].x, 1.0));
    CHECK_THAT((*search.centresPx)[i].y, WithinAbs(expected[i].y, 1.0));
  }

  SyntheticLayout three = layout;
  three.markersMm[3] = {-2000, -2000}; // off the photo
  const GreyImage missing = photo(three, *toScreen, 640, 380, {0.0, 0.0});
  const MarkerSearch partial = findMarkers(missing);
  CHECK_FALSE(partial.centresPx);
  CHECK(partial.found == 3);
}

TEST_CASE("the peak of a focus curve is the vertex through the top three points") {
  const std::vector<double> focus{900, 950, 975, 1000, 1060, 1100};
  std::vector<double> parabola, gaussian;
  for (const double f : focus) {
    parabola.push_back(5.0 - 1e-4 * (f - 983.0) * (f - 983.0));
    gaussian.push_back(std::exp(-0.5 * (f - 991.0) * (f - 991.0) / (40.0 * 40.0)));
  }
  // Exact for the family each fit assumes, with unequal spacing.
  CHECK_THAT(peakFocus(focus, parabola, PeakFit::Parabola), WithinAbs(983.0, 1e-9));
  CHECK_THAT(peakFocus(focus, gaussian, PeakFit::Gaussian), WithinAbs(991.0, 1e-9));
  // The parabola fit of a Gaussian is close but not exact.
  CHECK_THAT(peakFocus(focus, gaussian, PeakFit::Parabola), WithinAbs(991.0, 5.0));
  const std::vector<double> rising{1, 2, 3, 4, 5, 6};
  CHECK(peakFocus(focus, rising, PeakFit::Gaussian) == 1100.0);
}

TEST_CASE("simple linear regression matches R's lm on the cars data") {
  // R 4.2: summary(lm(dist ~ speed, data = cars)); confint(...).
  const std::vector<double> speed{4,  4,  7,  7,  8,  9,  10, 10, 10, 11, 11, 12, 12,
                                  12, 12, 13, 13, 13, 13, 14, 14, 14, 14, 15, 15, 15,
                                  16, 16, 17, 17, 17, 18, 18, 18, 18, 19, 19, 19, 20,
                                  20, 20, 20, 20, 22, 23, 24, 24, 24, 24, 25};
  const std::vector<double> dist{2,  10, 4,  22, 16, 10, 18, 26, 34, 17,  28, 14, 20,
                                 24, 28, 26, 34, 34, 46, 26, 36, 60, 80,  20, 26, 54,
                                 32, 40, 32, 40, 50, 42, 56, 76, 84, 36,  46, 68, 32,
                                 48, 52, 56, 64, 66, 54, 70, 92, 93, 120, 85};
  const LinearFit fit = linearRegression(speed, dist);
  CHECK_THAT(fit.slope, WithinRel(3.932408759124087, 1e-13));
  CHECK_THAT(fit.intercept, WithinRel(-17.579094890510948, 1e-13));
  CHECK_THAT(fit.slopeSe, WithinRel(0.4155128, 1e-6));
  CHECK_THAT(fit.t, WithinRel(9.463990, 1e-6));
  CHECK(fit.df == 48.0);
  CHECK_THAT(fit.p, WithinRel(1.489836e-12, 1e-5));
  CHECK_THAT(fit.slopeCiLow, WithinRel(3.096964, 1e-6));
  CHECK_THAT(fit.slopeCiHigh, WithinRel(4.767853, 1e-6));
  CHECK_THAT(fit.rSquared, WithinRel(0.6510794, 1e-6));
  CHECK_THAT(fit.residualSd, WithinRel(15.37959, 1e-6));

  CHECK_THROWS_WITH(linearRegression(std::vector<double>{1, 1, 1}, std::vector<double>{1, 2, 3}),
                    "linear regression: every x is the same, so no slope can be fitted");
  CHECK_THROWS_WITH(linearRegression(std::vector<double>{1, 2}, std::vector<double>{1, 2}),
                    "linear regression: needs at least 3 points, has 2");
}

TEST_CASE("a synthetic focus stack gives each square's focus and the slope on depth") {
  // Three squares at depths -50, 0, 50 mm; a camera at 1000 mm focuses square s best at
  // 1000 - depth. Blur grows with the focus error (thin-lens circle of confusion on the
  // screen, aperture 30 mm).
  SyntheticLayout layout;
  layout.squares = {square(-70, 0, 50, -50, "back"), square(0, 0, 50, 0, "screen"),
                    square(70, 0, 50, 50, "front")};
  const std::array<PlanePoint, 4> photoCorners{PlanePoint{40, 30}, PlanePoint{610, 44},
                                               PlanePoint{596, 330}, PlanePoint{52, 318}};
  const auto toScreen = homographyFromPoints(photoCorners, layout.markersMm);
  REQUIRE(toScreen);
  FocusStackInput input;
  input.markerCentresMm = layout.markersMm;
  input.squares = layout.squares;
  const std::vector<double> focus{1080, 940, 1000, 1060, 960, 1040, 920, 1020, 980};
  for (const double f : focus) {
    std::vector<double> blur;
    for (const auto& s : layout.squares) {
      const double sharpAt = 1000.0 - s.depthMm;
      blur.push_back(30.0 * std::abs(f - sharpAt) / f);
    }
    input.photos.push_back(photo(layout, *toScreen, 650, 360, blur));
    input.focusMm.push_back(f);
  }
  FocusStackOptions options;
  options.bootstrapSamples = 200;
  const FocusStackAnalysis analysis = analyzeFocusStack(input, options);
  REQUIRE(analysis.focusMm.front() == 920.0);
  REQUIRE(analysis.focusMm.back() == 1080.0);
  REQUIRE(analysis.measures.size() == 3);
  for (const auto& measure : analysis.measures) {
    INFO(sharpnessMeasureName(measure.measure));
    REQUIRE(measure.squares.size() == 3);
    for (std::size_t s = 0; s < 3; ++s) {
      const SquareFocus& sq = measure.squares[s];
      const double truth = 1000.0 - layout.squares[s].depthMm;
      CHECK_THAT(sq.peakFocusMm, WithinAbs(truth, 1.0)); // a twentieth of the 20 mm spacing
      CHECK(sq.ciLowMm <= sq.peakFocusMm);
      CHECK(sq.ciHighMm >= sq.peakFocusMm);
      CHECK_FALSE(sq.peakAtStackEnd);
      CHECK(*std::max_element(sq.normalisedCurve.begin(), sq.normalisedCurve.end()) == 1.0);
    }
    REQUIRE(measure.peakOnDepth);
    CHECK(measure.peaksAtStackEnd == 0);
    CHECK_THAT(measure.peakOnDepth->slope, WithinAbs(-1.0, 0.01));
    CHECK(measure.peakOnDepth->p < 0.05);
  }

  SECTION("the same seed gives the same intervals, another seed others") {
    const FocusStackAnalysis again = analyzeFocusStack(input, options);
    CHECK(again.measures[1].squares[2].ciLowMm == analysis.measures[1].squares[2].ciLowMm);
    CHECK(again.measures[1].squares[2].ciHighMm == analysis.measures[1].squares[2].ciHighMm);
    FocusStackOptions reseeded = options;
    reseeded.bootstrapSeed = 7;
    const FocusStackAnalysis other = analyzeFocusStack(input, reseeded);
    bool differs = false;
    for (std::size_t q = 0; q < 3; ++q) {
      const SquareFocus& a = analysis.measures[0].squares[q];
      const SquareFocus& b = other.measures[0].squares[q];
      differs = differs || a.ciLowMm != b.ciLowMm || a.ciHighMm != b.ciHighMm;
      // Both intervals are tight around the truth: no replicate fell onto the stack's end.
      CHECK(b.ciLowMm > 1000.0 - layout.squares[q].depthMm - 10.0);
      CHECK(b.ciHighMm < 1000.0 - layout.squares[q].depthMm + 10.0);
    }
    CHECK(differs);
  }
  SECTION("a photo without its markers is named") {
    FocusStackInput broken = input;
    broken.photoNames = std::vector<std::string>(focus.size(), "x");
    broken.photoNames[4] = "shot5.jpg";
    std::fill(broken.photos[4].pixels.begin(), broken.photos[4].pixels.end(), 0.2f);
    CHECK_THROWS_WITH(analyzeFocusStack(broken, options),
                      "shot5.jpg: found 0 of the 4 corner markers (filled squares the scene "
                      "draws on the screen plane)");
  }
  SECTION("repeated focus settings and short stacks are refused") {
    FocusStackInput repeated = input;
    repeated.focusMm[3] = repeated.focusMm[0];
    CHECK_THROWS_WITH(analyzeFocusStack(repeated, options),
                      "focus stack: photo 1 and photo 4 share the focus setting 1080 mm");
    FocusStackInput shortStack = input;
    shortStack.photos.resize(2);
    shortStack.focusMm.resize(2);
    CHECK_THROWS_WITH(analyzeFocusStack(shortStack, options),
                      "focus stack: needs at least 3 photos to locate a peak, has 2");
  }
}

TEST_CASE("with horizontal parallax only the vertical edges focus at depth, the horizontal at "
          "the screen") {
  // The vertical edges of square s are sharpest at 1000 - depth, its horizontal edges at the
  // screen (1000 mm) whatever the depth, as on the light field display.
  SyntheticLayout layout;
  layout.squares = {square(-70, 0, 50, -50, "back"), square(0, 0, 50, 0, "screen"),
                    square(70, 0, 50, 50, "front")};
  const auto toScreen = homographyFromPoints(
      {PlanePoint{30, 20}, PlanePoint{620, 20}, PlanePoint{620, 340}, PlanePoint{30, 340}},
      layout.markersMm);
  FocusStackInput input;
  input.markerCentresMm = layout.markersMm;
  input.squares = layout.squares;
  for (const double f : {920.0, 940.0, 960.0, 980.0, 1000.0, 1020.0, 1040.0, 1060.0, 1080.0}) {
    std::vector<double> vertical, horizontal;
    for (const auto& q : layout.squares) {
      vertical.push_back(30.0 * std::abs(f - (1000.0 - q.depthMm)) / f);
      horizontal.push_back(30.0 * std::abs(f - 1000.0) / f);
    }
    input.photos.push_back(photo(layout, *toScreen, 650, 360, vertical, horizontal));
    input.focusMm.push_back(f);
  }
  FocusStackOptions options;
  options.bootstrapSamples = 0;
  options.edges = EdgeSelection::Vertical;
  const FocusStackAnalysis v = analyzeFocusStack(input, options);
  options.edges = EdgeSelection::Horizontal;
  const FocusStackAnalysis h = analyzeFocusStack(input, options);
  for (std::size_t m = 0; m < 3; ++m) {
    INFO(sharpnessMeasureName(kSharpnessMeasures[m]));
    CHECK_THAT(v.measures[m].peakOnDepth->slope, WithinAbs(-1.0, 0.02));
    CHECK_THAT(h.measures[m].peakOnDepth->slope, WithinAbs(0.0, 0.02));
    CHECK(v.measures[m].squares[0].tiles == h.measures[m].squares[0].tiles);
    CHECK(std::isnan(v.measures[m].squares[0].ciLowMm)); // no bootstrap asked for
  }
}

TEST_CASE("a square off one photo's edge is named with that photo") {
  SyntheticLayout layout;
  layout.squares = {square(-70, 0, 50, -50, "back"), square(0, 0, 50, 0, "screen"),
                    square(70, 0, 50, 50, "front")};
  FocusStackInput input;
  input.markerCentresMm = layout.markersMm;
  input.squares = layout.squares;
  input.squares[2].cornersMm = {PlanePoint{400, -10}, PlanePoint{450, -10}, PlanePoint{450, 40},
                                PlanePoint{400, 40}}; // far right of every photo
  const auto toScreen = homographyFromPoints(
      {PlanePoint{30, 20}, PlanePoint{620, 20}, PlanePoint{620, 340}, PlanePoint{30, 340}},
      layout.markersMm);
  for (const double f : {960.0, 1000.0, 1040.0}) {
    input.photos.push_back(photo(layout, *toScreen, 650, 360, {0.0, 0.0, 0.0}));
    input.focusMm.push_back(f);
    input.photoNames.push_back("shot at " + std::to_string(static_cast<int>(f)));
  }
  CHECK_THROWS_WITH(analyzeFocusStack(input),
                    "shot at 960: front has no measuring region in this photo (off its edge, or "
                    "its edges shorter than twice the band)");
  FocusStackInput flatMarkers = input;
  flatMarkers.markerCentresMm = {};
  CHECK_THROWS_WITH(analyzeFocusStack(flatMarkers),
                    "focus stack: three of the markers' screen positions lie on one line");
}

#pragma once

// The depth-discrimination pair (experiment 3): two rectangles side by side, one d farther
// back. The back one is enlarged to b = a + a·d/N so both subtend the same angle from the
// nominal viewer at distance N (the study's compensation), making size no cue.

#include "depthcue/stimuli/scene.hpp"

#include <cstdint>

namespace depthcue::stimuli {

struct RectanglePairParams {
  double baseSizeMm = 0.0;        // a: width of the front rectangle (required, > 0)
  double aspect = 1.0;            // height / width of both rectangles
  double viewingDistanceMm = 0.0; // N: viewer to the front rectangle's plane (required, > 0)
  double depthMm = 0.0;           // d: how much farther back the back rectangle is (≥ 0)
  double frontZMm = 0.0;          // z of the front rectangle (0: on the screen)
  double fieldOfViewDeg = 50.0;   // θ: the display emits each point within ±θ/2 horizontally
  double marginMm = 20.0;         // extra horizontal gap beyond the no-overlap bound
  bool compensateSize = true;     // false: both rectangles a wide (control condition)
  glm::vec4 colour{1.0f, 1.0f, 1.0f, 1.0f};
  std::uint64_t seed = 0;
};

enum class Side { Left, Right };
const char* sideName(Side side);

// The front side is Random(deriveStreamSeed(seed, kRectangleSideStream)).below(2):
// 0 = left, 1 = right.
inline constexpr std::uint64_t kRectangleSideStream = 0x726563742D736964ULL; // "rect-sid"

struct RectanglePair {
  Scene scene; // two filled rectangles: scene.rectangles[0] left, [1] right
  Side frontSide = Side::Left;
  double frontWidthMm = 0.0;
  double backWidthMm = 0.0;
  double gapMm = 0.0; // horizontal gap between the rectangles' facing edges
};

// No-overlap bound: light from a point leaves the display within ±θ/2 of the screen normal
// horizontally, so a ray that passes through both rectangles' planes (d apart) shifts
// horizontally by at most d·tan(θ/2). The facing edges are therefore set
//   gap = d·tan(θ/2) + marginMm
// apart, and no ray that reaches any viewer in the field of view meets both rectangles.
// (tan is the one libm call here; it takes parameters only, never random numbers.) The gap is
// rounded up to a grid of 1e-9 mm so that a last-bit difference in tan between C libraries
// does not change the positions or the digest.
double noOverlapGapMm(double depthMm, double fieldOfViewDeg, double marginMm);

RectanglePair makeRectanglePair(const RectanglePairParams& params);

} // namespace depthcue::stimuli

#pragma once

// The focus-squares scene (experiment 2): in each of three collections (left, centre and right
// of the screen by default), three wireframe squares of different sizes at different depths,
// concentric, so a camera focused at one depth shows which squares are sharp.

#include "depthcue/stimuli/scene.hpp"

#include <array>

namespace depthcue::stimuli {

struct FocusSquaresParams {
  std::array<double, 3> depthsMm{-60.0, 0.0, 60.0};        // z of the three squares
  std::array<double, 3> sizesMm{30.0, 60.0, 90.0};         // edge of the three squares (> 0)
  std::array<double, 3> collectionXMm{-150.0, 0.0, 150.0}; // centre x of each collection
  double collectionYMm = 0.0;                              // centre y of every collection
  double lineWidthMm = 1.0;
  glm::vec4 colour{1.0f, 1.0f, 1.0f, 1.0f};
  // Edge of four filled square markers on the screen plane, one beyond each corner of the
  // layout, from which a photo's homography to the screen is found (`analyze focus-stack`);
  // 0 draws none.
  double markerSizeMm = 0.0;
};

// The markers' centres (z = 0) in the order top-left, top-right, bottom-right, bottom-left:
// each one marker edge outside the bounding box of every square (all depths), so the
// squares never touch them.
std::array<glm::dvec3, 4> focusSquaresMarkerCentresMm(const FocusSquaresParams& params);

// Nine closed polylines (collection-major, then square order), each the four corners of a
// square counter-clockwise from its lower left, and with markerSizeMm > 0 four filled
// rectangles (the markers, in the order above). Throws InputError for sizes ≤ 0 or a negative
// marker size.
Scene makeFocusSquares(const FocusSquaresParams& params);

} // namespace depthcue::stimuli

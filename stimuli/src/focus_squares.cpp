#include "depthcue/stimuli/focus_squares.hpp"

#include "depthcue/core/error.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace depthcue::stimuli {

Scene makeFocusSquares(const FocusSquaresParams& params) {
  for (std::size_t i = 0; i < params.sizesMm.size(); ++i) {
    if (!(params.sizesMm[i] > 0.0) || !std::isfinite(params.sizesMm[i])) {
      throw InputError(
          fmt::format("focus squares: size {} of square {} must be > 0", params.sizesMm[i], i + 1));
    }
    if (!std::isfinite(params.depthsMm[i]) || !std::isfinite(params.collectionXMm[i])) {
      throw InputError(fmt::format("focus squares: square {} has a non-finite value", i + 1));
    }
  }
  if (!(params.markerSizeMm >= 0.0) || !std::isfinite(params.markerSizeMm)) {
    throw InputError(
        fmt::format("focus squares: marker size {} mm must be >= 0", params.markerSizeMm));
  }
  if (!(params.lineWidthMm > 0.0) || !std::isfinite(params.lineWidthMm)) {
    throw InputError(
        fmt::format("focus squares: line width {} mm must be > 0", params.lineWidthMm));
  }
  Scene scene;
  scene.kind = "focus-squares";
  for (const double cx : params.collectionXMm) {
    for (std::size_t s = 0; s < 3; ++s) {
      const double h = 0.5 * params.sizesMm[s];
      const double cy = params.collectionYMm;
      const double z = params.depthsMm[s];
      Polyline square;
      square.pointsMm = {
          {cx - h, cy - h, z}, {cx + h, cy - h, z}, {cx + h, cy + h, z}, {cx - h, cy + h, z}};
      square.closed = true;
      square.colour = params.colour;
      square.widthMm = params.lineWidthMm;
      scene.polylines.push_back(std::move(square));
    }
  }
  if (params.markerSizeMm > 0.0) {
    for (const glm::dvec3& centre : focusSquaresMarkerCentresMm(params)) {
      Rectangle marker;
      marker.centreMm = centre;
      marker.widthMm = params.markerSizeMm;
      marker.heightMm = params.markerSizeMm;
      marker.colour = params.colour;
      marker.filled = true;
      scene.rectangles.push_back(marker);
    }
  }
  return scene;
}

std::array<glm::dvec3, 4> focusSquaresMarkerCentresMm(const FocusSquaresParams& params) {
  const double largestHalf = 0.5 * *std::max_element(params.sizesMm.begin(), params.sizesMm.end());
  const auto [left, right] =
      std::minmax_element(params.collectionXMm.begin(), params.collectionXMm.end());
  const double offset = 1.5 * params.markerSizeMm;
  const double x0 = *left - largestHalf - offset;
  const double x1 = *right + largestHalf + offset;
  const double y0 = params.collectionYMm - largestHalf - offset;
  const double y1 = params.collectionYMm + largestHalf + offset;
  return {glm::dvec3(x0, y1, 0.0), glm::dvec3(x1, y1, 0.0), glm::dvec3(x1, y0, 0.0),
          glm::dvec3(x0, y0, 0.0)};
}

} // namespace depthcue::stimuli

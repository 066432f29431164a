#include "depthcue/stimuli/focus_squares.hpp"

#include "depthcue/core/error.hpp"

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
  return scene;
}

} // namespace depthcue::stimuli

#include "depthcue/stimuli/rectangle_pair.hpp"

#include "depthcue/core/error.hpp"
#include "depthcue/core/random.hpp"

#include <cmath>
#include <fmt/format.h>
#include <numbers>

namespace depthcue::stimuli {

const char* sideName(Side side) {
  return side == Side::Left ? "left" : "right";
}

double noOverlapGapMm(double depthMm, double fieldOfViewDeg, double marginMm) {
  const double halfAngle = 0.5 * fieldOfViewDeg * std::numbers::pi / 180.0;
  // std::tan may differ in its last bit between C libraries; the gap feeds the rectangles'
  // positions and so the digest. Rounding it up to a grid of 1e-9 mm (far below anything a
  // display resolves, and up, so the gap keeps its guarantee) makes it the same everywhere except
  // for the vanishing chance that tan lands within an ulp of a grid point.
  constexpr double kGridPerMm = 1e9;
  return std::ceil((depthMm * std::tan(halfAngle) + marginMm) * kGridPerMm) / kGridPerMm;
}

RectanglePair makeRectanglePair(const RectanglePairParams& params) {
  const auto fail = [](const std::string& what) {
    throw InputError(fmt::format("rectangle pair: {}", what));
  };
  if (!(params.baseSizeMm > 0.0) || !std::isfinite(params.baseSizeMm)) {
    fail(fmt::format("base size {} mm must be > 0", params.baseSizeMm));
  }
  if (!(params.aspect > 0.0) || !std::isfinite(params.aspect)) {
    fail(fmt::format("aspect {} must be > 0", params.aspect));
  }
  if (!(params.viewingDistanceMm > 0.0) || !std::isfinite(params.viewingDistanceMm)) {
    fail(fmt::format("viewing distance {} mm must be > 0", params.viewingDistanceMm));
  }
  if (!(params.depthMm >= 0.0) || !std::isfinite(params.depthMm)) {
    fail(fmt::format("depth {} mm must be ≥ 0", params.depthMm));
  }
  if (!(params.fieldOfViewDeg > 0.0 && params.fieldOfViewDeg < 180.0)) {
    fail(fmt::format("field of view {} deg must be in (0, 180)", params.fieldOfViewDeg));
  }
  if (!(params.marginMm >= 0.0) || !std::isfinite(params.marginMm)) {
    fail(fmt::format("margin {} mm must be ≥ 0", params.marginMm));
  }

  RectanglePair pair;
  Random rng(deriveStreamSeed(params.seed, kRectangleSideStream));
  pair.frontSide = rng.below(2) == 0 ? Side::Left : Side::Right;
  const double a = params.baseSizeMm;
  pair.frontWidthMm = a;
  // Equal angle from distance N and N + d: b / (N + d) = a / N, i.e. b = a + a·d/N.
  pair.backWidthMm = params.compensateSize ? a + a * params.depthMm / params.viewingDistanceMm : a;
  pair.gapMm = noOverlapGapMm(params.depthMm, params.fieldOfViewDeg, params.marginMm);

  Rectangle front;
  front.widthMm = pair.frontWidthMm;
  front.heightMm = pair.frontWidthMm * params.aspect;
  front.colour = params.colour;
  Rectangle back = front;
  back.widthMm = pair.backWidthMm;
  back.heightMm = pair.backWidthMm * params.aspect;
  front.centreMm.z = params.frontZMm;
  back.centreMm.z = params.frontZMm - params.depthMm;

  // Facing edges at ±gap/2 around x = 0.
  Rectangle& left = pair.frontSide == Side::Left ? front : back;
  Rectangle& right = pair.frontSide == Side::Left ? back : front;
  left.centreMm.x = -0.5 * pair.gapMm - 0.5 * left.widthMm;
  right.centreMm.x = 0.5 * pair.gapMm + 0.5 * right.widthMm;

  pair.scene.kind = "rectangles";
  pair.scene.rectangles = {left, right};
  return pair;
}

} // namespace depthcue::stimuli

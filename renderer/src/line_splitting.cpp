#include "depthcue/renderer/line_splitting.hpp"

#include "depthcue/core/error.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <limits>

namespace depthcue::renderer {

namespace {

// Halving a piece 48 times leaves 2^-48 of the segment; a bound still unmet there is below
// what double precision can resolve.
constexpr int kMaxDepth = 48;

double piecesError(std::span<const LightFieldProjectionParams> projectors, const glm::dvec3& a,
                   const glm::dvec3& b) {
  double worst = 0.0;
  for (const LightFieldProjectionParams& p : projectors) {
    worst = std::max(worst, projectedChordErrorMm(p, a, b));
  }
  return worst;
}

void split(std::span<const LightFieldProjectionParams> projectors, const glm::dvec3& a,
           const glm::dvec3& b, double maxErrorMm, int depth, std::vector<glm::dvec3>& out) {
  const double error = piecesError(projectors, a, b);
  if (!(error > maxErrorMm)) {
    out.push_back(b);
    return;
  }
  if (depth >= kMaxDepth || std::isnan(error)) {
    throw DomainError(fmt::format("line splitting: cannot meet a screen error bound of {} mm "
                                  "(numerical precision)",
                                  maxErrorMm));
  }
  const glm::dvec3 middle = 0.5 * (a + b);
  split(projectors, a, middle, maxErrorMm, depth + 1, out);
  split(projectors, middle, b, maxErrorMm, depth + 1, out);
}

} // namespace

double projectedChordErrorMm(const LightFieldProjectionParams& projector, const glm::dvec3& a,
                             const glm::dvec3& b) {
  const glm::dvec2 pa = projectLightField(projector, a).screenMm;
  const glm::dvec2 pb = projectLightField(projector, b).screenMm;
  const glm::dvec2 chord = pb - pa;
  const double chordLength = glm::length(chord);
  // Each screen coordinate is a monotone function of the segment parameter, so equal end
  // projections mean the whole piece projects to one point.
  if (chordLength == 0.0) {
    return 0.0;
  }
  const auto distance = [&](double t) {
    const glm::dvec2 p = projectLightField(projector, a + t * (b - a)).screenMm - pa;
    return std::abs(chord.x * p.y - chord.y * p.x) / chordLength;
  };
  // Golden-section search for the maximum of the unimodal distance on [0, 1].
  const double invPhi = (std::sqrt(5.0) - 1.0) / 2.0;
  double lo = 0.0;
  double hi = 1.0;
  double x1 = hi - invPhi * (hi - lo);
  double x2 = lo + invPhi * (hi - lo);
  double f1 = distance(x1);
  double f2 = distance(x2);
  for (int i = 0; i < 60; ++i) {
    if (f1 < f2) {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + invPhi * (hi - lo);
      f2 = distance(x2);
    } else {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - invPhi * (hi - lo);
      f1 = distance(x1);
    }
  }
  return std::max(f1, f2);
}

std::vector<glm::dvec3>
splitSegmentForLightField(std::span<const LightFieldProjectionParams> projectors,
                          const glm::dvec3& a, const glm::dvec3& b, double maxErrorMm) {
  if (!(maxErrorMm > 0.0)) {
    throw DomainError(
        fmt::format("line splitting: the screen error bound must be > 0 mm, got {}", maxErrorMm));
  }
  for (std::size_t i = 0; i < projectors.size(); ++i) {
    // Projectability is an interval in z, so checking both ends covers the whole segment.
    if (!isProjectable(projectors[i], a) || !isProjectable(projectors[i], b)) {
      throw DomainError(fmt::format(
          "line splitting: segment ({}, {}, {})–({}, {}, {}) mm leaves the projectable depth "
          "range ({}, {}) mm of projector {}",
          a.x, a.y, a.z, b.x, b.y, b.z, projectors[i].emitterMm.z, projectors[i].viewerYZMm.y, i));
    }
  }
  std::vector<glm::dvec3> out{a};
  split(projectors, a, b, maxErrorMm, 0, out);
  return out;
}

double screenErrorMmFromPixels(std::span<const LightFieldProjectionParams> projectors,
                               double pixels) {
  double smallest = std::numeric_limits<double>::infinity();
  for (const LightFieldProjectionParams& p : projectors) {
    const glm::dvec2 size = projectorPixelSizeMm(p);
    smallest = std::min({smallest, size.x, size.y});
  }
  return pixels * smallest;
}

} // namespace depthcue::renderer

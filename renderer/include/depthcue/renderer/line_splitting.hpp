#pragma once

// Splitting straight 3D segments so their light field projection is followed.
//
// The light field projection is non-linear (x from the emitter, y from the design viewer), so
// a straight scene line projects to a curve on the screen (a conic arc) while the GPU draws a
// straight screen line between projected vertices. splitSegmentForLightField() inserts
// vertices until, for every projector given, the true projected curve of each piece lies
// within `maxErrorMm` of the straight screen chord between that piece's projected ends.
//
// Method: adaptive bisection in the segment parameter. For one piece and one projector, the
// largest distance of the curve from the chord's line is found by golden-section search (the
// curve is a conic arc without inflection, so that distance is unimodal along the piece); a
// piece whose largest error over all projectors exceeds the bound is halved. The error is
// measured to the chord's infinite line, which bounds the distance to the chord itself.

#include "depthcue/renderer/light_field_projection.hpp"

#include <glm/vec3.hpp>
#include <span>
#include <vector>

namespace depthcue::renderer {

// The polyline (first vertex `a`, last `b`, in order) that follows the projection of segment
// a–b within `maxErrorMm` on the screen for every projector in `projectors`.
// Throws DomainError when `maxErrorMm` is not positive or a point of the segment is not
// projectable for some projector (it crosses an emitter plane or the design viewer plane).
std::vector<glm::dvec3>
splitSegmentForLightField(std::span<const LightFieldProjectionParams> projectors,
                          const glm::dvec3& a, const glm::dvec3& b, double maxErrorMm);

// Largest distance (mm) of the true projected curve of a–b from the straight screen line
// through the projections of a and b, for one projector.
double projectedChordErrorMm(const LightFieldProjectionParams& projector, const glm::dvec3& a,
                             const glm::dvec3& b);

// A screen error bound in mm for a bound in projector pixels: `pixels` times the smallest
// pixel dimension of any of the projectors.
double screenErrorMmFromPixels(std::span<const LightFieldProjectionParams> projectors,
                               double pixels);

} // namespace depthcue::renderer

#pragma once

#include <glm/vec3.hpp>

namespace depthcue::stimuli {

// Closest points of segments [p0, p1] and [q0, q1]: the minimum over s, t ∈ [0, 1] of
// |p(s) − q(t)|, handling parallel and zero-length segments (Ericson, Real-Time Collision
// Detection §5.1.9: clamp the unconstrained minimum to the square, re-project the other
// parameter, clamp again).
struct SegmentClosest {
  double distance = 0.0;
  double s = 0.0; // parameter on the first segment
  double t = 0.0; // parameter on the second segment
};
SegmentClosest closestSegmentSegment(const glm::dvec3& p0, const glm::dvec3& p1,
                                     const glm::dvec3& q0, const glm::dvec3& q1);
double segmentDistance(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& q0,
                       const glm::dvec3& q1);
double pointSegmentDistance(const glm::dvec3& point, const glm::dvec3& a, const glm::dvec3& b);

} // namespace depthcue::stimuli

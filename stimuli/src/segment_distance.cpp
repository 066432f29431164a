#include "depthcue/stimuli/segment_distance.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

namespace depthcue::stimuli {

namespace {

double clamp01(double v) {
  return std::clamp(v, 0.0, 1.0);
}

} // namespace

SegmentClosest closestSegmentSegment(const glm::dvec3& p0, const glm::dvec3& p1,
                                     const glm::dvec3& q0, const glm::dvec3& q1) {
  const glm::dvec3 d1 = p1 - p0;
  const glm::dvec3 d2 = q1 - q0;
  const glm::dvec3 r = p0 - q0;
  const double a = glm::dot(d1, d1);
  const double e = glm::dot(d2, d2);
  const double f = glm::dot(d2, r);
  double s = 0.0;
  double t = 0.0;
  if (a == 0.0 && e == 0.0) {
    // Both segments are points.
  } else if (a == 0.0) {
    t = clamp01(f / e); // the first is a point: project it onto the second
  } else {
    const double c = glm::dot(d1, r);
    if (e == 0.0) {
      s = clamp01(-c / a); // the second is a point
    } else {
      const double b = glm::dot(d1, d2);
      // s of the lines' closest points, (b f - c e) / (a e - b^2), through the Lagrange
      // identities a e - b^2 = |d1 x d2|^2 and b f - c e = (d1 x d2) . (d2 x r): the cross
      // products lose only ~eps/angle relative for near-parallel segments, where the dot
      // form cancels to nothing (~eps/angle^2).
      const glm::dvec3 normal = glm::cross(d1, d2);
      const double denom = glm::dot(normal, normal); // 0 when parallel
      // Parallel: any s gives a closest pair after re-projection; take s = 0.
      s = denom > 0.0 ? clamp01(glm::dot(normal, glm::cross(d2, r)) / denom) : 0.0;
      t = (b * s + f) / e;
      // t outside [0, 1]: clamp it and recompute s for the clamped t.
      if (t < 0.0) {
        t = 0.0;
        s = clamp01(-c / a);
      } else if (t > 1.0) {
        t = 1.0;
        s = clamp01((b - c) / a);
      }
    }
  }
  const glm::dvec3 closest1 = p0 + d1 * s;
  const glm::dvec3 closest2 = q0 + d2 * t;
  return {glm::length(closest1 - closest2), s, t};
}

double segmentDistance(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& q0,
                       const glm::dvec3& q1) {
  // The minimum lies between the lines' closest points or at an endpoint of one segment
  // against the other; taking all five keeps the answer exact where near-parallel directions
  // leave the interior solution a little off.
  return std::min({closestSegmentSegment(p0, p1, q0, q1).distance, pointSegmentDistance(p0, q0, q1),
                   pointSegmentDistance(p1, q0, q1), pointSegmentDistance(q0, p0, p1),
                   pointSegmentDistance(q1, p0, p1)});
}

double pointSegmentDistance(const glm::dvec3& point, const glm::dvec3& a, const glm::dvec3& b) {
  return closestSegmentSegment(point, point, a, b).distance;
}

} // namespace depthcue::stimuli

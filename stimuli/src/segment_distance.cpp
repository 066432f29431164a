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
      const double denom = a * e - b * b; // ≥ 0; 0 when parallel
      // Parallel: any s gives a closest pair after re-projection; take s = 0.
      s = denom > 0.0 ? clamp01((b * f - c * e) / denom) : 0.0;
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
  return closestSegmentSegment(p0, p1, q0, q1).distance;
}

double pointSegmentDistance(const glm::dvec3& point, const glm::dvec3& a, const glm::dvec3& b) {
  return closestSegmentSegment(point, point, a, b).distance;
}

} // namespace depthcue::stimuli

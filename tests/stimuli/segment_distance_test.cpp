#include "depthcue/core/random.hpp"
#include "depthcue/stimuli/segment_distance.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <glm/geometric.hpp>

using namespace depthcue::stimuli;
using glm::dvec3;

namespace {

// Minimum over an (n+1)² grid of parameter pairs: an upper bound on the true distance that
// approaches it as n grows.
double bruteForce(dvec3 p0, dvec3 p1, dvec3 q0, dvec3 q1, int n) {
  double best = 1e300;
  for (int i = 0; i <= n; ++i) {
    const dvec3 p = p0 + (p1 - p0) * (static_cast<double>(i) / n);
    for (int j = 0; j <= n; ++j) {
      const dvec3 q = q0 + (q1 - q0) * (static_cast<double>(j) / n);
      best = std::min(best, glm::length(p - q));
    }
  }
  return best;
}

// The exact distance by another method, in long double: the distance from the point p(s) to
// segment q is convex in s, so a ternary search over s in [0, 1] finds its minimum; each
// point-segment distance is a clamped projection, which does not cancel.
long double referenceDistance(dvec3 p0, dvec3 p1, dvec3 q0, dvec3 q1) {
  using L = long double;
  const L d1[3] = {L(p1.x) - p0.x, L(p1.y) - p0.y, L(p1.z) - p0.z};
  const L d2[3] = {L(q1.x) - q0.x, L(q1.y) - q0.y, L(q1.z) - q0.z};
  const L e = d2[0] * d2[0] + d2[1] * d2[1] + d2[2] * d2[2];
  auto at = [&](L s) {
    const L p[3] = {p0.x + s * d1[0], p0.y + s * d1[1], p0.z + s * d1[2]};
    const L w[3] = {p[0] - q0.x, p[1] - q0.y, p[2] - q0.z};
    const L t = std::clamp((w[0] * d2[0] + w[1] * d2[1] + w[2] * d2[2]) / e, L(0), L(1));
    const L r[3] = {w[0] - t * d2[0], w[1] - t * d2[1], w[2] - t * d2[2]};
    return std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
  };
  L low = 0, high = 1;
  for (int i = 0; i < 300; ++i) {
    const L a = low + (high - low) / 3;
    const L b = high - (high - low) / 3;
    if (at(a) < at(b)) {
      high = b;
    } else {
      low = a;
    }
  }
  return std::min({at(low), at(0), at(1)});
}

} // namespace

TEST_CASE("near-parallel segments get the exact distance, not one a little above it") {
  // Directions 1e-8 .. 1e-7 rad apart, where a e - b^2 cancels to rounding noise.
  int checked = 0;
  for (double angle : {1e-8, 2e-8, 5e-8, 1e-7, 3e-7}) {
    for (double offset : {1e-3, 0.02, 0.3}) {
      for (double shift : {-0.6, -0.25, 0.0, 0.4, 0.9}) {
        const dvec3 p0(0.1, 0.2, 0.3);
        const dvec3 p1 = p0 + dvec3(1.0, 0.0, 0.0);
        const dvec3 q0 = p0 + dvec3(shift, offset, 0.5 * offset);
        const dvec3 q1 = q0 + dvec3(std::cos(angle), std::sin(angle), 0.3 * std::sin(angle));
        const long double reference = referenceDistance(p0, p1, q0, q1);
        INFO("angle " << angle << " offset " << offset << " shift " << shift);
        CHECK(std::abs(static_cast<long double>(segmentDistance(p0, p1, q0, q1)) - reference) <
              1e-15L);
        CHECK(std::abs(static_cast<long double>(segmentDistance(q0, q1, p0, p1)) - reference) <
              1e-15L);
        ++checked;
      }
    }
  }
  CHECK(checked == 75);
}

TEST_CASE("segment distance agrees with brute-force sampling for random segments") {
  depthcue::Random rng(99);
  const int n = 400;
  for (int trial = 0; trial < 150; ++trial) {
    const auto point = [&rng] {
      const double x = rng.uniform();
      const double y = rng.uniform();
      const double z = rng.uniform();
      return dvec3(x, y, z);
    };
    const dvec3 p0 = point(), p1 = point(), q0 = point(), q1 = point();
    const double exact = segmentDistance(p0, p1, q0, q1);
    const double sampled = bruteForce(p0, p1, q0, q1, n);
    // The sampled minimum is never below the true one, and within half a step of each
    // segment of it.
    const double slack = 0.5 * (glm::length(p1 - p0) + glm::length(q1 - q0)) / n;
    REQUIRE(exact <= sampled + 1e-12);
    REQUIRE(sampled - exact <= slack + 1e-12);
    // The reported parameters realise the distance.
    const SegmentClosest c = closestSegmentSegment(p0, p1, q0, q1);
    const dvec3 a = p0 + (p1 - p0) * c.s;
    const dvec3 b = q0 + (q1 - q0) * c.t;
    REQUIRE(glm::length(a - b) == Approx(exact).margin(1e-15));
  }
}

TEST_CASE("parallel segments: offset, overlapping and disjoint along the line") {
  // Overlapping parallel lines 0.3 apart.
  CHECK(segmentDistance({0, 0, 0}, {1, 0, 0}, {0.5, 0.3, 0}, {2, 0.3, 0}) ==
        Approx(0.3).margin(1e-15));
  // Antiparallel and overlapping.
  CHECK(segmentDistance({0, 0, 0}, {1, 0, 0}, {0.8, 0, 0.4}, {-0.5, 0, 0.4}) ==
        Approx(0.4).margin(1e-15));
  // Collinear with a gap of 0.25.
  CHECK(segmentDistance({0, 0, 0}, {1, 0, 0}, {1.25, 0, 0}, {3, 0, 0}) ==
        Approx(0.25).margin(1e-15));
  // Parallel, shifted past the end: distance between the near endpoints, √(0.5² + 0.3²).
  CHECK(segmentDistance({0, 0, 0}, {1, 0, 0}, {1.5, 0.3, 0}, {2.5, 0.3, 0}) ==
        Approx(std::sqrt(0.25 + 0.09)).margin(1e-15));
  CHECK(segmentDistance({0, 0, 0}, {1, 0, 0}, {-2.5, 0.3, 0}, {-1.5, 0.3, 0}) ==
        Approx(std::sqrt(2.25 + 0.09)).margin(1e-15));
  // The same segment twice.
  CHECK(segmentDistance({0, 0, 0}, {1, 1, 1}, {0, 0, 0}, {1, 1, 1}) == 0.0);
}

TEST_CASE("zero-length segments are points") {
  // Point to point.
  CHECK(segmentDistance({1, 2, 3}, {1, 2, 3}, {4, 6, 3}, {4, 6, 3}) == 5.0);
  // Point to segment: perpendicular foot inside, and beyond either end.
  CHECK(segmentDistance({0.5, 2, 0}, {0.5, 2, 0}, {0, 0, 0}, {1, 0, 0}) == 2.0);
  CHECK(segmentDistance({0, 0, 0}, {1, 0, 0}, {0.5, 0, 3}, {0.5, 0, 3}) == 3.0);
  CHECK(pointSegmentDistance({-3, 4, 0}, {0, 0, 0}, {1, 0, 0}) == 5.0);
  CHECK(pointSegmentDistance({4, 4, 0}, {0, 0, 0}, {1, 0, 0}) == 5.0);
}

TEST_CASE("crossing and skew segments") {
  CHECK(segmentDistance({-1, 0, 0}, {1, 0, 0}, {0, -1, 0}, {0, 1, 0}) == 0.0);
  // Skew lines along x and y, 0.7 apart in z.
  CHECK(segmentDistance({-1, 0, 0}, {1, 0, 0}, {0, -1, 0.7}, {0, 1, 0.7}) ==
        Approx(0.7).margin(1e-15));
  // Skew, but the closest points of the infinite lines lie outside the segments.
  CHECK(segmentDistance({0, 0, 0}, {1, 0, 0}, {2, 1, 1}, {2, 3, 1}) ==
        Approx(std::sqrt(1.0 + 1.0 + 1.0)).margin(1e-15));
}

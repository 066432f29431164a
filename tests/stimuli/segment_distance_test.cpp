#include "depthcue/core/random.hpp"
#include "depthcue/stimuli/segment_distance.hpp"

#include <catch2/catch.hpp>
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

} // namespace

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

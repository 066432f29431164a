#include "depthcue/core/error.hpp"
#include "depthcue/core/random.hpp"
#include "depthcue/stimuli/digest.hpp"
#include "depthcue/stimuli/rectangle_pair.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

using namespace depthcue::stimuli;

namespace {

RectanglePairParams study(double depthMm, std::uint64_t seed) {
  RectanglePairParams p;
  p.baseSizeMm = 50.0;
  p.viewingDistanceMm = 536.0;
  p.depthMm = depthMm;
  p.seed = seed;
  return p;
}

const Rectangle& frontOf(const RectanglePair& pair) {
  return pair.scene.rectangles[pair.frontSide == Side::Left ? 0 : 1];
}
const Rectangle& backOf(const RectanglePair& pair) {
  return pair.scene.rectangles[pair.frontSide == Side::Left ? 1 : 0];
}

// Horizontal extent [lo, hi] of a rectangle projected from viewer v onto the plane z = 0.
std::pair<double, double> projectX(const Rectangle& r, const glm::dvec3& v) {
  const double k = v.z / (v.z - r.centreMm.z);
  const double lo = v.x + (r.centreMm.x - 0.5 * r.widthMm - v.x) * k;
  const double hi = v.x + (r.centreMm.x + 0.5 * r.widthMm - v.x) * k;
  return {lo, hi};
}

// Whether the horizontal direction from point (x, z) to the viewer is within ±θ/2.
bool emitsToward(double x, double z, const glm::dvec3& v, double fovDeg) {
  return std::fabs(std::atan2(v.x - x, v.z - z)) <= 0.5 * fovDeg * std::numbers::pi / 180.0;
}

} // namespace

TEST_CASE("the back rectangle is enlarged to b = a + a·d/N and subtends the same angle") {
  for (const double d : {0.0, 15.0, 50.0, 120.0}) {
    const RectanglePair pair = makeRectanglePair(study(d, 1));
    const double a = 50.0, n = 536.0;
    CHECK(pair.frontWidthMm == a);
    CHECK(pair.backWidthMm == Approx(a * (n + d) / n).epsilon(1e-15));
    const Rectangle& front = frontOf(pair);
    const Rectangle& back = backOf(pair);
    CHECK(front.centreMm.z == 0.0);
    CHECK(back.centreMm.z == -d);
    // Half-angles seen from the viewer at distance N in front of each rectangle's centre.
    const double alpha = std::atan(front.widthMm / (2.0 * (n - front.centreMm.z)));
    const double beta = std::atan(back.widthMm / (2.0 * (n - back.centreMm.z)));
    CHECK(std::fabs(alpha - beta) <= 1e-9);
    const double alphaH = std::atan(front.heightMm / (2.0 * n));
    const double betaH = std::atan(back.heightMm / (2.0 * (n + d)));
    CHECK(std::fabs(alphaH - betaH) <= 1e-9);
  }
}

TEST_CASE("without compensation both rectangles keep the base size") {
  RectanglePairParams p = study(40.0, 2);
  p.compensateSize = false;
  p.aspect = 0.5;
  const RectanglePair pair = makeRectanglePair(p);
  CHECK(pair.backWidthMm == 50.0);
  CHECK(backOf(pair).widthMm == 50.0);
  CHECK(backOf(pair).heightMm == 25.0);
  CHECK(frontOf(pair).heightMm == 25.0);
}

TEST_CASE("the rectangles never overlap from any viewer position in the field of view") {
  depthcue::Random rng(2024);
  for (const double d : {5.0, 30.0, 150.0}) {
    for (std::uint64_t seed = 0; seed < 2; ++seed) {
      RectanglePairParams p = study(d, seed);
      p.marginMm = 0.0; // the bound alone must suffice
      const RectanglePair pair = makeRectanglePair(p);
      const Rectangle& left = pair.scene.rectangles[0];
      const Rectangle& right = pair.scene.rectangles[1];
      CHECK(right.centreMm.x - 0.5 * right.widthMm - (left.centreMm.x + 0.5 * left.widthMm) ==
            Approx(d * std::tan(25.0 * std::numbers::pi / 180.0)).margin(1e-9));
      int tested = 0;
      for (int i = 0; i < 20000; ++i) {
        const glm::dvec3 v(rng.uniform(-3000, 3000), rng.uniform(-500, 500),
                           rng.uniform(1.0, 3000.0));
        // A viewer sees the facing edges only where the display sends their light.
        const double leftEdge = left.centreMm.x + 0.5 * left.widthMm;
        const double rightEdge = right.centreMm.x - 0.5 * right.widthMm;
        if (!emitsToward(leftEdge, left.centreMm.z, v, 50.0) ||
            !emitsToward(rightEdge, right.centreMm.z, v, 50.0)) {
          continue;
        }
        ++tested;
        const auto l = projectX(left, v);
        const auto r = projectX(right, v);
        REQUIRE(l.second <= r.first + 1e-9);
      }
      CHECK(tested > 2000);
    }
  }
}

TEST_CASE("a gap narrower than the bound does overlap for some viewer") {
  // The test above can fail: shrink the gap below d·tan(θ/2) and a viewer at the edge of the
  // field of view sees the back rectangle slide under the front one.
  const double d = 100.0;
  const double gap = 0.9 * d * std::tan(25.0 * std::numbers::pi / 180.0);
  Rectangle front{{0.5 * gap + 25.0, 0.0, 0.0}, 50.0, 50.0, {1, 1, 1, 1}, true};
  Rectangle back{{-0.5 * gap - 25.0, 0.0, -d}, 50.0, 50.0, {1, 1, 1, 1}, true};
  const glm::dvec3 v(2000.0 * std::tan(24.9 * std::numbers::pi / 180.0), 0.0, 2000.0);
  REQUIRE(emitsToward(back.centreMm.x + 25.0, -d, v, 50.0));
  const auto b = projectX(back, v);
  const auto f = projectX(front, v);
  CHECK(b.second > f.first);
}

TEST_CASE("the front side comes from the trial seed") {
  int left = 0;
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    const RectanglePair pair = makeRectanglePair(study(20.0, seed));
    depthcue::Random rng(depthcue::deriveStreamSeed(seed, kRectangleSideStream));
    const Side expected = rng.below(2) == 0 ? Side::Left : Side::Right;
    REQUIRE(pair.frontSide == expected);
    REQUIRE(frontOf(pair).centreMm.z > backOf(pair).centreMm.z);
    REQUIRE(pair.scene.rectangles[0].centreMm.x < 0.0);
    REQUIRE(pair.scene.rectangles[1].centreMm.x > 0.0);
    left += expected == Side::Left ? 1 : 0;
  }
  CHECK(left > 70);
  CHECK(left < 130);
  // Golden digest; it changed (from 809b971dcce89bb3) when the gap was put on the 1e-9 mm
  // grid so that it no longer depends on the last bit of libm's tan.
  CHECK(digestHex(sceneDigest(makeRectanglePair(study(30.0, 3)).scene)) == "07b5f14266f09fea");
}

TEST_CASE("impossible rectangle parameters are rejected") {
  RectanglePairParams p = study(10.0, 1);
  p.baseSizeMm = -5.0;
  CHECK_THROWS_WITH(makeRectanglePair(p), "rectangle pair: base size -5 mm must be > 0");
  p = study(-10.0, 1);
  CHECK_THROWS_WITH(makeRectanglePair(p), "rectangle pair: depth -10 mm must be ≥ 0");
  p = study(10.0, 1);
  p.viewingDistanceMm = 0.0;
  CHECK_THROWS_WITH(makeRectanglePair(p), "rectangle pair: viewing distance 0 mm must be > 0");
  p = study(10.0, 1);
  p.fieldOfViewDeg = 180.0;
  CHECK_THROWS_AS(makeRectanglePair(p), depthcue::InputError);
}

TEST_CASE("the no-overlap gap lies on a 1e-9 mm grid, at most one step above the bound") {
  // 30 mm deep with a 60 degree field of view: 30 tan(30 deg) = 10 sqrt 3 = 17.32050807568877...
  CHECK(noOverlapGapMm(30.0, 60.0, 0.0) == 17.320508076);
  // 100 tan(45 deg) = 100 exactly, on the grid (up to tan's rounding of 1 - 1 ulp or so).
  const double right = noOverlapGapMm(100.0, 90.0, 2.0);
  CHECK(std::abs(right - 102.0) <= 1e-9);
  for (double depth : {0.5, 3.0, 17.0, 250.0}) {
    for (double fov : {10.0, 33.3, 75.0, 120.0}) {
      const double exact = depth * std::tan(0.5 * fov * std::numbers::pi / 180.0) + 1.5;
      const double gap = noOverlapGapMm(depth, fov, 1.5);
      const double steps = gap * 1e9;
      CHECK(std::abs(steps - std::round(steps)) < 1e-3);
      CHECK(gap >= exact - 1e-12);
      CHECK(gap - exact <= 1e-9 + 1e-12);
    }
  }
}

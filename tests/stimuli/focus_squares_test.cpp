#include "depthcue/stimuli/digest.hpp"
#include "depthcue/stimuli/focus_squares.hpp"

#include <catch2/catch.hpp>

using namespace depthcue::stimuli;

TEST_CASE("focus squares are three concentric squares at three depths in three collections") {
  const Scene scene = makeFocusSquares(FocusSquaresParams{});
  REQUIRE(scene.polylines.size() == 9);
  const double xs[3] = {-150, 0, 150};
  const double sizes[3] = {30, 60, 90};
  const double depths[3] = {-60, 0, 60};
  for (int c = 0; c < 3; ++c) {
    for (int s = 0; s < 3; ++s) {
      const Polyline& p = scene.polylines[static_cast<std::size_t>(3 * c + s)];
      REQUIRE(p.closed);
      REQUIRE(p.pointsMm.size() == 4);
      const double h = sizes[s] / 2;
      CHECK(p.pointsMm[0] == glm::dvec3(xs[c] - h, -h, depths[s]));
      CHECK(p.pointsMm[1] == glm::dvec3(xs[c] + h, -h, depths[s]));
      CHECK(p.pointsMm[2] == glm::dvec3(xs[c] + h, h, depths[s]));
      CHECK(p.pointsMm[3] == glm::dvec3(xs[c] - h, h, depths[s]));
    }
  }
  CHECK(digestHex(sceneDigest(scene)) == "7eb963efc3e14d88");
}

TEST_CASE("focus squares reject a non-positive size") {
  FocusSquaresParams p;
  p.sizesMm[1] = -4.0;
  CHECK_THROWS_WITH(makeFocusSquares(p), "focus squares: size -4 of square 2 must be > 0");
}

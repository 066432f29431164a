#include "depthcue/protocols/display_description.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

using namespace depthcue;

namespace {

const protocols::LightFieldDisplay& holovizio() {
  static const protocols::DisplayDescription description =
      protocols::loadDisplay(DEPTHCUE_SOURCE_DIR "/protocols/displays/holovizio-96.xml");
  return *description.lightField();
}

// Emitter x positions (mm) and the common row depth d (mm, positive) of a straight row.
struct Row {
  std::vector<double> xMm;
  double depthMm = 0.0;
};

Row rowOf(const protocols::LightFieldDisplay& display) {
  Row row;
  row.depthMm = -display.projectors.front().emitterMm.z;
  for (const protocols::LightFieldProjector& p : display.projectors) {
    REQUIRE(-p.emitterMm.z == row.depthMm); // the derivation is for one straight row
    row.xMm.push_back(p.emitterMm.x);
  }
  return row;
}

// The smallest angle between a projector ray's exit direction at screen point S_x,
// α_p = atan((S_x − E_x)/d), and the direction β from S_x to an eye.
double nearestExitAngleGapRad(const Row& row, double screenXMm, double towardsEyeRad) {
  double nearest = std::numeric_limits<double>::infinity();
  for (double ex : row.xMm) {
    nearest =
        std::min(nearest, std::abs(std::atan((screenXMm - ex) / row.depthMm) - towardsEyeRad));
  }
  return nearest;
}

struct Sweep {
  double worstGapRad = 0.0; // largest nearest-gap over the pairs tested
  int pairs = 0;            // (screen point, eye) pairs with the eye inside ±θ/2
  int fullyInView = 0;      // eyes that see the whole screen within ±θ/2
};

// Screen points every 2.5 mm across the whole width, eyes every 5 mm at z = 1000 mm from
// x = −(L/2 + 1000 tan(θ/2)) to +(L/2 + 1000 tan(θ/2)), the widest eyes that see some part of
// the screen within the field of view; each pair counts where the eye is inside ±θ/2 of S.
Sweep sweep(const Row& row, double screenWidthMm, double halfFovRad) {
  const double eyeZMm = 1000.0;
  const double eyeReachMm = screenWidthMm / 2.0 + eyeZMm * std::tan(halfFovRad);
  Sweep s;
  for (double eyeXMm = -eyeReachMm; eyeXMm <= eyeReachMm; eyeXMm += 5.0) {
    int inView = 0;
    int points = 0;
    for (double sx = -screenWidthMm / 2.0; sx <= screenWidthMm / 2.0 + 1e-9; sx += 2.5) {
      ++points;
      const double beta = std::atan((eyeXMm - sx) / eyeZMm);
      if (std::abs(beta) > halfFovRad) {
        continue;
      }
      ++inView;
      ++s.pairs;
      s.worstGapRad = std::max(s.worstGapRad, nearestExitAngleGapRad(row, sx, beta));
    }
    s.fullyInView += inView == points ? 1 : 0;
  }
  return s;
}

} // namespace

TEST_CASE("from every screen point some projector heads within half the spread of any eye in "
          "the field of view") {
  const auto& display = holovizio();
  const Row row = rowOf(display);
  const double halfFovRad = display.fieldOfViewRad / 2.0;
  const Sweep s = sweep(row, display.screenWidthMm, halfFovRad);
  INFO("worst gap " << s.worstGapRad * 180.0 / std::numbers::pi << " deg over " << s.pairs
                    << " pairs");
  CHECK(s.worstGapRad <= display.angularSpreadRad / 2.0);
  // The sweep is wide: eyes within |x| <= 1000 tan 25 deg - 250 = 216.31 mm see all 201 screen
  // points inside the field of view. The eyes sit at x = -716.31 + 5k mm, so k = 100..186
  // (-216.31 to +213.69 mm) are such eyes, 87 of them; the first lies on the boundary itself,
  // so at least 86 count whichever way its rounding goes.
  CHECK(s.fullyInView >= 86);
  CHECK(s.pairs > 201 * 86);
}

TEST_CASE("a row only as wide as the screen fails the same check near the screen edges") {
  // The earlier layout: 96 emitters from -250 to +250 mm at d = 250 cot 25 deg = 536.1267 mm.
  // From S_x = -170 mm its largest exit angle is atan(80 / 536.1267) = 8.49 deg, while a centred
  // eye at 1000 mm lies at atan(170 / 1000) = 9.65 deg: 1.16 deg away, beyond PHI/2 = 0.4 deg.
  const auto& display = holovizio();
  Row narrow;
  narrow.depthMm = 536.1267;
  for (int i = 0; i < 96; ++i) {
    narrow.xMm.push_back(-250.0 + i * 500.0 / 95.0);
  }
  const double deg = std::numbers::pi / 180.0;
  CHECK(nearestExitAngleGapRad(narrow, -170.0, std::atan(0.17)) / deg ==
        Approx(std::atan(0.17) / deg - std::atan(80.0 / 536.1267) / deg).margin(1e-9));
  CHECK(nearestExitAngleGapRad(narrow, -170.0, std::atan(0.17)) > display.angularSpreadRad / 2.0);
  const Sweep s = sweep(narrow, display.screenWidthMm, display.fieldOfViewRad / 2.0);
  CHECK(s.worstGapRad > display.angularSpreadRad / 2.0);
}

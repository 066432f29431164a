// The display models' math (no GL): light field projection, rays, line splitting, monitor and
// stereo cameras, analytics. Expected values are worked out by hand in the comments.

#include "depthcue/core/error.hpp"
#include "depthcue/protocols/display_description.hpp"
#include "depthcue/renderer/display_analytics.hpp"
#include "depthcue/renderer/light_field_projection.hpp"
#include "depthcue/renderer/line_splitting.hpp"
#include "depthcue/renderer/monitor_camera.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <glm/geometric.hpp>
#include <numbers>

using namespace depthcue;
using namespace depthcue::renderer;
namespace pr = depthcue::protocols;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

pr::LightFieldProjector projectorAt(double x, double z) {
  pr::LightFieldProjector p;
  p.emitterMm = {x, 0.0, z};
  p.screenRectMm = {-250.0, 250.0, -200.0, 200.0};
  p.widthPx = 320;
  p.heightPx = 240;
  return p;
}

// Two emitters at x = -100 and +100 mm, 500 mm behind a 500 x 400 mm screen; viewer (0, 1000).
pr::LightFieldDisplay twoProjectorDisplay() {
  pr::LightFieldDisplay d;
  d.screenWidthMm = 500.0;
  d.screenHeightMm = 400.0;
  d.angularSpreadRad = 0.8 * kDeg;
  d.fieldOfViewRad = 50.0 * kDeg;
  d.pointSizeMm = 1.25;
  d.viewer = {0.0, 1000.0};
  d.projectors = {projectorAt(-100.0, -500.0), projectorAt(100.0, -500.0)};
  d.projectors[1].id = 1;
  return d;
}

pr::LightFieldDisplay holovizio() {
  return std::get<pr::LightFieldDisplay>(
      pr::loadDisplay(std::filesystem::path(DEPTHCUE_SOURCE_DIR) / "protocols/displays/"
                                                                   "holovizio-96.xml")
          .model());
}

// E = (10, 0, -500), V = (0, 1000), screen rectangle -250..250 x -200..200 mm.
LightFieldProjectionParams handParams() {
  pr::LightFieldDisplay d = twoProjectorDisplay();
  d.projectors[0] = projectorAt(10.0, -500.0);
  return lightFieldProjectionParams(d, 0);
}

double distanceToSegment(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b) {
  const glm::dvec2 ab = b - a;
  const double len2 = glm::dot(ab, ab);
  const double t = len2 == 0.0 ? 0.0 : std::clamp(glm::dot(p - a, ab) / len2, 0.0, 1.0);
  return glm::length(p - (a + t * ab));
}

glm::dvec3 toNdc(const CameraMatrices& c, glm::dvec3 p) {
  const glm::dvec4 clip = c.projection * c.view * glm::dvec4(p, 1.0);
  return glm::dvec3(clip) / clip.w;
}

} // namespace

TEST_CASE("the light field projection of a point in front of the screen matches hand values") {
  const LightFieldProjectionParams params = handParams();
  // The rectangle relative to E: x -260..240, y -200..200.
  CHECK(params.rectRelativeMm.x == -260.0);
  CHECK(params.rectRelativeMm.y == 240.0);
  // P = (20, 50, 100).
  // x_s = 10 - (-500)(10 - 20)/(-500 - 100) = 10 - 5000/600 ... = 10 + 25/3 = 55/3
  //   (the line from E through P reaches z = 0 at 5/6 of the way: 10 + 10 * 5/6).
  // y_s = 0 - 1000 (0 - 50)/(1000 - 100) = 50000/900 = 500/9.
  // ndc_x = (2 (55/3 - 10) - (240 - 260)) / 500 = (50/3 + 20)/500 = 11/150.
  // ndc_y = (2 * 500/9 - 0) / 400 = 5/18.   depth = -100/1000 = -0.1.
  const LightFieldProjection p = projectLightField(params, {20.0, 50.0, 100.0});
  CHECK(p.screenMm.x == Approx(55.0 / 3.0).epsilon(1e-14));
  CHECK(p.screenMm.y == Approx(500.0 / 9.0).epsilon(1e-14));
  CHECK(p.ndc.x == Approx(11.0 / 150.0).epsilon(1e-13));
  CHECK(p.ndc.y == Approx(5.0 / 18.0).epsilon(1e-14));
  CHECK(p.depth == Approx(-0.1).epsilon(1e-15));
  CHECK(insideRectangle(p.ndc));
}

TEST_CASE("the light field projection of points on and behind the screen matches hand values") {
  const LightFieldProjectionParams params = handParams();
  // On the screen (z = 0) the point is where it is: ndc_x = (-100 + 250)/250 - 1 = -0.4,
  // ndc_y = 30/200 = 0.15, depth 0.
  const LightFieldProjection on = projectLightField(params, {-100.0, 30.0, 0.0});
  CHECK(on.screenMm.x == -100.0);
  CHECK(on.screenMm.y == 30.0);
  CHECK(on.ndc.x == Approx(-0.4).epsilon(1e-14));
  CHECK(on.ndc.y == Approx(0.15).epsilon(1e-14));
  CHECK(on.depth == 0.0);
  // P = (0, -40, -250): halfway between E and the screen, so x_s = 10 + 2 (0 - 10) = -10;
  // y_s = -1000 (0 + 40)/(1000 + 250) = -32; depth = 250/1000 = 0.25.
  const LightFieldProjection behind = projectLightField(params, {0.0, -40.0, -250.0});
  CHECK(behind.screenMm.x == Approx(-10.0).epsilon(1e-14));
  CHECK(behind.screenMm.y == Approx(-32.0).epsilon(1e-14));
  CHECK(behind.depth == 0.25);
  // Outside the rectangle: x_s = 300 on the screen plane gives ndc_x = 1.2.
  CHECK_FALSE(insideRectangle(projectLightField(params, {300.0, 0.0, 0.0}).ndc));
  // Projectable only strictly between the emitter plane (-500) and the viewer plane (1000).
  CHECK(isProjectable(params, {0.0, 0.0, -499.0}));
  CHECK_FALSE(isProjectable(params, {0.0, 0.0, -500.0}));
  CHECK_FALSE(isProjectable(params, {0.0, 0.0, 1000.0}));
}

TEST_CASE("the ray through a screen point heads away from the viewer along the emitter's beam") {
  const LightFieldProjectionParams params = handParams();
  // S = (55/3, 500/9) is where P = (20, 50, 100) lands, so the ray from S must point from P
  // to S: S - P = (-5/3, 500/9 - 50, -100) = (-5/3, 50/9, -100), i.e. by hand
  // ((S_x - E_x)/E_z, (S_y - V_y)/V_z, -1) = ((25/3)/(-500), (500/9)/1000, -1)
  //                                        = (-1/60, 1/18, -1).
  const LightFieldRay ray = lightFieldRay(params, {55.0 / 3.0, 500.0 / 9.0});
  const glm::dvec3 expected = glm::normalize(glm::dvec3(-1.0 / 60.0, 1.0 / 18.0, -1.0));
  CHECK(ray.direction.x == Approx(expected.x).epsilon(1e-13));
  CHECK(ray.direction.y == Approx(expected.y).epsilon(1e-13));
  CHECK(ray.direction.z == Approx(expected.z).epsilon(1e-13));
  const glm::dvec3 fromP =
      glm::normalize(glm::dvec3(55.0 / 3.0, 500.0 / 9.0, 0.0) - glm::dvec3(20.0, 50.0, 100.0));
  CHECK(glm::length(ray.direction - fromP) < 1e-12);
  CHECK(ray.originMm.z == 0.0);
}

TEST_CASE("every point along a cast ray projects back to the ray's screen point") {
  const pr::LightFieldDisplay display = holovizio();
  for (int index : {0, 17, 48, 95}) {
    const LightFieldProjectionParams params = lightFieldProjectionParams(display, index);
    for (const glm::dvec2 s :
         {glm::dvec2(0.0, 0.0), glm::dvec2(-180.0, 120.0), glm::dvec2(230.0, -150.0)}) {
      const LightFieldRay ray = lightFieldRay(params, s);
      for (double t : {-300.0, -50.0, 40.0, 250.0}) {
        const glm::dvec3 p = ray.originMm + t * ray.direction;
        REQUIRE(isProjectable(params, p));
        const glm::dvec2 back = projectLightField(params, p).screenMm;
        CHECK(back.x == Approx(s.x).margin(1e-9));
        CHECK(back.y == Approx(s.y).margin(1e-9));
      }
    }
  }
}

TEST_CASE("ndc maps back to the screen point it came from") {
  const LightFieldProjectionParams params = handParams();
  const LightFieldProjection p = projectLightField(params, {20.0, 50.0, 100.0});
  const glm::dvec2 s = screenPointFromNdc(params, p.ndc);
  CHECK(s.x == Approx(55.0 / 3.0).epsilon(1e-13));
  CHECK(s.y == Approx(500.0 / 9.0).epsilon(1e-13));
  // 320 x 240 pixels over 500 x 400 mm.
  CHECK(projectorPixelSizeMm(params).x == 500.0 / 320.0);
  CHECK(projectorPixelSizeMm(params).y == 400.0 / 240.0);
}

TEST_CASE("split lines follow the projection within the error bound for every projector") {
  const pr::LightFieldDisplay display = holovizio();
  std::vector<LightFieldProjectionParams> all;
  for (int i = 0; i < static_cast<int>(display.projectors.size()); ++i) {
    all.push_back(lightFieldProjectionParams(display, i));
  }
  const glm::dvec3 a(-150.0, -100.0, 150.0);
  const glm::dvec3 b(150.0, 120.0, -200.0);
  const double bound = 0.1;
  const std::vector<glm::dvec3> line = splitSegmentForLightField(all, a, b, bound);
  REQUIRE(line.size() > 2);
  CHECK(line.front() == a);
  CHECK(line.back() == b);

  // Dense sampling of the exact projection, compared with the projected polyline.
  double worstUnsplit = 0.0;
  for (int index : {0, 30, 47, 48, 70, 95}) {
    const LightFieldProjectionParams& params = all[static_cast<std::size_t>(index)];
    std::vector<glm::dvec2> polyline;
    for (const glm::dvec3& v : line) {
      polyline.push_back(projectLightField(params, v).screenMm);
    }
    const glm::dvec2 chordA = projectLightField(params, a).screenMm;
    const glm::dvec2 chordB = projectLightField(params, b).screenMm;
    double worst = 0.0;
    for (int k = 0; k <= 4000; ++k) {
      const glm::dvec3 p = a + (k / 4000.0) * (b - a);
      const glm::dvec2 s = projectLightField(params, p).screenMm;
      double nearest = 1e300;
      for (std::size_t j = 1; j < polyline.size(); ++j) {
        nearest = std::min(nearest, distanceToSegment(s, polyline[j - 1], polyline[j]));
      }
      worst = std::max(worst, nearest);
      worstUnsplit = std::max(worstUnsplit, distanceToSegment(s, chordA, chordB));
    }
    CHECK(worst <= bound);
  }
  // Without splitting the same line misses the bound by far, so the check above means something.
  CHECK(worstUnsplit > 10.0 * bound);
}

TEST_CASE("line splitting is adaptive: none on the screen plane, more for a tighter bound") {
  const pr::LightFieldDisplay display = holovizio();
  const std::vector<LightFieldProjectionParams> some = {lightFieldProjectionParams(display, 0),
                                                        lightFieldProjectionParams(display, 95)};
  // At constant z = 0 both screen coordinates are linear in the point: no split needed.
  CHECK(splitSegmentForLightField(some, {-200.0, -150.0, 0.0}, {200.0, 150.0, 0.0}, 0.01).size() ==
        2);
  const glm::dvec3 a(-150.0, -100.0, 150.0);
  const glm::dvec3 b(150.0, 120.0, -200.0);
  const auto coarse = splitSegmentForLightField(some, a, b, 1.0);
  const auto fine = splitSegmentForLightField(some, a, b, 0.01);
  CHECK(coarse.size() > 2);
  CHECK(fine.size() > coarse.size());
  // The chord error estimate agrees with dense sampling of the same piece.
  const LightFieldProjectionParams& p = some[0];
  const glm::dvec2 pa = projectLightField(p, a).screenMm;
  const glm::dvec2 pb = projectLightField(p, b).screenMm;
  const glm::dvec2 dir = glm::normalize(pb - pa);
  double sampled = 0.0;
  for (int k = 0; k <= 100000; ++k) {
    const glm::dvec2 d = projectLightField(p, a + (k / 100000.0) * (b - a)).screenMm - pa;
    sampled = std::max(sampled, std::abs(dir.x * d.y - dir.y * d.x));
  }
  CHECK(projectedChordErrorMm(p, a, b) == Approx(sampled).epsilon(1e-6));
  // One pixel of a 320 x 240 projector over 500 x 400 mm: the smaller side, 500/320 mm.
  CHECK(screenErrorMmFromPixels(some, 0.5) == 0.5 * 500.0 / 320.0);
}

TEST_CASE("line splitting rejects a non-positive bound and unprojectable segments") {
  const std::vector<LightFieldProjectionParams> one = {handParams()};
  CHECK_THROWS_MATCHES(
      splitSegmentForLightField(one, {0, 0, 0}, {1, 0, 0}, 0.0), DomainError,
      Catch::Message("line splitting: the screen error bound must be > 0 mm, got 0"));
  CHECK_THROWS_MATCHES(splitSegmentForLightField(one, {0, 0, 0}, {0, 0, -600}, 0.1), DomainError,
                       Catch::Message("line splitting: segment (0, 0, 0)–(0, 0, -600) mm leaves "
                                      "the projectable depth range (-500, 1000) mm of projector "
                                      "0"));
}

TEST_CASE("the 2D monitor camera gives true angular sizes at the viewing distance") {
  pr::MonitorDisplay m;
  m.widthMm = 531.36;
  m.heightMm = 298.89;
  m.widthPx = 1920;
  m.heightPx = 1080;
  m.viewingDistanceMm = 600.0;
  m.projection = pr::MonitorProjection::Perspective;
  const CameraMatrices cam = monitorCamera(m, {}, {100.0, 2000.0});
  const auto screenXMm = [&](glm::dvec3 p) { return toNdc(cam, p).x * m.widthMm / 2.0; };
  // A 100 mm object on the screen plane is drawn 100 mm wide: 2 atan(50/600) at the eye.
  CHECK(screenXMm({50.0, 0.0, 0.0}) == Approx(50.0).epsilon(1e-12));
  // The same object 300 mm behind the screen subtends 2 atan(50/900) at the eye; drawn on the
  // screen at half-width w it subtends 2 atan(w/600), so w = 50 * 600/900 = 33.33 mm.
  const double w = screenXMm({50.0, 0.0, -300.0});
  CHECK(std::atan(w / 600.0) == Approx(std::atan(50.0 / 900.0)).epsilon(1e-12));
  // The screen edge is the frustum edge, and the clip planes map to depth -1 and +1.
  CHECK(toNdc(cam, {m.widthMm / 2.0, m.heightMm / 2.0, 0.0}).x == Approx(1.0).epsilon(1e-12));
  CHECK(toNdc(cam, {m.widthMm / 2.0, m.heightMm / 2.0, 0.0}).y == Approx(1.0).epsilon(1e-12));
  CHECK(toNdc(cam, {0.0, 0.0, 500.0}).z == Approx(-1.0).epsilon(1e-12));
  CHECK(toNdc(cam, {0.0, 0.0, -1400.0}).z == Approx(1.0).epsilon(1e-12));

  // Orthographic: sizes are kept at every depth (100 mm stays 100 mm at z = -300).
  m.projection = pr::MonitorProjection::Orthographic;
  const CameraMatrices ortho = monitorCamera(m, {}, {100.0, 2000.0});
  CHECK(toNdc(ortho, {50.0, 0.0, -300.0}).x * m.widthMm / 2.0 == Approx(50.0).epsilon(1e-12));
}

TEST_CASE("the orbit rotates the scene about its centre") {
  pr::MonitorDisplay m;
  m.widthMm = 500.0;
  m.heightMm = 300.0;
  m.viewingDistanceMm = 600.0;
  // Yaw 90 deg about (0, 0, -100): the point 100 mm in front of the centre, (0, 0, 0), turns to
  // (100, 0, -100); in eye space (eye at z = 600) that is (100, 0, -700).
  OrbitRotation yaw{90.0 * kDeg, 0.0, {0.0, 0.0, -100.0}};
  const glm::dvec4 eyeYaw = monitorCamera(m, yaw, {10.0, 3000.0}).view * glm::dvec4(0, 0, 0, 1);
  CHECK(eyeYaw.x == Approx(100.0).epsilon(1e-12));
  CHECK(eyeYaw.y == Approx(0.0).margin(1e-9));
  CHECK(eyeYaw.z == Approx(-700.0).epsilon(1e-12));
  // Pitch 90 deg: the same point goes down to (0, -100, -100), eye space (0, -100, -700).
  OrbitRotation pitch{0.0, 90.0 * kDeg, {0.0, 0.0, -100.0}};
  const glm::dvec4 eyePitch = monitorCamera(m, pitch, {10.0, 3000.0}).view * glm::dvec4(0, 0, 0, 1);
  CHECK(eyePitch.y == Approx(-100.0).epsilon(1e-12));
  CHECK(eyePitch.z == Approx(-700.0).epsilon(1e-12));
}

TEST_CASE("stereo frusta are mirror images with zero parallax on the screen plane") {
  pr::StereoMonitorDisplay s;
  s.monitor.widthMm = 500.0;
  s.monitor.heightMm = 300.0;
  s.monitor.viewingDistanceMm = 600.0;
  s.eyeSeparationMm = 63.0;
  const StereoCameras eyes = stereoCameras(s, {}, {100.0, 2000.0});
  CHECK(eyes.left.eyeMm.x == -31.5);
  CHECK(eyes.right.eyeMm.x == 31.5);
  // Mirror symmetry: the off-axis shear terms are opposite, the rest equal.
  CHECK(eyes.left.projection[2][0] == Approx(-eyes.right.projection[2][0]));
  CHECK(eyes.left.projection[0][0] == eyes.right.projection[0][0]);
  CHECK(eyes.left.projection[2][0] != 0.0);
  const auto screenX = [&](const CameraMatrices& c, glm::dvec3 p) { return toNdc(c, p).x * 250.0; };
  // On the screen plane both eyes see the point where it is.
  CHECK(screenX(eyes.left, {20.0, 10.0, 0.0}) == Approx(20.0).epsilon(1e-12));
  CHECK(screenX(eyes.right, {20.0, 10.0, 0.0}) == Approx(20.0).epsilon(1e-12));
  // 300 mm behind: left eye at x = -31.5 sees x = 0 at -31.5 + 31.5 * 600/900 = -10.5, the
  // right eye at +10.5: uncrossed parallax 21 mm = 63 * 300/900.
  CHECK(screenX(eyes.left, {0.0, 0.0, -300.0}) == Approx(-10.5).epsilon(1e-12));
  CHECK(screenX(eyes.right, {0.0, 0.0, -300.0}) == Approx(10.5).epsilon(1e-12));
  // 200 mm in front: -31.5 + 31.5 * 600/400 = 15.75 for the left eye: crossed parallax.
  CHECK(screenX(eyes.left, {0.0, 0.0, 200.0}) == Approx(15.75).epsilon(1e-12));
  CHECK(screenX(eyes.right, {0.0, 0.0, 200.0}) == Approx(-15.75).epsilon(1e-12));
}

TEST_CASE("the analytics reproduce the seed study's values") {
  const pr::LightFieldDisplay d = holovizio();
  // N = 250 * cot(25 deg) = 250 / 0.46630766 = 536.13 mm (the study quotes 536.4).
  CHECK(closestViewingDistanceMm(d) == Approx(536.1267).margin(1e-4));
  // s(z) = 1.25 + 2 |z| tan(0.4 deg), tan(0.4 deg) = 0.0069814: s(100) = 2.64629,
  // s(-100) the same, s(0) = s0.
  CHECK(pointSizeMm(d, 0.0) == 1.25);
  CHECK(pointSizeMm(d, 100.0) == Approx(2.646287).margin(1e-6));
  CHECK(pointSizeMm(d, -100.0) == pointSizeMm(d, 100.0));
  // D = (2.5 - 1.25) / (0.8 pi/180) = 1.25 / 0.01396263 = 89.5247 mm;
  // H = (536.1267 - 89.5247) * 400 / 536.1267 = 178640.8 / 536.1267 = 333.2063 mm.
  const DepthBudget budget = depthBudget(d, 2.5);
  CHECK(budget.depthMm == Approx(89.5247).margin(1e-4));
  CHECK(budget.usableHeightMm == Approx(333.2063).margin(1e-4));
  // Largest neighbour pitch seen from the centre: on axis, between the two middle emitters at
  // x = +-3297.8459 / 95 / 2 = +-17.3571 mm, z = -3000 mm: 2 atan(17.3571 / 3000) = 0.011571 rad
  // = 0.66298 deg, below PHI = 0.8 deg.
  CHECK(largestEmitterPitchRad(d) == Approx(2.0 * std::atan(17.3571 / 3000.0)).epsilon(1e-5));
  CHECK(largestEmitterPitchRad(d) < d.angularSpreadRad);
  CHECK_THROWS_MATCHES(depthBudget(d, 1.0), DomainError,
                       Catch::Message("wanted point size 1 mm is smaller than the point size on "
                                      "the screen, 1.25 mm"));
}

TEST_CASE("fixed-viewer distortion is zero at the design viewer and grows away from it") {
  const pr::LightFieldDisplay d = holovizio();
  const DepthBudget budget = depthBudget(d, 2.5);
  const double h = budget.usableHeightMm;
  const double dd = budget.depthMm;
  const std::vector<double> ys = {-200, -100, 0, 100, 200};
  const std::vector<double> zs = {500, 750, 1000, 2000, 5000};
  const DistortionGrid grid = distortionGrid(d, budget, ys, zs);
  CHECK(grid.cell(2, 2).angleRad == 0.0);
  // Against the study's closed form (3.12) for a design viewer at y = 0, z = 1000:
  // dS = | -V_y + V_z/(V_z - D) (V_y - H) + 1000 H/(1000 - D) |.
  for (std::size_t iz = 0; iz < zs.size(); ++iz) {
    for (std::size_t iy = 0; iy < ys.size(); ++iy) {
      const double vy = ys[iy];
      const double vz = zs[iz];
      const double ds = std::abs(-vy + vz / (vz - dd) * (vy - h) + 1000.0 * h / (1000.0 - dd));
      CHECK(grid.cell(iy, iz).screenErrorMm == Approx(ds).margin(1e-9));
      CHECK(grid.cell(iy, iz).angleRad == Approx(std::atan(ds / vz)).margin(1e-12));
    }
  }
  // Growing away: with height at z = 1000, and towards the screen at y = 0.
  CHECK(grid.cell(3, 2).angleRad > 0.0);
  CHECK(grid.cell(4, 2).angleRad > grid.cell(3, 2).angleRad);
  CHECK(grid.cell(2, 1).angleRad > 0.0);
  CHECK(grid.cell(2, 0).angleRad > grid.cell(2, 1).angleRad);
  CHECK(grid.largest().viewerZMm == 500.0);
  CHECK_THROWS_AS(distortionGrid(d, budget, ys, std::vector<double>{50.0}), DomainError);
}

TEST_CASE("out-of-range detection names the projectors that draw part of a box off-screen") {
  const pr::LightFieldDisplay d = twoProjectorDisplay();
  // Box x -150..150, y -100..100, z -100..0. Projector 0 (E_x = -100, E_z = -500): the far
  // corner x = 150, z = -100 lands at -100 + 250 * 500/400 = 212.5 (inside 250), x = -150 at
  // -162.5; y at most 100 * 1000/1100 = 90.9 (inside 200). In range for both (symmetric).
  CHECK(projectorsOutOfRange(d, {{-150, -100, -100}, {150, 100, 0}}).empty());
  // z down to -200: the factor becomes 500/300, x = 150 lands at -100 + 250 * 5/3 = 316.7 >
  // 250 for projector 0 (off the right edge), and symmetrically off the left for projector 1.
  const auto deep = projectorsOutOfRange(d, {{-150, -100, -200}, {150, 100, 0}});
  REQUIRE(deep.size() == 2);
  CHECK(deep[0].projector == 0);
  CHECK(deep[0].outsideRight);
  CHECK_FALSE(deep[0].outsideLeft);
  CHECK(deep[0].ndcMax.x == Approx((-100.0 + 250.0 * 5.0 / 3.0) / 250.0).epsilon(1e-12));
  CHECK(deep[1].outsideLeft);
  CHECK_FALSE(deep[1].outsideRight);
  // Tall and in front: y = 190 at z = 500 lands at 190 * 1000/500 = 380 > 200, for both.
  const auto tall = projectorsOutOfRange(d, {{-10, -190, 0}, {10, 190, 500}});
  REQUIRE(tall.size() == 2);
  CHECK(tall[0].outsideTop);
  CHECK(tall[0].outsideBottom);
  CHECK_FALSE(tall[0].outsideLeft);
  // Behind the emitters: not projectable at all.
  const auto behind = projectorsOutOfRange(d, {{-10, -10, -600}, {10, 10, 0}});
  REQUIRE(behind.size() == 2);
  CHECK_FALSE(behind[0].projectable);
}

TEST_CASE("the orbit's zoom scales the scene about its centre") {
  pr::MonitorDisplay m;
  m.widthMm = 500.0;
  m.heightMm = 300.0;
  m.viewingDistanceMm = 600.0;
  OrbitRotation zoomed;
  zoomed.centreMm = {0.0, 0.0, -100.0};
  zoomed.zoom = 2.0;
  // (10, 0, -100) is 10 mm right of the centre: twice that after the zoom, the centre stays.
  const glm::dvec4 p = orbitMatrix(zoomed) * glm::dvec4(10, 0, -100, 1);
  CHECK(p.x == Approx(20.0).epsilon(1e-12));
  CHECK(p.z == Approx(-100.0).epsilon(1e-12));
  const glm::dvec4 c = orbitMatrix(zoomed) * glm::dvec4(0, 0, -100, 1);
  CHECK(c.x == Approx(0.0).margin(1e-12));
}

TEST_CASE("a projector index outside the display names the call and the reason") {
  const pr::LightFieldDisplay display = holovizio();
  CHECK_THROWS_WITH(lightFieldProjectionParams(display, 96),
                    "lightFieldProjectionParams: the projector index is not one of the display's");
  CHECK_THROWS_WITH(lightFieldProjectionParams(display, -1),
                    "lightFieldProjectionParams: the projector index is not one of the display's");
}

#include "depthcue/core/error.hpp"
#include "depthcue/protocols/display_description.hpp"
#include "depthcue/renderer/light_field_projection.hpp"
#include "depthcue/renderer/light_field_simulator.hpp"
#include "depthcue/renderer/thin_lens_camera.hpp"

#include <catch2/catch.hpp>
#include <cmath>

using namespace depthcue;
using namespace depthcue::renderer;

namespace {

constexpr double kCameraZMm = 1000.0;

// A screen of 60 x 45 mm at 4 px/mm.
const protocols::ScreenRectMm kScreen{-30.0, 30.0, -22.5, 22.5};
constexpr int kWidthPx = 240;
constexpr int kHeightPx = 180;
constexpr double kMmPerPx = 0.25;

// The ideal light field of one bright point P: every eye Q sees it on the screen exactly where
// the line Q -> P crosses the screen, as a small Gaussian spot (sd 0.35 mm, under a pixel).
// A flat picture (a 2D monitor) is the same spot at P's own screen position for every eye.
ScreenViews pointViews(const glm::dvec3& pointMm, std::span<const glm::dvec3> eyes, bool flat) {
  ScreenViews views;
  views.screen = kScreen;
  views.eyesMm.assign(eyes.begin(), eyes.end());
  for (const glm::dvec3& q : eyes) {
    const double t = q.z / (q.z - pointMm.z);
    const glm::dvec3 s = flat ? pointMm : q + (pointMm - q) * t;
    ImageF image(kWidthPx, kHeightPx, 4);
    for (int y = 0; y < kHeightPx; ++y) {
      for (int x = 0; x < kWidthPx; ++x) {
        const double sx = kScreen.leftMm + (x + 0.5) * kMmPerPx;
        const double sy = kScreen.topMm - (y + 0.5) * kMmPerPx;
        const double d2 = (sx - s.x) * (sx - s.x) + (sy - s.y) * (sy - s.y);
        const auto v = static_cast<float>(std::exp(-0.5 * d2 / (0.35 * 0.35)));
        for (int c = 0; c < 3; ++c) {
          image.at(x, y, c) = v;
        }
        image.at(x, y, 3) = 1.0f;
      }
    }
    views.images.push_back(std::move(image));
  }
  return views;
}

float peakValue(const ImageF& image) {
  float best = 0.0f;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      best = std::max(best, image.at(x, y, 1));
    }
  }
  return best;
}

// The focus setting, among `focusMm`, at which the photo's brightest pixel is brightest: a
// point spread over fewer pixels is brighter.
double sharpestFocus(const ScreenViews& views, const glm::dvec3& centre,
                     const std::vector<double>& focusMm) {
  double best = 0.0;
  float bestValue = -1.0f;
  for (const double f : focusMm) {
    const float v = peakValue(shiftAndAddPhotograph(views, centre, f));
    if (v > bestValue) {
      bestValue = v;
      best = f;
    }
  }
  return best;
}

std::vector<double> focusRange(double from, double to, double step) {
  std::vector<double> out;
  for (double f = from; f <= to + 1e-9; f += step) {
    out.push_back(f);
  }
  return out;
}

} // namespace

TEST_CASE("aperture samples cover the disc and one sample is its centre") {
  const glm::dvec3 centre{10.0, -5.0, kCameraZMm};
  const auto one = apertureSamples(centre, 30.0, 1);
  REQUIRE(one.size() == 1);
  CHECK(one[0] == centre);
  const auto many = apertureSamples(centre, 30.0, 64);
  REQUIRE(many.size() == 64);
  glm::dvec3 mean{0.0};
  double farthest = 0.0;
  for (const auto& p : many) {
    CHECK(p.z == centre.z);
    farthest = std::max(farthest, std::hypot(p.x - centre.x, p.y - centre.y));
    mean += p / 64.0;
  }
  CHECK(farthest <= 15.0);
  CHECK(farthest > 14.0); // the outermost ring reaches the rim
  // Vogel's spiral is balanced: its mean is near the centre (a small fraction of the radius).
  CHECK(std::hypot(mean.x - centre.x, mean.y - centre.y) < 0.5);
  CHECK_THROWS_WITH(apertureSamples(centre, 30.0, 0), "aperture samples: 0 must be at least 1");
  CHECK_THROWS_WITH(apertureSamples(centre, -1.0, 4), "aperture: -1 mm must be >= 0");
}

TEST_CASE("a one-sample photograph is the pinhole view, bit for bit, at any focus") {
  const glm::dvec3 centre{12.5, 7.0, kCameraZMm};
  const auto eyes = apertureSamples(centre, 40.0, 1);
  ScreenViews views = pointViews({5.0, -4.0, 40.0}, eyes, false);
  // Arbitrary content, so a neighbour's bleed would show.
  for (std::size_t i = 0; i < views.images[0].pixels.size(); ++i) {
    views.images[0].pixels[i] = static_cast<float>((i * 2654435761u % 1000u) / 999.0);
  }
  for (const double focus : {300.0, 940.0, 1000.0, 1700.0}) {
    const ImageF photo = shiftAndAddPhotograph(views, centre, focus);
    CHECK(photo.pixels == views.images[0].pixels);
  }
}

TEST_CASE("on an ideal light field a point at depth z is sharpest with the lens focused at z") {
  // Aperture 30 mm, 32 samples; focus steps of 5 mm over +-30 mm around the answer. The
  // point is sharpest within one step of the focus distance 1000 - z.
  const glm::dvec3 centre{0.0, 0.0, kCameraZMm};
  const auto eyes = apertureSamples(centre, 30.0, 32);
  for (const double z : {-80.0, -30.0, 0.0, 45.0, 90.0}) {
    INFO("point depth " << z << " mm");
    const auto focus = focusRange(kCameraZMm - z - 30.0, kCameraZMm - z + 30.0, 5.0);
    const ScreenViews views = pointViews({8.0, 5.0, z}, eyes, false);
    CHECK_THAT(sharpestFocus(views, centre, focus),
               Catch::Matchers::WithinAbs(kCameraZMm - z, 5.0));
  }
}

TEST_CASE("on a flat picture every point is sharpest with the lens focused on the screen") {
  const glm::dvec3 centre{0.0, 0.0, kCameraZMm};
  const auto eyes = apertureSamples(centre, 30.0, 32);
  const auto focus = focusRange(900.0, 1100.0, 10.0);
  for (const double z : {-80.0, 45.0}) {
    const ScreenViews views = pointViews({8.0, 5.0, z}, eyes, true);
    CHECK(sharpestFocus(views, centre, focus) == kCameraZMm);
  }
}

TEST_CASE("through the HoloVizio model a point in front of the screen focuses in front of it "
          "horizontally, at the screen vertically") {
  // The screen diffuses vertically: every eye height sees the point at the height rendered
  // for the design viewer, so only the horizontal spread of the spot follows the lens's focus.
  static const protocols::DisplayDescription description =
      protocols::loadDisplay(DEPTHCUE_SOURCE_DIR "/protocols/displays/holovizio-96.xml");
  const protocols::LightFieldDisplay& display = *description.lightField();
  const glm::dvec3 point{0.0, 0.0, 60.0};
  std::vector<Image8> views;
  for (int p = 0; p < static_cast<int>(display.projectors.size()); ++p) {
    const auto params = lightFieldProjectionParams(display, p);
    Image8 view(params.widthPx, params.heightPx, 4);
    const auto hit = projectLightField(params, point);
    const double u = 0.5 * (hit.ndc.x + 1.0) * params.widthPx;
    const double v = 0.5 * (1.0 - hit.ndc.y) * params.heightPx;
    for (int y = 0; y < view.height; ++y) {
      for (int x = 0; x < view.width; ++x) {
        const double d2 = (x + 0.5 - u) * (x + 0.5 - u) + (y + 0.5 - v) * (y + 0.5 - v);
        const auto value =
            static_cast<std::uint8_t>(std::lround(255.0 * std::exp(-0.5 * d2 / 0.64)));
        view.at(x, y, 0) = view.at(x, y, 1) = view.at(x, y, 2) = value;
        view.at(x, y, 3) = 255;
      }
    }
    views.push_back(std::move(view));
  }
  const glm::dvec3 centre{0.0, 0.0, kCameraZMm};
  ScreenViews screen;
  screen.screen = {-250.0, 250.0, -200.0, 200.0};
  screen.eyesMm = apertureSamples(centre, 60.0, 24);
  SimulatorOptions grid;
  grid.widthPx = 500;
  grid.heightPx = 400;
  for (const auto& eye : screen.eyesMm) {
    screen.images.push_back(simulateLightFieldView(display, views, eye, grid));
  }
  // The spot's second moments about its centroid, in mm², per axis.
  const auto spread = [](const ImageF& photo) {
    double sum = 0, sx = 0, sy = 0;
    for (int y = 0; y < photo.height; ++y) {
      for (int x = 0; x < photo.width; ++x) {
        const double w = photo.at(x, y, 1);
        sum += w;
        sx += w * x;
        sy += w * y;
      }
    }
    const double mx = sx / sum, my = sy / sum;
    double vx = 0, vy = 0;
    for (int y = 0; y < photo.height; ++y) {
      for (int x = 0; x < photo.width; ++x) {
        const double w = photo.at(x, y, 1);
        vx += w * (x - mx) * (x - mx);
        vy += w * (y - my) * (y - my);
      }
    }
    return std::pair<double, double>{vx / sum, vy / sum}; // 1 px = 1 mm here
  };
  double bestX = 0.0, bestY = 0.0, leastX = 1e9, leastY = 1e9;
  for (const double f : focusRange(900.0, 1060.0, 10.0)) {
    const auto [vx, vy] = spread(shiftAndAddPhotograph(screen, centre, f));
    if (vx < leastX) {
      leastX = vx;
      bestX = f;
    }
    if (vy < leastY) {
      leastY = vy;
      bestY = f;
    }
  }
  CHECK_THAT(bestX, Catch::Matchers::WithinAbs(940.0, 10.0));
  CHECK(bestY == 1000.0);
}

TEST_CASE("a photograph refuses a focus or views it cannot use") {
  const glm::dvec3 centre{0.0, 0.0, kCameraZMm};
  const auto eyes = apertureSamples(centre, 10.0, 2);
  const ScreenViews views = pointViews({0.0, 0.0, 0.0}, eyes, false);
  CHECK_THROWS_WITH(shiftAndAddPhotograph(views, centre, 0.0),
                    "photograph: camera at z = 1000 mm with focus 0 mm; both must be > 0, the "
                    "focus at most 100 times the camera's distance");
  CHECK_THROWS_WITH(shiftAndAddPhotograph(views, centre, 1.5e5),
                    "photograph: camera at z = 1000 mm with focus 150000 mm; both must be > 0, "
                    "the focus at most 100 times the camera's distance");
  // A focal plane a micrometre from the lens sends every off-centre ray far off the screen:
  // those samples add nothing (and no out-of-range conversion happens on the way).
  const ImageF near = shiftAndAddPhotograph(views, centre, 1e-3);
  CHECK(*std::max_element(near.pixels.begin(), near.pixels.end()) <= 1.0f);
  ScreenViews short_ = views;
  short_.images.pop_back();
  CHECK_THROWS_WITH(shiftAndAddPhotograph(short_, centre, 900.0),
                    "photograph: 1 images for 2 aperture points");
}

TEST_CASE("a focus stack built one eye at a time equals the photographs taken one by one") {
  const glm::dvec3 centre{0.0, 0.0, kCameraZMm};
  const auto eyes = apertureSamples(centre, 20.0, 12);
  const ScreenViews views = pointViews({4.0, -3.0, 35.0}, eyes, false);
  struct Stored final : ScreenViewSource {
    const ScreenViews* views = nullptr;
    const protocols::ScreenRectMm& screen() const override { return views->screen; }
    ImageF viewFrom(const glm::dvec3& eye) const override {
      for (std::size_t k = 0; k < views->eyesMm.size(); ++k) {
        if (views->eyesMm[k] == eye) {
          return views->images[k];
        }
      }
      FAIL("an eye that is not stored");
      return {};
    }
  } source;
  source.views = &views;
  const std::vector<double> focus{930.0, 965.0, 1000.0};
  const std::vector<ImageF> stack = shiftAndAddPhotographs(source, eyes, centre, focus);
  REQUIRE(stack.size() == 3);
  for (std::size_t f = 0; f < focus.size(); ++f) {
    CHECK(stack[f].pixels == shiftAndAddPhotograph(views, centre, focus[f]).pixels);
  }
}

#include "depthcue/analysis/image_shift.hpp"
#include "depthcue/core/error.hpp"
#include "depthcue/core/random.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <vector>

using namespace depthcue::analysis;
using Catch::Matchers::WithinAbs;

namespace {

// A band-limited noise texture defined everywhere (a sum of 40 plane waves below 0.2 cycles
// per pixel with random orientation and phase), so it can be sampled at any fractional shift
// without interpolation error.
struct NoiseTexture {
  struct Wave {
    double fx, fy, phase, amplitude;
  };
  std::vector<Wave> waves;

  explicit NoiseTexture(std::uint64_t seed) {
    depthcue::Random random(seed);
    for (int i = 0; i < 40; ++i) {
      const double f = random.uniform(0.02, 0.2);
      const double angle = random.uniform(0.0, 2.0 * std::numbers::pi);
      waves.push_back({f * std::cos(angle), f * std::sin(angle),
                       random.uniform(0.0, 2.0 * std::numbers::pi), random.uniform(0.5, 1.0)});
    }
  }
  double operator()(double x, double y) const {
    double v = 0.0;
    for (const Wave& w : waves) {
      v += w.amplitude * std::sin(2.0 * std::numbers::pi * (w.fx * x + w.fy * y) + w.phase);
    }
    return v;
  }
};

// The texture moved right by shiftPx (image(x) = texture(x − shift)), times `gain`.
GreyImage shifted(const NoiseTexture& texture, int width, int height, double shiftPx,
                  double gain = 1.0) {
  GreyImage image{width, height, std::vector<float>(static_cast<std::size_t>(width) * height)};
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      image.pixels[static_cast<std::size_t>(y) * width + x] =
          static_cast<float>(gain * texture(x + 0.5 - shiftPx, y + 0.5));
    }
  }
  return image;
}

GreyImage sum(const GreyImage& a, const GreyImage& b) {
  GreyImage out = a;
  for (std::size_t i = 0; i < out.pixels.size(); ++i) {
    out.pixels[i] += b.pixels[i];
  }
  return out;
}

} // namespace

TEST_CASE("phase correlation recovers horizontal shifts of a noise texture within 0.05 px",
          "[image-shift]") {
  const NoiseTexture texture(11);
  const GreyImage a = shifted(texture, 128, 48, 0.0);
  const PixelBlock block{32, 8, 64, 32};
  for (const double shift : {0.0, 0.3, -0.45, 2.7, -5.4, 9.25, -13.6}) {
    const GreyImage b = shifted(texture, 128, 48, shift, 0.7); // a contrast change too
    const HorizontalShift found = horizontalPhaseCorrelation(a, b, block, 24);
    INFO("shift " << shift);
    CHECK(found.textured);
    CHECK_THAT(found.shiftPx, WithinAbs(shift, 0.05));
    CHECK(found.peak > 0.5);
  }
}

TEST_CASE("phase correlation finds the dominant layer of two transparent ones", "[image-shift]") {
  // Two textures summed, as X-ray sums the cylinder's front and back: the stronger one moves
  // right by 4 px, the weaker one left by 4 px. The peak is the stronger layer's shift; a
  // gradient method would report a blend near +1.3 px.
  const NoiseTexture strong(21), weak(22);
  const GreyImage a = sum(shifted(strong, 128, 48, 0.0, 1.0), shifted(weak, 128, 48, 0.0, 0.5));
  const GreyImage b = sum(shifted(strong, 128, 48, 4.0, 1.0), shifted(weak, 128, 48, -4.0, 0.5));
  const HorizontalShift found = horizontalPhaseCorrelation(a, b, {32, 8, 64, 32}, 24);
  CHECK_THAT(found.shiftPx, WithinAbs(4.0, 0.3));
}

TEST_CASE("phase correlation marks flat blocks as untextured", "[image-shift]") {
  const GreyImage flat{64, 16, std::vector<float>(64 * 16, 0.25f)};
  const HorizontalShift found = horizontalPhaseCorrelation(flat, flat, {0, 0, 64, 16}, 8);
  CHECK_FALSE(found.textured);
  CHECK(found.shiftPx == 0.0);
}

TEST_CASE("phase correlation refuses bad blocks and shift ranges", "[image-shift]") {
  const GreyImage image{64, 16, std::vector<float>(64 * 16, 0.0f)};
  using depthcue::InputError;
  CHECK_THROWS_WITH(horizontalPhaseCorrelation(image, image, {0, 0, 48, 16}, 8),
                    "phase correlation: block width 48 is not a power of two >= 8");
  CHECK_THROWS_WITH(horizontalPhaseCorrelation(image, image, {0, 0, 64, 16}, 32),
                    "phase correlation: largest shift 32 px is not in [1, 32)");
  CHECK_THROWS_WITH(horizontalPhaseCorrelation(image, image, {8, 0, 64, 16}, 8),
                    "phase correlation: block 64x16 at (8, 0) leaves image a (64x16)");
  CHECK_THROWS_AS(horizontalPhaseCorrelation(image, image, {0, 4, 64, 16}, 8), InputError);
}

TEST_CASE("twoShapeCentroidsX finds two bright shapes to a fraction of a pixel", "[image-shift]") {
  // Two filled rectangles with soft (area-sampled) edges at fractional positions.
  const int w = 200, h = 60;
  GreyImage image{w, h, std::vector<float>(static_cast<std::size_t>(w) * h, 0.0f)};
  auto coverage = [](double x, double left, double right) {
    return std::clamp(std::min(x + 1.0, right) - std::max(x, left), 0.0, 1.0);
  };
  const double l0 = 20.3, r0 = 60.3, l1 = 120.75, r1 = 170.75;
  for (int y = 10; y < 50; ++y) {
    for (int x = 0; x < w; ++x) {
      image.pixels[static_cast<std::size_t>(y) * w + x] =
          static_cast<float>(coverage(x, l0, r0) + 0.8 * coverage(x, l1, r1));
    }
  }
  const auto found = twoShapeCentroidsX(image);
  REQUIRE(found);
  CHECK_THAT((*found)[0], WithinAbs(0.5 * (l0 + r0), 1e-6));
  CHECK_THAT((*found)[1], WithinAbs(0.5 * (l1 + r1), 1e-6));

  GreyImage one{w, h, std::vector<float>(static_cast<std::size_t>(w) * h, 0.0f)};
  for (int x = 50; x < 90; ++x) {
    one.pixels[static_cast<std::size_t>(30) * w + x] = 1.0f;
  }
  CHECK_FALSE(twoShapeCentroidsX(one));
  CHECK_FALSE(twoShapeCentroidsX(GreyImage{4, 4, std::vector<float>(16, 0.5f)}));
}

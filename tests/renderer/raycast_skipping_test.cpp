// Empty-space skipping and shading weights held to analytic references: the MIP macro-cell
// traversal (floor, ceiling, cell exits, the active-cell box) and the gradient-magnitude weight.
#include "depthcue/protocols/display_description.hpp"
#include "depthcue/renderer/gl_context.hpp"
#include "depthcue/renderer/macro_cells.hpp"
#include "depthcue/renderer/volume_display.hpp"
#include "raycast_fixtures.hpp"
#include "raycast_scenes.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <functional>
#include <glm/gtc/matrix_transform.hpp>

using namespace depthcue;
using namespace depthcue::renderer;
using namespace depthcue::test;

TEST_CASE("MIP's floor and ceiling come from the table's clear start and constant end") {
  // 256 entries at i / 255: opacity 0 up to 0.3 (entries 0..76), constant from 0.8 (204 on).
  TransferFunction f;
  f.points = {{0.0, {0.0, 1.0, 0.0, 0.0}},
              {0.3, {0.0, 1.0, 0.0, 0.0}},
              {0.8, {1.0, 0.0, 0.0, 1.0}},
              {1.0, {1.0, 0.0, 0.0, 1.0}}};
  const TransferFunctionTable table = sampleTransferFunction(f, 256);
  MacroCellGrid grid;
  grid.minValue = {0.0f, 0.1f};
  grid.maxValue = {0.5f, 0.9f};
  const MipValueRange range = mipValueRange(&table, grid);
  CHECK(range.floor == Approx(76.0 / 255.0));
  CHECK(range.ceiling == Approx(204.0 / 255.0));
  // White × value shows every value; the ceiling is then the volume's maximum.
  const MipValueRange white = mipValueRange(nullptr, grid);
  CHECK(white.floor == -1.0);
  CHECK(white.ceiling == Approx(0.9));
}

TEST_CASE("MIP through the macro-cell traversal shows the transfer function of the ray's maximum",
          "[gl]") {
  GlContext context;
  const double radius = 20.0;
  // Cone profile 1 − r/R (maximum along a ray at distance ρ: 1 − ρ/R) in a 64³ volume, so most
  // 8³ cells lie below the floor or entirely outside the cone, and the active box is smaller
  // than the volume's.
  const auto instance = volumeOf({64, 64, 64}, {1, 1, 1}, [&](const glm::dvec3& p) {
    return static_cast<float>(std::max(0.0, 1.0 - glm::length(p) / radius));
  });
  VolumeRaycaster raycaster;
  raycaster.setVolume(instance);
  // Clear up to 0.3 (the floor), a ramp from green to red, opaque red from 0.8 (the ceiling).
  TransferFunction f;
  f.points = {{0.0, {0.0, 1.0, 0.0, 0.0}},
              {0.3, {0.0, 1.0, 0.0, 0.0}},
              {0.8, {1.0, 0.0, 0.0, 1.0}},
              {1.0, {1.0, 0.0, 0.0, 1.0}}};
  raycaster.setTransferFunction(f);
  RaycastOptions options;
  options.mode = CompositingMode::Mip;
  options.stepVoxels = 0.25;
  const int n = 64;
  const double windowMm = 64.0;
  for (const bool skipping : {true, false}) {
    options.emptySpaceSkipping = skipping;
    raycaster.setOptions(options);
    const ImageF image = renderVolumeCamera(raycaster, orthoCamera(windowMm), n, n,
                                            ColourFormat::Rgba32F, kTransparent);
    int checked = 0;
    int clear = 0;
    for (int y = 0; y < n; ++y) {
      for (int x = 0; x < n; ++x) {
        const double rho = glm::length(pixelMm(x, y, n, windowMm));
        const double m = std::max(0.0, 1.0 - rho / radius);
        if (rho < 2.0 || std::abs(m - 0.3) < 0.02 || std::abs(m - 0.8) < 0.02) {
          continue; // the apex and the table's corners, where interpolation rounds them
        }
        // Premultiplied TF(m): t = (m − 0.3) / 0.5 of the ramp, clamped to [0, 1].
        const double t = std::clamp((m - 0.3) / 0.5, 0.0, 1.0);
        INFO("pixel " << x << ", " << y << " max " << m << " skipping " << skipping);
        REQUIRE(image.at(x, y, 0) == Approx(t * t).margin(0.01));
        REQUIRE(image.at(x, y, 1) == Approx((1.0 - t) * t).margin(0.01));
        REQUIRE(image.at(x, y, 3) == Approx(t).margin(0.01));
        clear += t == 0.0 ? 1 : 0;
        ++checked;
      }
    }
    CHECK(checked > 3000);
    CHECK(clear > 2000); // rays that see only values below the floor show the background
  }
}

TEST_CASE("the gradient-magnitude weight leaves a uniform region unlit", "[gl]") {
  GlContext context;
  // Uniform material: every gradient is zero, so the weight clamp(|∇| · scale, 0, 1) is 0 and
  // the lit colour c (ka + kd) + ks α must not appear: the result is unlit Beer-Lambert.
  const auto instance = volumeOf({16, 16, 20}, {1, 1, 1}, [](const glm::dvec3&) { return 0.6f; });
  VolumeRaycaster raycaster;
  raycaster.setVolume(instance);
  const glm::dvec3 colour(0.2, 0.8, 0.4);
  TransferFunction f;
  f.points = {{0.0, {colour, 0.1}}, {1.0, {colour, 0.1}}};
  raycaster.setTransferFunction(f);
  RaycastOptions options;
  options.mode = CompositingMode::Dvr;
  options.lighting.enabled = true;
  options.lighting.gradientWeightScalePerMm = 50.0f;
  options.earlyTerminationAlpha = 0.999;
  const double opacity = 1.0 - std::pow(0.9, 20.0); // 20 mm at α = 0.1 per mm
  for (const GradientSource gradient : {GradientSource::Precomputed, GradientSource::ShaderValue}) {
    options.gradient = gradient;
    raycaster.setOptions(options);
    const int n = 16;
    const ImageF image =
        renderVolumeCamera(raycaster, orthoCamera(12.0), n, n, ColourFormat::Rgba32F, kTransparent);
    for (int y = 0; y < n; ++y) {
      for (int x = 0; x < n; ++x) {
        INFO("gradient " << static_cast<int>(gradient) << " pixel " << x << ", " << y);
        REQUIRE(image.at(x, y, 3) == Approx(opacity).margin(1e-4));
        for (int c = 0; c < 3; ++c) {
          REQUIRE(image.at(x, y, c) == Approx(colour[c] * opacity).margin(1e-4));
        }
      }
    }
  }
}

TEST_CASE("a bright voxel behind a stereo monitor shows the off-axis parallax of its depth",
          "[gl]") {
  GlContext context;
  protocols::StereoMonitorDisplay stereo;
  stereo.monitor.widthMm = 200.0;
  stereo.monitor.heightMm = 150.0;
  stereo.monitor.widthPx = 160; // 1.25 mm pixels
  stereo.monitor.heightPx = 120;
  stereo.monitor.viewingDistanceMm = 600.0;
  stereo.eyeSeparationMm = 63.0;
  // A Gaussian blob 100 mm behind the screen, off centre.
  const glm::dvec3 point(12.0, 9.0, -100.0);
  VolumeRaycaster raycaster;
  raycaster.setVolume(gaussianBlob(13, 2.0, point));
  raycaster.setOptions(whiteOptions(CompositingMode::Mip));
  const StereoFrame frame = renderVolumeStereo(raycaster, stereo);
  // Intensity-weighted centroid of the pixels above 25, in screen mm (row 0 at the top of the
  // screen).
  auto centroidMm = [&](const Image8& image) {
    const glm::dvec2 s = brightCentroid(image, 26.0) + 0.5;
    return glm::dvec2(s.x * 1.25 - 100.0, 75.0 - s.y * 1.25);
  };
  // The line from eye E = (∓31.5, 0, 600) to the point crosses the screen at
  // E + (P − E) · 600 / (600 + 100).
  auto expected = [&](double eyeX) {
    const glm::dvec3 eye(eyeX, 0.0, 600.0);
    return glm::dvec2(eye + (point - eye) * (600.0 / 700.0));
  };
  const glm::dvec2 left = centroidMm(frame.left);
  const glm::dvec2 right = centroidMm(frame.right);
  INFO("left " << left.x << ", " << left.y << " right " << right.x << ", " << right.y);
  CHECK(std::abs(left.x - expected(-31.5).x) < 0.4);
  CHECK(std::abs(right.x - expected(31.5).x) < 0.4);
  CHECK(std::abs(left.y - expected(-31.5).y) < 0.4);
  // Uncrossed parallax 63 · 100 / 700 = 9 mm, none vertically.
  CHECK(right.x - left.x == Approx(9.0).margin(0.3));
  CHECK(std::abs(right.y - left.y) < 0.1);
}

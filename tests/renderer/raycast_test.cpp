// Ray-casting renders held to analytic references (never to earlier renders).
#include "depthcue/protocols/display_description.hpp"
#include "depthcue/renderer/gl_context.hpp"
#include "depthcue/renderer/light_field_simulator.hpp"
#include "depthcue/renderer/volume_display.hpp"
#include "image_compare.hpp"
#include "raycast_fixtures.hpp"
#include "raycast_scenes.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <functional>
#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>

using namespace depthcue;
using namespace depthcue::renderer;
using namespace depthcue::test;

namespace {

TransferFunction constantFunction(glm::dvec4 rgba) {
  TransferFunction f;
  f.points = {{0.0, rgba}, {1.0, rgba}};
  return f;
}

} // namespace

TEST_CASE("X-ray of a uniform sphere is its chord length", "[gl]") {
  GlContext context;
  const double radius = 18.0;
  VolumeRaycaster raycaster;
  raycaster.setVolume(rampSphere(radius));
  RaycastOptions options = whiteOptions(CompositingMode::XRay); // pixel = ∫ value dt in mm
  for (const bool skipping : {true, false}) {
    options.emptySpaceSkipping = skipping;
    raycaster.setOptions(options);
    const int n = 64;
    const ImageF image =
        renderVolumeCamera(raycaster, orthoCamera(48.0), n, n, ColourFormat::Rgba32F, kTransparent);
    int checked = 0;
    for (int y = 0; y < n; ++y) {
      for (int x = 0; x < n; ++x) {
        const double rho = glm::length(pixelMm(x, y, n, 48.0));
        if (rho > radius - 2.0 && rho < radius + 2.0) {
          continue; // the rim, where the chord changes faster than the ramp resolves
        }
        const double chord = rho < radius ? 2.0 * std::sqrt(radius * radius - rho * rho) : 0.0;
        INFO("pixel " << x << ", " << y << " rho " << rho << " skipping " << skipping);
        REQUIRE(image.at(x, y, 0) == Approx(chord).margin(0.5));
        ++checked;
      }
    }
    CHECK(checked > 2000);
  }
}

TEST_CASE("MIP of a sphere applies the transfer function to the maximum along the ray", "[gl]") {
  GlContext context;
  const double radius = 20.0;
  // A cone profile 1 − r/R: the maximum along a ray at distance ρ from the centre is 1 − ρ/R.
  // 49 voxels put the centre on a voxel centre.
  const auto instance = volumeOf({49, 49, 49}, {1, 1, 1}, [&](const glm::dvec3& p) {
    return static_cast<float>(std::max(0.0, 1.0 - glm::length(p) / radius));
  });
  VolumeRaycaster raycaster;
  raycaster.setVolume(instance);
  TransferFunction f; // red = value, green = 1 − value, opaque
  f.points = {{0.0, {0.0, 1.0, 0.0, 1.0}}, {1.0, {1.0, 0.0, 0.0, 1.0}}};
  raycaster.setTransferFunction(f);
  RaycastOptions options;
  options.mode = CompositingMode::Mip;
  options.stepVoxels = 0.25;
  options.jitter = true;
  options.jitterSeed = 7;
  raycaster.setOptions(options);
  const int n = 64;
  const ImageF image =
      renderVolumeCamera(raycaster, orthoCamera(49.0), n, n, ColourFormat::Rgba32F, kTransparent);
  int checked = 0;
  for (int y = 0; y < n; ++y) {
    for (int x = 0; x < n; ++x) {
      const double rho = glm::length(pixelMm(x, y, n, 49.0));
      if (rho < 2.0 || rho > radius - 1.0) {
        continue; // the apex, where trilinear interpolation rounds the cone's tip
      }
      const double expected = 1.0 - rho / radius;
      INFO("pixel " << x << ", " << y << " rho " << rho);
      REQUIRE(image.at(x, y, 0) == Approx(expected).margin(0.01));
      REQUIRE(image.at(x, y, 1) == Approx(1.0 - expected).margin(0.01));
      REQUIRE(image.at(x, y, 3) == Approx(1.0));
      ++checked;
    }
  }
  CHECK(checked > 1500);
}

TEST_CASE("iso-surface hits of a sphere's distance field lie within half a voxel of it", "[gl]") {
  GlContext context;
  const double radius = 15.0;
  const glm::dvec3 spacing(0.8, 0.8, 1.2); // anisotropic
  // value 0.5 + (R − r) / 16: linear in the distance, iso value 0.5 on the sphere.
  const auto instance = volumeOf({48, 48, 32}, spacing, [&](const glm::dvec3& p) {
    return static_cast<float>(std::clamp(0.5 + (radius - glm::length(p)) / 16.0, 0.0, 1.0));
  });
  VolumeRaycaster raycaster;
  raycaster.setVolume(instance);
  RaycastOptions options;
  options.mode = CompositingMode::Iso;
  options.isoValue = 0.5;
  options.stepVoxels = 1.0;
  options.jitter = true;
  options.jitterSeed = 3;
  const int n = 64;
  const double windowMm = 40.0;
  // Orthographic from +z, and a perspective camera off to the side through a small screen.
  std::vector<CameraMatrices> cameras{orthoCamera(windowMm)};
  {
    const protocols::ScreenRectMm screen{-20.0, 20.0, -20.0, 20.0};
    CameraMatrices c;
    c.eyeMm = {60.0, 30.0, 250.0};
    c.view = glm::translate(glm::dmat4(1.0), -c.eyeMm);
    c.projection = offAxisPerspective(screen, c.eyeMm, {10.0, 1000.0});
    cameras.push_back(c);
  }
  for (const GradientSource gradient : {GradientSource::Precomputed, GradientSource::ShaderValue}) {
    options.gradient = gradient;
    for (std::size_t ci = 0; ci < cameras.size(); ++ci) {
      options.output = RaycastOutput::FirstHitPositionMm;
      raycaster.setOptions(options);
      const ImageF hits =
          renderVolumeCamera(raycaster, cameras[ci], n, n, ColourFormat::Rgba32F, kTransparent);
      options.output = RaycastOutput::FirstHitNormal;
      raycaster.setOptions(options);
      const ImageF normals =
          renderVolumeCamera(raycaster, cameras[ci], n, n, ColourFormat::Rgba32F, kTransparent);
      int hitCount = 0;
      double worstMm = 0.0;
      double worstDeg = 0.0;
      for (int y = 0; y < n; ++y) {
        for (int x = 0; x < n; ++x) {
          if (hits.at(x, y, 3) < 0.5f) {
            continue;
          }
          ++hitCount;
          const glm::dvec3 p(hits.at(x, y, 0), hits.at(x, y, 1), hits.at(x, y, 2));
          worstMm = std::max(worstMm, std::abs(glm::length(p) - radius));
          const glm::dvec3 normal(normals.at(x, y, 0), normals.at(x, y, 1), normals.at(x, y, 2));
          const double cosAngle = glm::dot(glm::normalize(normal), glm::normalize(p));
          worstDeg = std::max(worstDeg, glm::degrees(std::acos(std::min(1.0, cosAngle))));
        }
      }
      INFO("camera " << ci << " gradient " << static_cast<int>(gradient) << ": worst " << worstMm
                     << " mm, " << worstDeg << " deg");
      CHECK(hitCount > 400);
      CHECK(worstMm <= 0.5 * 0.8); // half the smallest voxel
      CHECK(worstDeg < 1.0);
    }
  }
}

TEST_CASE("DVR of a uniform slab follows Beer-Lambert, with and without pre-integration", "[gl]") {
  GlContext context;
  // 40 mm of constant material: transmittance (1 − α₀)^(40 mm / 1 mm).
  const auto instance = volumeOf({16, 16, 40}, {1, 1, 1}, [](const glm::dvec3&) { return 0.6f; });
  VolumeRaycaster raycaster;
  raycaster.setVolume(instance);
  const glm::dvec3 colour(0.2, 0.8, 0.4);
  RaycastOptions options;
  options.mode = CompositingMode::Dvr;
  options.lighting.enabled = false;
  options.stepVoxels = 0.8; // 50 samples: opacity correction is exercised
  options.earlyTerminationAlpha = 0.999;
  const int n = 16;
  auto check = [&](double alpha0, double expectedOpacity) {
    const ImageF image =
        renderVolumeCamera(raycaster, orthoCamera(12.0), n, n, ColourFormat::Rgba32F, kTransparent);
    for (int y = 0; y < n; ++y) {
      for (int x = 0; x < n; ++x) {
        INFO("alpha0 " << alpha0 << " pixel " << x << ", " << y);
        REQUIRE(image.at(x, y, 3) == Approx(expectedOpacity).margin(1e-4));
        for (int c = 0; c < 3; ++c) {
          REQUIRE(image.at(x, y, c) == Approx(colour[c] * expectedOpacity).margin(1e-4));
        }
      }
    }
  };
  for (const Classification classification :
       {Classification::PostClassified, Classification::PreIntegrated}) {
    options.classification = classification;
    raycaster.setOptions(options);
    raycaster.setTransferFunction(constantFunction({colour, 0.05}));
    check(0.05, 1.0 - std::pow(0.95, 40.0));
  }
  // Early termination: with α₀ = 0.2 per mm and samples 1 mm apart the ray stops at the first
  // sample whose accumulated opacity 1 − 0.8^k reaches 0.95, k = 14.
  options.classification = Classification::PostClassified;
  options.stepVoxels = 1.0;
  options.earlyTerminationAlpha = 0.95;
  raycaster.setOptions(options);
  raycaster.setTransferFunction(constantFunction({colour, 0.2}));
  check(0.2, 1.0 - std::pow(0.8, 14.0));
}

TEST_CASE("X-ray of the Marschner-Lobb signal at 41^3 matches its analytic line integral", "[gl]") {
  GlContext context;
  // ML (Marschner & Lobb 1994), fM = 6, α = 0.25, on [−1, 1]³ sampled at 41³ points that are
  // the voxel centres: 1 unit = 20 voxels = 20 mm.
  const double alpha = 0.25;
  const double fM = 6.0;
  const double pi = glm::pi<double>();
  auto ml = [&](double x, double y, double z) {
    const double r = std::sqrt(x * x + y * y);
    const double rho = std::cos(2.0 * pi * fM * std::cos(pi * r / 2.0));
    return (1.0 - std::sin(pi * z / 2.0) + alpha * (1.0 + rho)) / (2.0 * (1.0 + alpha));
  };
  const double unitMm = 20.0;
  const auto instance = volumeOf({41, 41, 41}, {1, 1, 1}, [&](const glm::dvec3& p) {
    return static_cast<float>(ml(p.x / unitMm, p.y / unitMm, p.z / unitMm));
  });
  VolumeRaycaster raycaster;
  raycaster.setVolume(instance);
  RaycastOptions options;
  options.mode = CompositingMode::XRay;
  options.classification = Classification::WhiteTimesValue;
  options.xrayScalePerMm = 1.0 / unitMm; // integral in ML units
  options.stepVoxels = 0.125;
  raycaster.setOptions(options);
  const int n = 64;
  const double windowMm = 41.0;
  const ImageF image = renderVolumeCamera(raycaster, orthoCamera(windowMm), n, n,
                                          ColourFormat::Rgba32F, kTransparent);
  // The box spans half a voxel beyond the outer samples, where the texture clamps to them.
  const double h = 1.0 / unitMm; // voxel size in ML units
  auto lineIntegral = [&](double x, double y) {
    constexpr int kSteps = 4000;
    double sum = 0.0;
    const double z0 = -1.0 - h / 2;
    const double length = 2.0 + h;
    for (int k = 0; k < kSteps; ++k) {
      const double z = std::clamp(z0 + length * (k + 0.5) / kSteps, -1.0, 1.0);
      sum += ml(x, y, z);
    }
    return sum * length / kSteps;
  };
  // Bilinear reconstruction across x, y errs by at most h²/8 (max|g_xx| + max|g_yy|) over the
  // cell (the tensor-product interpolation bound), g the line integral; estimated on a 5 × 5
  // grid of the cell with second differences. Along z the sum is a fine quadrature of the
  // reconstruction (the 0.005 allowance covers it and float rounding).
  auto bound = [&](double x, double y) {
    const double cx = (std::floor(x / h - 0.5) + 0.5) * h; // cell corner (voxel centre)
    const double cy = (std::floor(y / h - 0.5) + 0.5) * h;
    const double e = h / 8;
    double gxx = 0.0;
    double gyy = 0.0;
    for (int i = 0; i <= 4; ++i) {
      for (int j = 0; j <= 4; ++j) {
        const double px = cx + h * i / 4;
        const double py = cy + h * j / 4;
        const double g = lineIntegral(px, py);
        gxx = std::max(gxx, std::abs(lineIntegral(px + e, py) - 2 * g + lineIntegral(px - e, py)) /
                                (e * e));
        gyy = std::max(gyy, std::abs(lineIntegral(px, py + e) - 2 * g + lineIntegral(px, py - e)) /
                                (e * e));
      }
    }
    return h * h / 8.0 * (gxx + gyy) + 0.005;
  };
  int checked = 0;
  double worstRatio = 0.0;
  for (int y = 2; y < n - 2; y += 3) {
    for (int x = 2; x < n - 2; x += 3) {
      const glm::dvec2 p = pixelMm(x, y, n, windowMm) / unitMm;
      if (std::abs(p.x) > 0.95 || std::abs(p.y) > 0.95) {
        continue;
      }
      const double expected = lineIntegral(p.x, p.y);
      const double tolerance = bound(p.x, p.y);
      const double error = std::abs(image.at(x, y, 0) - expected);
      worstRatio = std::max(worstRatio, error / tolerance);
      INFO("pixel " << x << ", " << y << " at " << p.x << ", " << p.y << ": " << image.at(x, y, 0)
                    << " vs " << expected << " (bound " << tolerance << ")");
      REQUIRE(error <= tolerance);
      ++checked;
    }
  }
  INFO("worst error / bound " << worstRatio);
  CHECK(checked > 300);
}

TEST_CASE("a bright voxel behind the light field screen shows the parallax of its depth", "[gl]") {
  GlContext context;
  const protocols::DisplayDescription description =
      protocols::loadDisplay(DEPTHCUE_SOURCE_DIR "/protocols/displays/holovizio-96.xml");
  const auto& display = *description.lightField();
  const glm::dvec3 point(10.0, -8.0, -60.0);
  VolumeRaycaster raycaster;
  raycaster.setVolume(gaussianBlob(9, 1.5, point));
  raycaster.setOptions(whiteOptions(CompositingMode::Mip));
  VolumeLightFieldRenderer renderer(display);
  const LightFieldFrame frame = renderer.render(raycaster, {});
  REQUIRE(frame.views.size() == 96);
  SimulatorOptions sim;
  sim.widthPx = 500;
  sim.heightPx = 400;
  const double pixelMm = display.screenWidthMm / sim.widthPx;
  auto seen = [&](const glm::dvec3& eye) {
    const glm::dvec2 c =
        brightCentroid(simulateLightFieldView(display, frame.views, eye, sim), 0.1);
    return simulatedPixelCentreMm(display, sim, c.x, c.y);
  };
  // Where the line from the eye to the point crosses the screen; vertically the display
  // follows its design viewer, whatever the eye's height.
  auto expectedX = [&](const glm::dvec3& eye) {
    return eye.x + (point.x - eye.x) * eye.z / (eye.z - point.z);
  };
  const double vy = display.viewer.yMm;
  const double vz = display.viewer.zMm;
  const double expectedY = vy + (point.y - vy) * vz / (vz - point.z);
  const glm::dvec3 left(-120.0, 0.0, vz);
  const glm::dvec3 right(120.0, 0.0, vz);
  const glm::dvec2 seenLeft = seen(left);
  const glm::dvec2 seenRight = seen(right);
  INFO("left " << seenLeft.x << ", " << seenLeft.y << " right " << seenRight.x << ", "
               << seenRight.y << " expected x " << expectedX(left) << " / " << expectedX(right)
               << ", y " << expectedY);
  CHECK(std::abs(seenLeft.x - expectedX(left)) < 2.0 * pixelMm);
  CHECK(std::abs(seenRight.x - expectedX(right)) < 2.0 * pixelMm);
  // Behind the screen: uncrossed parallax, the right eye sees the point further right.
  const double parallax = expectedX(right) - expectedX(left);
  REQUIRE(parallax > 10.0);
  CHECK(std::abs((seenRight.x - seenLeft.x) - parallax) < pixelMm);
  CHECK(std::abs(seenLeft.y - expectedY) < 2.0 * pixelMm);
}

TEST_CASE("jittered renders are reproducible per seed and differ between seeds", "[gl]") {
  GlContext context;
  const auto instance = volumeOf({24, 24, 24}, {1, 1, 1}, [](const glm::dvec3& p) {
    return static_cast<float>(0.5 + 0.5 * std::sin(p.x * 0.9) * std::cos(p.y * 0.7 + p.z));
  });
  VolumeRaycaster raycaster;
  raycaster.setVolume(instance);
  RaycastOptions options;
  options.mode = CompositingMode::Dvr;
  options.stepVoxels = 2.0;
  options.jitter = true;
  raycaster.setTransferFunction(constantFunction({1.0, 0.5, 0.2, 0.1}));
  auto render = [&](std::uint64_t seed) {
    options.jitterSeed = seed;
    raycaster.setOptions(options);
    return renderVolumeCamera(raycaster, orthoCamera(24.0), 32, 32, ColourFormat::Rgba32F,
                              kTransparent);
  };
  const ImageF a = render(11);
  const ImageF b = render(12);
  const ImageF again = render(11);
  CHECK(imagesMatch(again, a, "raycast-jitter-same-seed"));
  CHECK(a.pixels != b.pixels);
}

TEST_CASE("ray-casting options out of range are rejected with the field named") {
  RaycastOptions options;
  options.stepVoxels = 0.0;
  CHECK_THROWS_WITH(validateRaycastOptions(options), "ray casting: step 0 voxels must be > 0");
  options = {};
  options.earlyTerminationAlpha = 1.5;
  CHECK_THROWS_WITH(validateRaycastOptions(options),
                    "ray casting: early termination opacity 1.5 must be in (0, 1]");
  options = {};
  options.mode = CompositingMode::Mip;
  options.classification = Classification::PreIntegrated;
  CHECK_THROWS_WITH(validateRaycastOptions(options),
                    "ray casting: mode 'mip' has no pre-integrated classification (use "
                    "post-classification or white x value)");
  CHECK(parseCompositingMode("dvr-iso-if") == CompositingMode::DvrIsoIfClause);
  CHECK_FALSE(parseCompositingMode("dvr+iso").has_value());
  const RaycastOptions lod = interactiveLevelOfDetail(RaycastOptions{}, 2);
  CHECK(lod.stepVoxels == 2.0);
  CHECK(lod.mipLevel == 1);
  CHECK(lod.resolutionScale == 0.5);
}

TEST_CASE("a 16-bit volume keeps its large transfer table after its gradients are uploaded",
          "[gl]") {
  GlContext context;
  stimuli::VolumeInstance instance;
  instance.volume.dims = {8, 8, 8};
  instance.volume.voxels = std::vector<std::uint16_t>(512, 30000);
  VolumeRaycaster raycaster;
  raycaster.setVolume(instance);
  RaycastOptions options;
  options.mode = CompositingMode::Dvr;
  options.lighting.enabled = true; // shaded DVR: precomputed gradients are uploaded
  options.gradient = GradientSource::Precomputed;
  raycaster.setOptions(options);
  raycaster.setTransferFunction(constantFunction({1.0, 1.0, 1.0, 0.5}));
  CHECK(raycaster.transferTableEntries() == 4096);
  raycaster.prepare(); // uploads the gradients and releases the CPU copy of the voxels
  raycaster.setTransferFunction(constantFunction({1.0, 0.0, 0.0, 0.5}));
  CHECK(raycaster.transferTableEntries() == 4096);
  // And an 8-bit volume set afterwards gets the 256-entry table.
  instance.volume.voxels = std::vector<std::uint8_t>(512, 100);
  raycaster.setVolume(instance);
  CHECK(raycaster.transferTableEntries() == 256);
}

TEST_CASE("pre-integrated DVR of a ramp slab matches the segment model integrated numerically",
          "[gl]") {
  GlContext context;
  // Values rise with depth, from 0.2 at the front voxel centres (z = 19.5 mm) to 0.8 at the
  // back ones (z = -19.5 mm), constant beyond them (the texture's clamped edge): every segment
  // but the first has front value f != back value b.
  const auto value = [](double z) { return std::clamp(0.2 + 0.6 * (19.5 - z) / 39.0, 0.2, 0.8); };
  const auto instance = volumeOf(
      {8, 8, 40}, {1, 1, 1}, [&](const glm::dvec3& p) { return static_cast<float>(value(p.z)); });
  // Colour (s, 1 - s, 0.5), opacity 0.1 s per mm: both vary along every segment.
  TransferFunction ramp;
  ramp.points = {{0.0, {0.0, 1.0, 0.5, 0.0}}, {1.0, {1.0, 0.0, 0.5, 0.1}}};
  const auto colourOf = [](double s) { return glm::dvec3(s, 1.0 - s, 0.5); };
  const auto tauOf = [](double s) { return -std::log(1.0 - 0.1 * s); };
  const double stepMm = 0.7; // 40 / 0.7 is not an integer: the sample count is unambiguous
  // The model of preintegration.hpp for one segment of stepMm reference lengths, integrated by
  // Simpson's rule on the continuous function (not on any table): α = 1 − exp(−d ∫τ),
  // colour = α ∫cτ / ∫τ (no attenuation inside the segment).
  const auto segment = [&](double f, double b) {
    const int m = 400;
    double integralTau = 0.0;
    glm::dvec3 integralTauColour(0.0);
    for (int i = 0; i <= m; ++i) {
      const double w = (i == 0 || i == m) ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0);
      const double s = f + (b - f) * i / m;
      integralTau += w * tauOf(s);
      integralTauColour += w * tauOf(s) * colourOf(s);
    }
    integralTau /= 3.0 * m;
    integralTauColour /= 3.0 * m;
    const double alpha = 1.0 - std::exp(-stepMm * integralTau);
    return glm::dvec4(integralTauColour / integralTau * alpha, alpha);
  };
  // The ray caster's segments: samples from the front face (z = 20) every stepMm while inside
  // the box; the first sample is a segment with f = b, each later one runs from the previous
  // sample's value to its own. Front-to-back compositing of premultiplied segments.
  glm::dvec4 expected(0.0);
  const int samples = static_cast<int>(std::ceil(40.0 / stepMm));
  double previous = value(20.0);
  for (int k = 0; k < samples; ++k) {
    const double v = value(20.0 - k * stepMm);
    expected += (1.0 - expected.a) * segment(previous, v);
    previous = v;
  }
  REQUIRE(expected.a > 0.5); // a substantial, far from saturated accumulation

  VolumeRaycaster raycaster;
  raycaster.setVolume(instance);
  raycaster.setTransferFunction(ramp);
  RaycastOptions options;
  options.mode = CompositingMode::Dvr;
  options.classification = Classification::PreIntegrated;
  options.lighting.enabled = false;
  options.stepVoxels = stepMm;
  options.earlyTerminationAlpha = 1.0;
  raycaster.setOptions(options);
  const int n = 8;
  const ImageF image =
      renderVolumeCamera(raycaster, orthoCamera(6.0), n, n, ColourFormat::Rgba32F, kTransparent);
  for (int y = 0; y < n; ++y) {
    for (int x = 0; x < n; ++x) {
      INFO("pixel " << x << ", " << y);
      REQUIRE(image.at(x, y, 3) == Approx(expected.a).margin(1e-3));
      for (int c = 0; c < 3; ++c) {
        REQUIRE(image.at(x, y, c) == Approx(expected[c]).margin(1e-3));
      }
    }
  }
}

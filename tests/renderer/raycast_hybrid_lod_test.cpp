// The DVR + ISO hybrid (both of the study's variants), the interactive level of detail and
// empty-space skipping at coarser mip levels, held to analytic references.
#include "depthcue/renderer/framebuffer.hpp"
#include "depthcue/renderer/gl_context.hpp"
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

TEST_CASE("DVR + ISO composites Beer-Lambert in front of a shaded iso crossing, in both variants",
          "[gl]") {
  GlContext context;
  // A ramp along the view direction: v = d / 50 at depth d mm behind the front face (z = +24),
  // so the value rises with depth, 0.01 per half-millimetre step. Voxel centres lie at
  // d = 0.5 … 47.5; in front of the first one the texture clamps (v = 0.01).
  const double depthMm = 48.0;
  const double gradientPerMm = 1.0 / 50.0;
  const auto instance = volumeOf({8, 8, 48}, {1, 1, 1}, [&](const glm::dvec3& p) {
    return static_cast<float>((depthMm / 2 - p.z) * gradientPerMm);
  });
  // Transfer function: colour c1 at opacity α1 per mm below t1, clear from just above t1 to
  // just below the iso value t2, opaque c2 from there on. Every threshold lies between two
  // consecutive sample values (samples at d = 0, 0.5, 1, …: values 0.01 k), so no sample falls
  // on a table transition: the DVR part stops before the sample of value 0.21, and the first
  // sample with opacity after it is the first beyond the iso value (0.61).
  const double t1 = 0.205;
  const double t2 = 0.606;
  const double alpha1 = 0.05;
  const glm::dvec3 c1(0.8, 0.4, 0.1);
  const glm::dvec3 c2(0.2, 0.5, 0.7);
  TransferFunction f;
  f.points = {{0.0, {c1, alpha1}}, {0.2025, {c1, alpha1}}, {0.2075, {c1, 0.0}},
              {0.6025, {c2, 0.0}}, {0.6035, {c2, 1.0}},    {1.0, {c2, 1.0}}};
  VolumeRaycaster raycaster;
  raycaster.setVolume(instance);
  raycaster.setTransferFunction(f);
  RaycastOptions options;
  options.isoValue = t2;
  options.stepVoxels = 0.5;
  options.lighting.enabled = true; // default Blinn-Phong: ka 0.3, kd 0.6, ks 0.3
  const double ka = options.lighting.ambient;
  const double kd = options.lighting.diffuse;
  const double ks = options.lighting.specular;
  const double hMm = 0.5;
  // Closed form. The ramp's gradient is along the ray, so the headlight meets the surface head
  // on (N·L = N·H = 1) and a shaded premultiplied sample (c α, α) becomes
  // (c (ka + kd) + ks α, α). The DVR part is Beer-Lambert from the entry to the depth
  // d1 = t1 / g where the ramp reaches t1: A = 1 − (1 − α1)^(d1 / 1 mm). The iso part is the
  // opaque c2 at the refined crossing (value t2), shaded, behind it: (1 − A) (c2 (ka + kd) + ks).
  // Every-step variant: the samples in front are searched too, found no crossing, stay where
  // they are (a rising ramp: the current sample is the closer one) and are shaded.
  // If-clause variant: those samples lie below the iso value, so they are plain, unshaded DVR.
  // Tolerance: the renderer composites K samples, each opacity-corrected to one step h, i.e.
  // exactly A(K h) where K is the number of samples in front of d1; the lattice puts K h in
  // [d1, d1 + h) (in (d1 − h, d1 + h) for any lattice phase), so the opacity in front, A_r,
  // differs from the closed form A by at most δ = max(A(d1 + h) − A, A − A(d1 − h)). The
  // composite is F A_r + I (1 − A_r) (F: front colour per unit opacity, I: the shaded iso
  // colour), so each channel errs by |F − I| δ; the total alpha is 1 either way. 1e-4 covers
  // float rounding and the table's interpolation (the samples sit in its constant stretches).
  const double d1 = t1 / gradientPerMm;
  auto beerLambert = [&](double lengthMm) { return 1.0 - std::pow(1.0 - alpha1, lengthMm); };
  const double a = beerLambert(d1);
  const double delta = std::max(beerLambert(d1 + hMm) - a, a - beerLambert(d1 - hMm));
  const glm::dvec3 isoColour = c2 * (ka + kd) + ks;
  struct Variant {
    CompositingMode mode;
    glm::dvec3 frontColour; // colour per unit opacity of the DVR part
  };
  const Variant variants[] = {{CompositingMode::DvrIsoEveryStep, c1 * (ka + kd) + ks},
                              {CompositingMode::DvrIsoIfClause, c1}};
  glm::dvec3 seen[2];
  glm::dvec3 tolerance[2];
  for (int vi = 0; vi < 2; ++vi) {
    const Variant& variant = variants[vi];
    options.mode = variant.mode;
    for (const GradientSource gradient :
         {GradientSource::Precomputed, GradientSource::ShaderValue}) {
      for (const bool skipping : {true, false}) {
        options.gradient = gradient;
        options.emptySpaceSkipping = skipping;
        raycaster.setOptions(options);
        const int n = 16;
        const ImageF image = renderVolumeCamera(raycaster, orthoCamera(6.0), n, n,
                                                ColourFormat::Rgba32F, kTransparent);
        const glm::dvec3 expected = variant.frontColour * a + (1.0 - a) * isoColour;
        tolerance[vi] = glm::abs(variant.frontColour - isoColour) * delta + 1e-4;
        for (int y = 0; y < n; ++y) {
          for (int x = 0; x < n; ++x) {
            INFO("mode " << compositingModeName(variant.mode) << " gradient "
                         << static_cast<int>(gradient) << " skipping " << skipping << " pixel " << x
                         << ", " << y);
            REQUIRE(image.at(x, y, 3) == Approx(1.0).margin(1e-4));
            for (int c = 0; c < 3; ++c) {
              REQUIRE(image.at(x, y, c) == Approx(expected[c]).margin(tolerance[vi][c]));
            }
          }
        }
        seen[vi] = glm::dvec3(image.at(5, 5, 0), image.at(5, 5, 1), image.at(5, 5, 2));
      }
    }
  }
  // The variants differ by the front part's shading (ka + kd − 1) c1 + ks, times A, by more
  // than both tolerances together in every channel: neither variant can pass for the other.
  for (int c = 0; c < 3; ++c) {
    INFO("channel " << c);
    CHECK(std::abs(seen[0][c] - seen[1][c]) > tolerance[0][c] + tolerance[1][c]);
  }

  // The hybrid has no hit output (RaycastOutput is the iso mode's); its crossing is the iso
  // mode's refineCrossing(), so the crossing depth is checked there on the same ramp:
  // z = +24 − t2 / g, within half a voxel.
  options.mode = CompositingMode::Iso;
  options.output = RaycastOutput::FirstHitPositionMm;
  raycaster.setOptions(options);
  const ImageF hits =
      renderVolumeCamera(raycaster, orthoCamera(6.0), 8, 8, ColourFormat::Rgba32F, kTransparent);
  const double zIso = depthMm / 2 - t2 / gradientPerMm;
  for (int y = 0; y < 8; ++y) {
    for (int x = 0; x < 8; ++x) {
      INFO("pixel " << x << ", " << y);
      REQUIRE(hits.at(x, y, 3) == 1.0f);
      REQUIRE(std::abs(hits.at(x, y, 2) - zIso) <= 0.5);
    }
  }
}

TEST_CASE("the interactive level of detail fills the requested viewport and approximates the "
          "full-quality X-ray of a sphere",
          "[gl]") {
  GlContext context;
  const double radius = 18.0;
  VolumeRaycaster raycaster;
  raycaster.setVolume(rampSphere(radius));
  // Pixel = ∫ value dt in mm: chords far above 1.
  RaycastOptions full = whiteOptions(CompositingMode::XRay);
  // A step that does not divide the voxel: along an axis-aligned ray the trilinear field is
  // piecewise linear between voxel-centre planes, and a step that divides the voxel integrates
  // it exactly whatever its size (the per-piece errors telescope to the field's end values,
  // 0), which would hide the level of detail's step.
  full.stepVoxels = 0.3;
  const RaycastOptions lod = interactiveLevelOfDetail(full, 2);
  REQUIRE(lod.stepVoxels == Approx(0.6));
  REQUIRE(lod.mipLevel == 1);
  REQUIRE(lod.resolutionScale == 0.5);

  // Drawn into a 64 × 64 viewport inside a larger float target cleared to a marker: the
  // reduced view must be scaled up to exactly that rectangle.
  const int n = 64;
  const int offsetX = 8;
  const int offsetY = 12; // GL rows from the bottom
  const int size = 80;
  const double windowMm = 48.0;
  const glm::vec4 marker(0.25f, 0.5f, 0.75f, 0.125f);
  auto render = [&](const RaycastOptions& options) {
    raycaster.setOptions(options);
    Framebuffer target(size, size, ColourFormat::Rgba32F);
    target.bind();
    glClearColor(marker.r, marker.g, marker.b, marker.a);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    raycaster.drawCamera(orthoCamera(windowMm), {offsetX, offsetY, n, n}, kTransparent);
    GlContext::checkErrors("level of detail test");
    return target.readRgbaFloat();
  };
  const ImageF fullImage = render(full);
  const ImageF lodImage = render(lod);
  REQUIRE(lodImage.width == size);
  REQUIRE(lodImage.height == size);
  const int top = size - offsetY - n; // first image row (top-down) of the viewport
  auto inside = [&](int x, int y) {
    return x >= offsetX && x < offsetX + n && y >= top && y < top + n;
  };
  // Outside the viewport nothing is touched; inside, every pixel is written (alpha 1 from the
  // X-ray shader, or the transparent background where a ray misses the box).
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      INFO("pixel " << x << ", " << y);
      if (inside(x, y)) {
        REQUIRE(lodImage.at(x, y, 3) != marker.a);
      } else {
        for (int c = 0; c < 4; ++c) {
          REQUIRE(lodImage.at(x, y, c) == marker[c]);
        }
      }
    }
  }
  // Bound on |LOD − chord| at a pixel at distance ρ from the axis (pixels with ρ ≤ 10 mm, where
  // the chord g(ρ) = 2 √(R² − ρ²) is smooth; |g''| and |g'/ρ| are at most
  // κ(ρ) = 2 R² / (R² − ρ²)^(3/2), which bounds |g_xx| and |g_yy|):
  //  - step h = 0.6 mm: the sampled field along the ray rises from 0 to at most 1 and falls
  //    back (total variation ≤ 2), so the Riemann sum errs by at most 2 h = 1.2 mm;
  //  - mip level 1: 2-voxel box averages (variance 1/3 mm² per axis: ≤ ½ · ⅓ · 2κ) then
  //    linear interpolation on the 2 mm grid (≤ 2²/8 · 2κ) of the line integral, κ taken
  //    2 mm + one coarse pixel further out;
  //  - half resolution: the blit's bilinear interpolation of the 32² image, pixels H = 1.5 mm
  //    apart, errs by at most H²/8 · 2κ;
  //  - the level-0 surface ramp (two crossings of a one-voxel kink): 0.25 mm, as the
  //    full-quality render's own check allows.
  auto kappa = [&](double rho) {
    const double q = radius * radius - rho * rho;
    return 2.0 * radius * radius / (q * std::sqrt(q));
  };
  const double coarsePixelMm = windowMm / (n / 2);
  int checked = 0;
  double largestDifference = 0.0;
  for (int y = 0; y < n; ++y) {
    for (int x = 0; x < n; ++x) {
      const double rho = glm::length(pixelMm(x, y, n, windowMm));
      if (rho > 10.0) {
        continue;
      }
      const double chord = 2.0 * std::sqrt(radius * radius - rho * rho);
      const double k = kappa(rho + 2.0 + coarsePixelMm);
      const double bound =
          2.0 * 0.6 + (1.0 / 3.0 + 1.0) * k + coarsePixelMm * coarsePixelMm / 8.0 * 2.0 * k + 0.25;
      const float lodValue = lodImage.at(offsetX + x, top + y, 0);
      const float fullValue = fullImage.at(offsetX + x, top + y, 0);
      INFO("pixel " << x << ", " << y << " rho " << rho << ": LOD " << lodValue << ", full "
                    << fullValue << ", chord " << chord << " (bound " << bound << ")");
      REQUIRE(std::abs(lodValue - chord) <= bound);
      // The full render meets the tighter bound of its own step (2 · 0.3 mm) and the ramp.
      REQUIRE(std::abs(fullValue - chord) <= 2.0 * 0.3 + 0.25);
      largestDifference =
          std::max(largestDifference, static_cast<double>(std::abs(lodValue - fullValue)));
      ++checked;
    }
  }
  CHECK(checked > 500);
  // Each part of the level of detail changes the image: with any of them ignored, the render
  // would equal the full-quality one bit for bit.
  CHECK(largestDifference > 0.01);
  for (int part = 0; part < 3; ++part) {
    RaycastOptions one = full;
    one.stepVoxels = part == 0 ? lod.stepVoxels : full.stepVoxels;
    one.mipLevel = part == 1 ? lod.mipLevel : full.mipLevel;
    one.resolutionScale = part == 2 ? lod.resolutionScale : full.resolutionScale;
    const ImageF image = render(one);
    double difference = 0.0;
    for (int y = 0; y < size; ++y) {
      for (int x = 0; x < size; ++x) {
        difference = std::max(
            difference, static_cast<double>(std::abs(image.at(x, y, 0) - fullImage.at(x, y, 0))));
      }
    }
    INFO("part " << part << " (0 step, 1 mip level, 2 resolution): " << difference);
    CHECK(difference > 0.01);
  }
}

TEST_CASE("empty-space skipping at a coarser mip level keeps a thin feature's blur in the next "
          "cell",
          "[gl]") {
  GlContext context;
  // A one-voxel sheet of value 1 at z voxel 14 of 32 (in macro cell 1, voxels 8–15). At mip
  // level 1 it is averaged into texel 7 (voxels 14–15, value ½), whose linear interpolation
  // reaches from voxel coordinate 13 to 17: a millimetre into cell 2 (voxels 16–23), whose
  // level-0 range with a one-voxel border (voxels 15–24) is all zero. Skipping that cell would
  // lose ∫ of the hat over [16, 17] = 1/8 of the sheet's line integral (1 mm).
  const auto instance = volumeOf({16, 16, 32}, {1, 1, 1}, [](const glm::dvec3& p) {
    return std::abs(p.z - (14.5 - 16.0)) < 0.25 ? 1.0f : 0.0f;
  });
  VolumeRaycaster raycaster;
  raycaster.setVolume(instance);
  RaycastOptions options = whiteOptions(CompositingMode::XRay);
  for (const int level : {0, 1}) {
    options.mipLevel = level;
    ImageF images[2];
    for (const bool skipping : {false, true}) {
      options.emptySpaceSkipping = skipping;
      raycaster.setOptions(options);
      images[skipping ? 1 : 0] = renderVolumeCamera(raycaster, orthoCamera(12.0), 8, 8,
                                                    ColourFormat::Rgba32F, kTransparent);
    }
    for (int y = 0; y < 8; ++y) {
      for (int x = 0; x < 8; ++x) {
        INFO("level " << level << " pixel " << x << ", " << y);
        // Line integral 1 mm (the box filter and linear interpolation keep the sheet's mass);
        // the Riemann sum of a field rising to at most 1 and falling again errs by ≤ 2 h.
        REQUIRE(images[0].at(x, y, 0) == Approx(1.0).margin(2.0 * 0.25));
        // Skipping is exact: the same lattice, only samples that are zero left out.
        REQUIRE(images[1].at(x, y, 0) == Approx(images[0].at(x, y, 0)).margin(1e-4));
      }
    }
  }
}

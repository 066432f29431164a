#pragma once

// The test volumes and options that several ray-casting tests share (raycast_test.cpp,
// raycast_skipping_test.cpp, raycast_hybrid_lod_test.cpp), and the brightness centroid the
// parallax tests measure; the general fixtures are in tests/support/raycast_fixtures.hpp.

#include "depthcue/renderer/image.hpp"
#include "depthcue/renderer/raycast_options.hpp"
#include "raycast_fixtures.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <glm/glm.hpp>

namespace depthcue::test {

// Pixel = value (white × value, no transfer function) in `mode`, a quarter-voxel step and,
// for the X-ray, pixel = ∫ value dt in mm.
inline renderer::RaycastOptions whiteOptions(renderer::CompositingMode mode) {
  renderer::RaycastOptions options;
  options.mode = mode;
  options.classification = renderer::Classification::WhiteTimesValue;
  options.stepVoxels = 0.25;
  if (mode == renderer::CompositingMode::XRay) {
    options.xrayScalePerMm = 1.0;
  }
  return options;
}

// 48³ voxels of 1 mm: value 1 inside the sphere of `radiusMm`, 0 outside, with a one-voxel
// linear ramp across the surface so the trilinear reconstruction has its 0.5 level on the
// sphere (and mip level 1 is 24³ of exact 2 × 2 × 2 averages).
inline stimuli::VolumeInstance rampSphere(double radiusMm) {
  return volumeOf({48, 48, 48}, {1, 1, 1}, [radiusMm](const glm::dvec3& p) {
    return static_cast<float>(std::clamp(radiusMm - glm::length(p) + 0.5, 0.0, 1.0));
  });
}

// A Gaussian blob of standard deviation `sigmaMm` in `n`³ voxels of 1.5 mm, centred at
// `centreMm`: the bright point of the parallax tests.
inline stimuli::VolumeInstance gaussianBlob(unsigned n, double sigmaMm,
                                            const glm::dvec3& centreMm) {
  auto instance = volumeOf({n, n, n}, {1.5, 1.5, 1.5}, [sigmaMm](const glm::dvec3& p) {
    return static_cast<float>(std::exp(-0.5 * glm::dot(p, p) / (sigmaMm * sigmaMm)));
  });
  instance.centreMm = centreMm;
  return instance;
}

// The weighted mean pixel index (x, y) of channel 0 over the pixels weighing at least
// `minWeight`, which must include some.
template <typename T>
glm::dvec2 brightCentroid(const renderer::Image<T>& image, double minWeight) {
  double sum = 0.0;
  glm::dvec2 s(0.0);
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const double w = image.at(x, y, 0);
      if (w >= minWeight) {
        sum += w;
        s += w * glm::dvec2(x, y);
      }
    }
  }
  REQUIRE(sum > 0.0);
  return s / sum;
}

} // namespace depthcue::test

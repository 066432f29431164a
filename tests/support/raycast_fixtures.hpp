#pragma once

// Volumes, cameras and pixel positions shared by the ray-casting tests (tests/renderer/
// raycast*_test.cpp): analytic volumes sampled at voxel centres and an orthographic camera
// whose pixels map to known world positions.

#include "depthcue/renderer/monitor_camera.hpp"
#include "depthcue/renderer/volume_raycaster.hpp"
#include "depthcue/stimuli/scene.hpp"

#include <functional>
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <utility>
#include <vector>

namespace depthcue::test {

// A float volume of `dims` voxels of `spacingMm`, centred on the origin, with values
// f(position of the voxel centre in mm).
inline stimuli::VolumeInstance volumeOf(glm::uvec3 dims, glm::dvec3 spacingMm,
                                        const std::function<float(const glm::dvec3&)>& f) {
  stimuli::VolumeInstance instance;
  instance.volume.dims = dims;
  instance.volume.spacingMm = spacingMm;
  std::vector<float> voxels(instance.volume.voxelCount());
  std::size_t i = 0;
  for (unsigned z = 0; z < dims.z; ++z) {
    for (unsigned y = 0; y < dims.y; ++y) {
      for (unsigned x = 0; x < dims.x; ++x, ++i) {
        const glm::dvec3 p = (glm::dvec3(x, y, z) + 0.5 - glm::dvec3(dims) * 0.5) * spacingMm;
        voxels[i] = f(p);
      }
    }
  }
  instance.volume.voxels = std::move(voxels);
  return instance;
}

// An orthographic camera looking down −z at a square window of `sizeMm` centred on (cx, cy).
inline renderer::CameraMatrices orthoCamera(double sizeMm, double cx = 0.0, double cy = 0.0) {
  renderer::CameraMatrices c;
  c.eyeMm = {cx, cy, 500.0};
  c.view = glm::lookAt(c.eyeMm, glm::dvec3(cx, cy, 0.0), glm::dvec3(0.0, 1.0, 0.0));
  c.projection = glm::ortho(-sizeMm / 2, sizeMm / 2, -sizeMm / 2, sizeMm / 2, 1.0, 1000.0);
  return c;
}

// World (x, y) of pixel (px, py) of an n × n image of the orthographic window (row 0 on top).
inline glm::dvec2 pixelMm(int px, int py, int n, double sizeMm) {
  return {-sizeMm / 2 + (px + 0.5) * sizeMm / n, sizeMm / 2 - (py + 0.5) * sizeMm / n};
}

// A fully transparent background at time 0: the ray's own colour and opacity stay in the target.
inline constexpr renderer::VolumeFrame kTransparent{0.0, {0.0f, 0.0f, 0.0f, 0.0f}};

} // namespace depthcue::test

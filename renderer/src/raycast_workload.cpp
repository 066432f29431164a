#include "depthcue/renderer/raycast_workload.hpp"

#include "depthcue/renderer/light_field_projection.hpp"
#include "depthcue/renderer/volume_raycaster.hpp"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace depthcue::renderer {

namespace {

void countRay(RayWorkload& workload, double chordMm, double stepMm) {
  workload.rays += 1.0;
  if (chordMm > 0.0) {
    workload.boxRays += 1.0;
    workload.nominalSamples += std::ceil(chordMm / stepMm);
  }
}

} // namespace

double boxChordMm(const glm::dmat4& worldToBox, const glm::dvec3& originMm,
                  const glm::dvec3& direction, double tMin, double tMax) {
  const glm::dvec3 ob(worldToBox * glm::dvec4(originMm, 1.0));
  const glm::dvec3 db(glm::dmat3(worldToBox) * direction);
  double t0 = tMin;
  double t1 = tMax;
  for (int a = 0; a < 3; ++a) {
    if (std::abs(db[a]) < 1e-300) {
      if (ob[a] < 0.0 || ob[a] > 1.0) {
        return 0.0;
      }
      continue;
    }
    double ta = -ob[a] / db[a];
    double tb = (1.0 - ob[a]) / db[a];
    if (ta > tb) {
      std::swap(ta, tb);
    }
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  return t1 > t0 ? t1 - t0 : 0.0;
}

RayWorkload monitorRayWorkload(const CameraMatrices& camera, int widthPx, int heightPx,
                               const stimuli::VolumeInstance& instance, double stepMm) {
  RayWorkload workload;
  const glm::dmat4 worldToBox = glm::inverse(volumeBoxToWorld(instance, 0.0));
  const glm::dmat4 inv = glm::inverse(camera.projection * camera.view);
  for (int py = 0; py < heightPx; ++py) {
    for (int px = 0; px < widthPx; ++px) {
      const glm::dvec2 ndc((px + 0.5) / widthPx * 2.0 - 1.0, (py + 0.5) / heightPx * 2.0 - 1.0);
      const glm::dvec4 n = inv * glm::dvec4(ndc, -1.0, 1.0);
      const glm::dvec4 f = inv * glm::dvec4(ndc, 1.0, 1.0);
      const glm::dvec3 o = glm::dvec3(n) / n.w;
      const glm::dvec3 far = glm::dvec3(f) / f.w;
      countRay(workload,
               boxChordMm(worldToBox, o, glm::normalize(far - o), 0.0, glm::length(far - o)),
               stepMm);
    }
  }
  return workload;
}

RayWorkload lightFieldRayWorkload(const protocols::LightFieldDisplay& display,
                                  const stimuli::VolumeInstance& instance, double stepMm) {
  RayWorkload workload;
  const glm::dmat4 worldToBox = glm::inverse(volumeBoxToWorld(instance, 0.0));
  for (std::size_t p = 0; p < display.projectors.size(); ++p) {
    const auto params = lightFieldProjectionParams(display, static_cast<int>(p));
    for (int py = 0; py < params.heightPx; ++py) {
      for (int px = 0; px < params.widthPx; ++px) {
        const glm::dvec2 ndc((px + 0.5) / params.widthPx * 2.0 - 1.0,
                             (py + 0.5) / params.heightPx * 2.0 - 1.0);
        const LightFieldRay ray = lightFieldRay(params, screenPointFromNdc(params, ndc));
        const double tMin = params.viewerYZMm.y / ray.direction.z;
        const double tMax = params.emitterMm.z / ray.direction.z;
        countRay(workload, boxChordMm(worldToBox, ray.originMm, ray.direction, tMin, tMax), stepMm);
      }
    }
  }
  return workload;
}

protocols::MonitorDisplay benchDesktopMonitor(int widthPx, int heightPx) {
  protocols::MonitorDisplay monitor;
  monitor.widthPx = widthPx;
  monitor.heightPx = heightPx;
  monitor.widthMm = widthPx * kDesktopPixelMm;
  monitor.heightMm = heightPx * kDesktopPixelMm;
  monitor.viewingDistanceMm = monitor.heightMm / 2.0 / std::tan(glm::radians(kDesktopFovDeg / 2.0));
  return monitor;
}

void fitVolumeToScreenHeight(stimuli::VolumeInstance& instance, double screenHeightMm) {
  const glm::dvec3 extent = instance.volume.extentMm();
  const double scale = 0.8 * screenHeightMm / std::max({extent.x, extent.y, extent.z});
  instance.volume.spacingMm *= scale;
  instance.centreMm = glm::dvec3(0.0);
}

} // namespace depthcue::renderer

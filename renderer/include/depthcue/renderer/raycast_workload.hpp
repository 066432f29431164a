#pragma once

// How much work a ray-cast frame is, counted on the CPU from the same rays the shaders cast
// (`depthcue bench raycast` and `bench table` divide it by the measured time), and the
// benchmarks' framing: a desktop monitor and a volume fitted to the screen.

#include "depthcue/protocols/display_description.hpp"
#include "depthcue/renderer/monitor_camera.hpp"
#include "depthcue/stimuli/scene.hpp"

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace depthcue::renderer {

struct RayWorkload {
  double rays = 0.0;           // rays cast per frame (one per pixel of every view)
  double boxRays = 0.0;        // of those, rays that enter the volume's box
  double nominalSamples = 0.0; // Σ ceil(chord / step) over box rays (before skipping,
                               // termination)
};

// Length (mm) of the part of the ray origin + t · direction, t in [tMin, tMax], inside the unit
// box of `worldToBox` (slab test in box coordinates); 0 where the ray misses it.
double boxChordMm(const glm::dmat4& worldToBox, const glm::dvec3& originMm,
                  const glm::dvec3& direction, double tMin, double tMax);

// One ray through every pixel centre of a widthPx x heightPx view of `camera`, near to far
// plane, against the volume at time 0.
RayWorkload monitorRayWorkload(const CameraMatrices& camera, int widthPx, int heightPx,
                               const stimuli::VolumeInstance& instance, double stepMm);

// One ray through every pixel centre of every projector, from the design viewer's plane to the
// emitter's, against the volume at time 0.
RayWorkload lightFieldRayWorkload(const protocols::LightFieldDisplay& display,
                                  const stimuli::VolumeInstance& instance, double stepMm);

// The benchmarks' desktop: widthPx x heightPx pixels of kDesktopPixelMm, seen from the distance
// that gives a vertical field of view of kDesktopFovDeg.
inline constexpr double kDesktopFovDeg = 30.0;
inline constexpr double kDesktopPixelMm = 0.25;
protocols::MonitorDisplay benchDesktopMonitor(int widthPx, int heightPx);

// Centres the volume on the screen and scales its spacing so its largest side is 0.8 x the
// screen height.
void fitVolumeToScreenHeight(stimuli::VolumeInstance& instance, double screenHeightMm);

} // namespace depthcue::renderer

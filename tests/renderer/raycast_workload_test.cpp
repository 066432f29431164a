// The ray-casting benchmarks' workload counts and framing (raycast_workload.hpp).
#include "depthcue/renderer/light_field_projection.hpp"
#include "depthcue/renderer/raycast_workload.hpp"
#include "depthcue/renderer/volume_raycaster.hpp"
#include "small_displays.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

using namespace depthcue;
using namespace depthcue::renderer;

namespace {

// An 8 x 8 x 8 volume of 1 mm voxels: the box 8 mm on a side, centred where the instance is.
stimuli::VolumeInstance cubeAt(const glm::dvec3& centreMm) {
  stimuli::VolumeInstance instance;
  instance.volume.dims = glm::uvec3(8);
  instance.volume.voxels = std::vector<std::uint8_t>(512, 0);
  instance.centreMm = centreMm;
  return instance;
}

} // namespace

TEST_CASE("a ray's chord through the unit box is the length between its faces") {
  const glm::dmat4 identity(1.0);
  // Along x through the middle: enters at x = 0, leaves at x = 1.
  CHECK(boxChordMm(identity, {-2.0, 0.5, 0.5}, {1.0, 0.0, 0.0}, 0.0, 10.0) == Approx(1.0));
  // The diagonal of a face.
  CHECK(boxChordMm(identity, {0.0, 0.0, 0.5}, glm::normalize(glm::dvec3(1.0, 1.0, 0.0)), 0.0,
                   10.0) == Approx(std::sqrt(2.0)));
  // Clipped by the ray's own interval.
  CHECK(boxChordMm(identity, {-2.0, 0.5, 0.5}, {1.0, 0.0, 0.0}, 0.0, 2.25) == Approx(0.25));
  // Parallel to a face and outside the slab, or pointing away: no chord.
  CHECK(boxChordMm(identity, {-2.0, 1.5, 0.5}, {1.0, 0.0, 0.0}, 0.0, 10.0) == 0.0);
  CHECK(boxChordMm(identity, {-2.0, 0.5, 0.5}, {-1.0, 0.0, 0.0}, 0.0, 10.0) == 0.0);
  // A scaled box: world lengths, not box lengths.
  const glm::dmat4 worldToBox = glm::scale(glm::dmat4(1.0), glm::dvec3(0.25));
  CHECK(boxChordMm(worldToBox, {-1.0, 2.0, 2.0}, {1.0, 0.0, 0.0}, 0.0, 100.0) == Approx(4.0));
}

TEST_CASE("the bench desktop has quarter-millimetre pixels and a 30 degree field of view") {
  const protocols::MonitorDisplay monitor = benchDesktopMonitor(1280, 1024);
  CHECK(monitor.widthPx == 1280);
  CHECK(monitor.heightPx == 1024);
  CHECK(monitor.widthMm == 320.0);
  CHECK(monitor.heightMm == 256.0);
  CHECK(2.0 * std::atan(0.5 * monitor.heightMm / monitor.viewingDistanceMm) ==
        Approx(kDesktopFovDeg * M_PI / 180.0));
}

TEST_CASE("a bench volume is centred and scaled to 0.8 of the screen height") {
  stimuli::VolumeInstance instance = cubeAt({5.0, 6.0, 7.0});
  instance.volume.dims = {10, 20, 5};
  instance.volume.spacingMm = {1.0, 2.0, 1.0};
  fitVolumeToScreenHeight(instance, 200.0);
  CHECK(instance.centreMm == glm::dvec3(0.0));
  const glm::dvec3 extent = instance.volume.extentMm();
  CHECK(extent.y == Approx(160.0));
  CHECK(extent.x == Approx(40.0));
}

TEST_CASE("a monitor's ray workload counts every pixel and the rays that meet the volume") {
  // A 40 x 30 mm screen: the 8 mm cube on it covers part of the view.
  const protocols::MonitorDisplay monitor = benchDesktopMonitor(160, 120);
  const CameraMatrices camera = monitorCamera(monitor, {}, {10.0, 100000.0});
  const RayWorkload centred = monitorRayWorkload(camera, 160, 120, cubeAt({0, 0, 0}), 0.5);
  CHECK(centred.rays == 160.0 * 120.0);
  CHECK(centred.boxRays > 0.0);
  CHECK(centred.boxRays < centred.rays);
  // Each ray takes at least one sample and at most the box's diagonal / step.
  CHECK(centred.nominalSamples >= centred.boxRays);
  CHECK(centred.nominalSamples <= centred.boxRays * std::ceil(8.0 * std::sqrt(3.0) / 0.5));
  // Far to the side, outside the view: nothing enters it.
  const RayWorkload aside = monitorRayWorkload(camera, 160, 120, cubeAt({5000, 0, 0}), 0.5);
  CHECK(aside.rays == centred.rays);
  CHECK(aside.boxRays == 0.0);
  CHECK(aside.nominalSamples == 0.0);
}

TEST_CASE("a light field's ray workload counts every pixel of every projector") {
  const protocols::DisplayDescription display =
      protocols::parseDisplay(test::kSmallLightFieldXml, "small.xml", ".");
  const auto& lf = *display.lightField();
  const RayWorkload workload = lightFieldRayWorkload(lf, cubeAt({0, 0, 0}), 1.0);
  CHECK(workload.rays == 3.0 * 128.0 * 96.0);
  CHECK(workload.boxRays > 0.0);
  CHECK(workload.boxRays < workload.rays);
  CHECK(workload.nominalSamples >= workload.boxRays);
}

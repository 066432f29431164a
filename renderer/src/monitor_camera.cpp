#include "depthcue/renderer/monitor_camera.hpp"

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>

namespace depthcue::renderer {

namespace {

CameraMatrices cameraAt(const protocols::MonitorDisplay& monitor, const glm::dvec3& eyeMm,
                        const OrbitRotation& orbit, const ClipRangeMm& clip) {
  const protocols::ScreenRectMm screen = monitorScreenRect(monitor);
  CameraMatrices camera;
  camera.eyeMm = eyeMm;
  camera.view = glm::translate(glm::dmat4(1.0), -eyeMm) * orbitMatrix(orbit);
  camera.projection = monitor.projection == protocols::MonitorProjection::Perspective
                          ? offAxisPerspective(screen, eyeMm, clip)
                          : screenOrthographic(screen, eyeMm, clip);
  return camera;
}

} // namespace

protocols::ScreenRectMm monitorScreenRect(const protocols::MonitorDisplay& monitor) {
  return {-0.5 * monitor.widthMm, 0.5 * monitor.widthMm, -0.5 * monitor.heightMm,
          0.5 * monitor.heightMm};
}

glm::dmat4 orbitMatrix(const OrbitRotation& orbit) {
  glm::dmat4 m = glm::translate(glm::dmat4(1.0), orbit.centreMm);
  m = glm::rotate(m, orbit.pitchRad, glm::dvec3(1.0, 0.0, 0.0));
  m = glm::rotate(m, orbit.yawRad, glm::dvec3(0.0, 1.0, 0.0));
  m = glm::scale(m, glm::dvec3(orbit.zoom));
  return glm::translate(m, -orbit.centreMm);
}

glm::dmat4 offAxisPerspective(const protocols::ScreenRectMm& screen, const glm::dvec3& eyeMm,
                              const ClipRangeMm& clip) {
  // Similar triangles: the screen edge at distance eye.z maps to the near plane at clip.near.
  const double scale = clip.nearMm / eyeMm.z;
  return glm::frustum((screen.leftMm - eyeMm.x) * scale, (screen.rightMm - eyeMm.x) * scale,
                      (screen.bottomMm - eyeMm.y) * scale, (screen.topMm - eyeMm.y) * scale,
                      clip.nearMm, clip.farMm);
}

glm::dmat4 screenOrthographic(const protocols::ScreenRectMm& screen, const glm::dvec3& eyeMm,
                              const ClipRangeMm& clip) {
  return glm::ortho(screen.leftMm - eyeMm.x, screen.rightMm - eyeMm.x, screen.bottomMm - eyeMm.y,
                    screen.topMm - eyeMm.y, clip.nearMm, clip.farMm);
}

CameraMatrices monitorCamera(const protocols::MonitorDisplay& monitor, const OrbitRotation& orbit,
                             const ClipRangeMm& clip) {
  return cameraAt(monitor, glm::dvec3(0.0, 0.0, monitor.viewingDistanceMm), orbit, clip);
}

StereoCameras stereoCameras(const protocols::StereoMonitorDisplay& stereo,
                            const OrbitRotation& orbit, const ClipRangeMm& clip) {
  const double half = 0.5 * stereo.eyeSeparationMm;
  const double distance = stereo.monitor.viewingDistanceMm;
  return {cameraAt(stereo.monitor, glm::dvec3(-half, 0.0, distance), orbit, clip),
          cameraAt(stereo.monitor, glm::dvec3(half, 0.0, distance), orbit, clip)};
}

} // namespace depthcue::renderer

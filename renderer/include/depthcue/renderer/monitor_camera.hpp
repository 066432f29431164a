#pragma once

// Physically sized cameras for the 2D monitor and the stereo monitor (plain C++, no GL).
//
// World coordinates (mm) as for every display: the monitor's visible image area is the
// rectangle of the plane z = 0 centred on the origin, x right, y up; the eye is in front at
// z = viewing distance. The screen rectangle is the image plane, so a scene object drawn at
// z = 0 appears at its true size in mm and every object subtends at the eye the angle it
// would subtend in reality (perspective). Matrices follow OpenGL conventions: right-handed
// eye space looking down −z, clip space z in [−1, 1], column-major glm matrices.

#include "depthcue/protocols/display_description.hpp"

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace depthcue::renderer {

// Near and far clip distances from the eye along its view direction, 0 < near < far.
struct ClipRangeMm {
  double nearMm = 0.0;
  double farMm = 0.0;
};

// Scene rotation for the "2D with mouse" condition: yaw about the vertical (y) axis, then
// pitch about the horizontal (x) axis, both about `centreMm` (right-handed): positive yaw turns
// the scene's front (+z side) towards +x, positive pitch tilts its front downward (towards −y).
struct OrbitRotation {
  double yawRad = 0.0;
  double pitchRad = 0.0;
  glm::dvec3 centreMm{0.0};
  double zoom = 1.0; // the mouse wheel's zoom: the scene scaled by this about centreMm
};

struct CameraMatrices {
  glm::dmat4 view{1.0};       // world → eye: eye translation · orbit rotation
  glm::dmat4 projection{1.0}; // eye → clip
  glm::dvec3 eyeMm{0.0};      // eye position in world coordinates
};

// The monitor's visible image area as a rectangle centred on the origin.
protocols::ScreenRectMm monitorScreenRect(const protocols::MonitorDisplay& monitor);

// T(c) · Rx(pitch) · Ry(yaw) · S(zoom) · T(−c): the orbit as a model transform of the scene.
glm::dmat4 orbitMatrix(const OrbitRotation& orbit);

// Off-axis perspective frustum from `eyeMm` (z > 0) through `screen` (in the plane z = 0):
// the screen rectangle maps exactly onto clip-space x, y in [−1, 1]. Use with a view matrix
// that translates by −eyeMm without rotating.
glm::dmat4 offAxisPerspective(const protocols::ScreenRectMm& screen, const glm::dvec3& eyeMm,
                              const ClipRangeMm& clip);

// Orthographic projection whose view volume has the screen rectangle as cross-section at every
// depth: objects keep their size in mm whatever their depth.
glm::dmat4 screenOrthographic(const protocols::ScreenRectMm& screen, const glm::dvec3& eyeMm,
                              const ClipRangeMm& clip);

// The 2D monitor's camera: eye at (0, 0, viewing distance), the display's projection, and the
// orbit folded into the view matrix (view = T(−eye) · orbitMatrix(orbit)).
CameraMatrices monitorCamera(const protocols::MonitorDisplay& monitor, const OrbitRotation& orbit,
                             const ClipRangeMm& clip);

struct StereoCameras {
  CameraMatrices left;
  CameraMatrices right;
};

// Off-axis frusta for two eyes at (∓separation/2, 0, viewing distance), both through the
// screen rectangle, so the screen plane is the zero-parallax plane: a point on it projects
// to the same screen position for both eyes, a point behind it to uncrossed (right eye to the
// right) positions with parallax separation·d/(D + d) on the screen (d its depth behind, D the
// viewing distance).
StereoCameras stereoCameras(const protocols::StereoMonitorDisplay& stereo,
                            const OrbitRotation& orbit, const ClipRangeMm& clip);

} // namespace depthcue::renderer

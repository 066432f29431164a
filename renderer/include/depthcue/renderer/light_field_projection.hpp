#pragma once

// The light field display's per-projector projection and ray set-up (DESIGN.md, "The light
// field display"), in plain C++ without GL.
//
// THE VERTEX SHADER MUST MIRROR projectLightField() EXACTLY: same formulas, same order of
// operations, the same LightFieldProjectionParams as uniforms. Tests render points through
// the shader and hold them to this function within half a pixel; change both or neither.
//
// Coordinates (mm): screen plane z = 0, x right, y up, viewer V in front (V_z > 0), emitters E
// behind (E_z < 0). For a point P and projector E:
//   x_s = E_x − E_z (E_x − P_x) / (E_z − P_z)     x from the emitter's ray through P
//   y_s = V_y − V_z (V_y − P_y) / (V_z − P_z)     y from the fixed design viewer's ray
//   ndc = orthographic map of (x_s, y_s) − (E_x, E_y) into the projector's rectangle R,
//         R given relative to (E_x, E_y):  ndc_x = (2 (x_s − E_x) − (R_x+ + R_x−)) / (R_x+ − R_x−)
//   depth H_z = −P_z / V_z                     −1 at the viewer, 0 on the screen, +1 at −V_z
//                                              (nearer is smaller, as GL_LESS expects)

#include "depthcue/protocols/display_description.hpp"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace depthcue::renderer {

// Everything projectLightField() needs for one projector: the vertex shader's uniforms.
struct LightFieldProjectionParams {
  glm::dvec3 emitterMm{0.0};  // E
  glm::dvec2 viewerYZMm{0.0}; // (V_y, V_z) of the design viewer
  // The projector's screen rectangle relative to (E_x, E_y): (R_x−, R_x+, R_y−, R_y+).
  glm::dvec4 rectRelativeMm{0.0};
  int widthPx = 0; // the projector's resolution, for pixel-based error bounds
  int heightPx = 0;
};

// The parameters of projector `index` of `display` (asserts the index is valid; callers that
// take an index from a user check it first).
LightFieldProjectionParams lightFieldProjectionParams(const protocols::LightFieldDisplay& display,
                                                      int index);

struct LightFieldProjection {
  glm::dvec2 screenMm{0.0}; // (x_s, y_s) on the screen plane
  glm::dvec2 ndc{0.0};      // normalised projector coordinates, [−1, 1]² inside the rectangle
  double depth = 0.0;       // H_z = −P_z / V_z
};

// The projection of point `pointMm` for one projector (no checks: per-vertex code; see
// isProjectable()).
LightFieldProjection projectLightField(const LightFieldProjectionParams& params,
                                       const glm::dvec3& pointMm);

// True when P lies strictly between the emitter plane and the design viewer plane
// (E_z < P_z < V_z), where both divisions of projectLightField() are defined and the point is
// in front of its emitter: points behind the projectors cannot be displayed.
bool isProjectable(const LightFieldProjectionParams& params, const glm::dvec3& pointMm);

// True when ndc lies in the projector's rectangle, [−1, 1]² (edges included).
bool insideRectangle(const glm::dvec2& ndc);

// Inverse of the orthographic map: the screen point (x_s, y_s) that lands on `ndc`
// (what a fragment shader recovers from its window position).
glm::dvec2 screenPointFromNdc(const LightFieldProjectionParams& params, const glm::dvec2& ndc);

// One projector's ray through a screen point, for ray casting.
struct LightFieldRay {
  glm::dvec3 originMm{0.0};  // S = (S_x, S_y, 0)
  glm::dvec3 direction{0.0}; // normalised ((S_x − E_x)/E_z, (S_y − V_y)/V_z, −1)
};

// Every projectable point S + t·direction (t > 0 behind the screen, t < 0 in front of it)
// projects back to S for this projector.
LightFieldRay lightFieldRay(const LightFieldProjectionParams& params, const glm::dvec2& screenMm);

// Size on the screen of one projector pixel, (width, height) in mm.
glm::dvec2 projectorPixelSizeMm(const LightFieldProjectionParams& params);

} // namespace depthcue::renderer

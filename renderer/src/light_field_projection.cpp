#include "depthcue/renderer/light_field_projection.hpp"

#include "depthcue/core/error.hpp"

#include <glm/geometric.hpp>

namespace depthcue::renderer {

LightFieldProjectionParams lightFieldProjectionParams(const protocols::LightFieldDisplay& display,
                                                      int index) {
  requireState(index >= 0 && index < static_cast<int>(display.projectors.size()),
               "lightFieldProjectionParams", "the projector index is not one of the display's");
  const protocols::LightFieldProjector& p = display.projectors[static_cast<std::size_t>(index)];
  LightFieldProjectionParams params;
  params.emitterMm = p.emitterMm;
  params.viewerYZMm = {display.viewer.yMm, display.viewer.zMm};
  // The file gives the rectangle in screen coordinates; DESIGN.md maps (x_s, y_s) − (E_x, E_y),
  // so the rectangle is expressed relative to the emitter once, here.
  params.rectRelativeMm = {
      p.screenRectMm.leftMm - p.emitterMm.x, p.screenRectMm.rightMm - p.emitterMm.x,
      p.screenRectMm.bottomMm - p.emitterMm.y, p.screenRectMm.topMm - p.emitterMm.y};
  params.widthPx = p.widthPx;
  params.heightPx = p.heightPx;
  return params;
}

LightFieldProjection projectLightField(const LightFieldProjectionParams& params,
                                       const glm::dvec3& pointMm) {
  const glm::dvec3& e = params.emitterMm;
  const double vy = params.viewerYZMm.x;
  const double vz = params.viewerYZMm.y;
  const glm::dvec4& r = params.rectRelativeMm; // (x−, x+, y−, y+)

  LightFieldProjection out;
  out.screenMm.x = e.x - e.z * (e.x - pointMm.x) / (e.z - pointMm.z);
  out.screenMm.y = vy - vz * (vy - pointMm.y) / (vz - pointMm.z);
  const double relX = out.screenMm.x - e.x;
  const double relY = out.screenMm.y - e.y;
  out.ndc.x = (2.0 * relX - (r.y + r.x)) / (r.y - r.x);
  out.ndc.y = (2.0 * relY - (r.w + r.z)) / (r.w - r.z);
  out.depth = -pointMm.z / vz;
  return out;
}

bool isProjectable(const LightFieldProjectionParams& params, const glm::dvec3& pointMm) {
  return pointMm.z > params.emitterMm.z && pointMm.z < params.viewerYZMm.y;
}

bool insideRectangle(const glm::dvec2& ndc) {
  return ndc.x >= -1.0 && ndc.x <= 1.0 && ndc.y >= -1.0 && ndc.y <= 1.0;
}

glm::dvec2 screenPointFromNdc(const LightFieldProjectionParams& params, const glm::dvec2& ndc) {
  const glm::dvec4& r = params.rectRelativeMm;
  const double relX = 0.5 * (ndc.x * (r.y - r.x) + (r.y + r.x));
  const double relY = 0.5 * (ndc.y * (r.w - r.z) + (r.w + r.z));
  return {relX + params.emitterMm.x, relY + params.emitterMm.y};
}

LightFieldRay lightFieldRay(const LightFieldProjectionParams& params, const glm::dvec2& screenMm) {
  const glm::dvec3& e = params.emitterMm;
  const double vy = params.viewerYZMm.x;
  const double vz = params.viewerYZMm.y;
  LightFieldRay ray;
  ray.originMm = {screenMm.x, screenMm.y, 0.0};
  ray.direction =
      glm::normalize(glm::dvec3((screenMm.x - e.x) / e.z, (screenMm.y - vy) / vz, -1.0));
  return ray;
}

glm::dvec2 projectorPixelSizeMm(const LightFieldProjectionParams& params) {
  const glm::dvec4& r = params.rectRelativeMm;
  return {(r.y - r.x) / params.widthPx, (r.w - r.z) / params.heightPx};
}

} // namespace depthcue::renderer

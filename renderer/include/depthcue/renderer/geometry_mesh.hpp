#pragma once

// The geometric part of a scene (polylines, boxes, rectangles, markers) as GPU-ready line and
// triangle lists, plain C++. Displays with a non-linear projection (the light field) need
// long edges split so the projection is followed; a SegmentSplitter decides where.

#include "depthcue/renderer/light_field_projection.hpp"
#include "depthcue/stimuli/scene.hpp"

#include <functional>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <span>
#include <vector>

namespace depthcue::renderer {

struct GeometryVertex {
  glm::vec3 positionMm;
  glm::vec4 colour;
};

struct GeometryMesh {
  std::vector<GeometryVertex> lineVertices;     // GL_LINES: pairs
  std::vector<GeometryVertex> triangleVertices; // GL_TRIANGLES: triples
};

// Returns the polyline from a to b (both included) that the display should draw for segment
// a–b.
using SegmentSplitter =
    std::function<std::vector<glm::dvec3>(const glm::dvec3& a, const glm::dvec3& b)>;

// No splitting: right for linear (camera) projections.
SegmentSplitter straightSegments();
// Splits so that every projector's projection is followed within `maxErrorMm` on the screen
// (see line_splitting.hpp).
SegmentSplitter lightFieldSegments(std::vector<LightFieldProjectionParams> projectors,
                                   double maxErrorMm);

// Polylines become line pairs; boxes (6 faces), filled rectangles and markers (drawn as
// boxes of their size) become triangles, each face subdivided as finely as the splitter
// splits its edges; outlined rectangles become closed polylines. Volumes are not geometry
// (the ray caster draws them) and are skipped.
GeometryMesh buildGeometryMesh(const stimuli::Scene& scene, const SegmentSplitter& split);

} // namespace depthcue::renderer

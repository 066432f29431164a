#include "depthcue/renderer/geometry_mesh.hpp"

#include "depthcue/renderer/line_splitting.hpp"

#include <algorithm>

namespace depthcue::renderer {

namespace {

GeometryVertex vertex(const glm::dvec3& p, const glm::vec4& colour) {
  return {glm::vec3(p), colour};
}

void addPolyline(GeometryMesh& mesh, const std::vector<glm::dvec3>& points, bool closed,
                 const glm::vec4& colour, const SegmentSplitter& split) {
  const std::size_t n = points.size();
  const std::size_t segments = closed ? n : (n == 0 ? 0 : n - 1);
  for (std::size_t i = 0; i < segments; ++i) {
    const auto pieces = split(points[i], points[(i + 1) % n]);
    for (std::size_t k = 0; k + 1 < pieces.size(); ++k) {
      mesh.lineVertices.push_back(vertex(pieces[k], colour));
      mesh.lineVertices.push_back(vertex(pieces[k + 1], colour));
    }
  }
}

// A planar quad origin + s·u + t·v (s, t in [0, 1]) as a grid of triangles, as fine along
// each edge as the splitter splits that edge.
void addQuad(GeometryMesh& mesh, const glm::dvec3& origin, const glm::dvec3& u, const glm::dvec3& v,
             const glm::vec4& colour, const SegmentSplitter& split) {
  const auto alongU = split(origin, origin + u).size() - 1;
  const auto alongV = split(origin, origin + v).size() - 1;
  const auto farU = split(origin + v, origin + u + v).size() - 1;
  const auto farV = split(origin + u, origin + u + v).size() - 1;
  const std::size_t nu = std::max<std::size_t>({alongU, farU, 1});
  const std::size_t nv = std::max<std::size_t>({alongV, farV, 1});
  auto at = [&](std::size_t i, std::size_t j) {
    return origin + u * (static_cast<double>(i) / nu) + v * (static_cast<double>(j) / nv);
  };
  for (std::size_t i = 0; i < nu; ++i) {
    for (std::size_t j = 0; j < nv; ++j) {
      const glm::dvec3 a = at(i, j);
      const glm::dvec3 b = at(i + 1, j);
      const glm::dvec3 c = at(i + 1, j + 1);
      const glm::dvec3 d = at(i, j + 1);
      for (const glm::dvec3& p : {a, b, c, a, c, d}) {
        mesh.triangleVertices.push_back(vertex(p, colour));
      }
    }
  }
}

void addBox(GeometryMesh& mesh, const glm::dvec3& centre, const glm::dvec3& size,
            const glm::vec4& colour, const SegmentSplitter& split) {
  const glm::dvec3 h = 0.5 * size;
  const glm::dvec3 lo = centre - h;
  const glm::dvec3 ex(size.x, 0.0, 0.0);
  const glm::dvec3 ey(0.0, size.y, 0.0);
  const glm::dvec3 ez(0.0, 0.0, size.z);
  addQuad(mesh, lo, ex, ey, colour, split);      // back  (z = lo.z)
  addQuad(mesh, lo + ez, ex, ey, colour, split); // front
  addQuad(mesh, lo, ey, ez, colour, split);      // left
  addQuad(mesh, lo + ex, ey, ez, colour, split); // right
  addQuad(mesh, lo, ex, ez, colour, split);      // bottom
  addQuad(mesh, lo + ey, ex, ez, colour, split); // top
}

} // namespace

SegmentSplitter straightSegments() {
  return [](const glm::dvec3& a, const glm::dvec3& b) { return std::vector<glm::dvec3>{a, b}; };
}

SegmentSplitter lightFieldSegments(std::vector<LightFieldProjectionParams> projectors,
                                   double maxErrorMm) {
  return
      [projectors = std::move(projectors), maxErrorMm](const glm::dvec3& a, const glm::dvec3& b) {
        return splitSegmentForLightField(projectors, a, b, maxErrorMm);
      };
}

GeometryMesh buildGeometryMesh(const stimuli::Scene& scene, const SegmentSplitter& split) {
  GeometryMesh mesh;
  for (const auto& line : scene.polylines) {
    addPolyline(mesh, line.pointsMm, line.closed, line.colour, split);
  }
  for (const auto& box : scene.boxes) {
    addBox(mesh, box.centreMm, box.sizeMm, box.colour, split);
  }
  for (const auto& rect : scene.rectangles) {
    const glm::dvec3 lo = rect.centreMm - glm::dvec3(0.5 * rect.widthMm, 0.5 * rect.heightMm, 0.0);
    const glm::dvec3 u(rect.widthMm, 0.0, 0.0);
    const glm::dvec3 v(0.0, rect.heightMm, 0.0);
    if (rect.filled) {
      addQuad(mesh, lo, u, v, rect.colour, split);
    } else {
      addPolyline(mesh, {lo, lo + u, lo + u + v, lo + v}, true, rect.colour, split);
    }
  }
  for (const auto& marker : scene.markers) {
    addBox(mesh, marker.positionMm, glm::dvec3(marker.sizeMm), marker.colour, split);
  }
  return mesh;
}

} // namespace depthcue::renderer

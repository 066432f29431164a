#include "depthcue/renderer/geometry_renderer.hpp"

#include <cstddef>
#include <glm/gtc/type_ptr.hpp>

namespace depthcue::renderer {

GeometryRenderer::GeometryRenderer()
    : lightField_({"geometry_light_field.vert", "geometry.frag"},
                  {"emitterMm", "viewerYZMm", "rectRelativeMm"}),
      camera_({"geometry_camera.vert", "geometry.frag"}, {"viewProjection"}) {
  glCreateVertexArrays(1, &vao_);
  glCreateBuffers(1, &buffer_);
  glVertexArrayVertexBuffer(vao_, 0, buffer_, 0, sizeof(GeometryVertex));
  glEnableVertexArrayAttrib(vao_, 0);
  glEnableVertexArrayAttrib(vao_, 1);
  glVertexArrayAttribFormat(vao_, 0, 3, GL_FLOAT, GL_FALSE, offsetof(GeometryVertex, positionMm));
  glVertexArrayAttribFormat(vao_, 1, 4, GL_FLOAT, GL_FALSE, offsetof(GeometryVertex, colour));
  glVertexArrayAttribBinding(vao_, 0, 0);
  glVertexArrayAttribBinding(vao_, 1, 0);
}

GeometryRenderer::~GeometryRenderer() {
  glDeleteBuffers(1, &buffer_);
  glDeleteVertexArrays(1, &vao_);
}

void GeometryRenderer::upload(const GeometryMesh& mesh) {
  std::vector<GeometryVertex> all = mesh.triangleVertices;
  all.insert(all.end(), mesh.lineVertices.begin(), mesh.lineVertices.end());
  triangleVertices_ = static_cast<GLsizei>(mesh.triangleVertices.size());
  lineVertices_ = static_cast<GLsizei>(mesh.lineVertices.size());
  // Storage is re-created per upload; a scene is uploaded once and drawn many times.
  glNamedBufferData(buffer_, static_cast<GLsizeiptr>(all.size() * sizeof(GeometryVertex)),
                    all.empty() ? nullptr : all.data(), GL_STATIC_DRAW);
}

void GeometryRenderer::drawBuffers() const {
  glBindVertexArray(vao_);
  if (triangleVertices_ > 0) {
    glDrawArrays(GL_TRIANGLES, 0, triangleVertices_);
  }
  if (lineVertices_ > 0) {
    glDrawArrays(GL_LINES, triangleVertices_, lineVertices_);
  }
}

void GeometryRenderer::drawLightField(const LightFieldProjectionParams& projector) const {
  lightField_.use();
  glUniform3f(lightField_.uniform("emitterMm"), static_cast<float>(projector.emitterMm.x),
              static_cast<float>(projector.emitterMm.y), static_cast<float>(projector.emitterMm.z));
  glUniform2f(lightField_.uniform("viewerYZMm"), static_cast<float>(projector.viewerYZMm.x),
              static_cast<float>(projector.viewerYZMm.y));
  const glm::vec4 rect(projector.rectRelativeMm);
  glUniform4fv(lightField_.uniform("rectRelativeMm"), 1, glm::value_ptr(rect));
  glEnable(GL_CLIP_DISTANCE0);
  drawBuffers();
  glDisable(GL_CLIP_DISTANCE0);
}

void GeometryRenderer::drawCamera(const glm::dmat4& viewProjection) const {
  camera_.use();
  const glm::mat4 matrix(viewProjection);
  glUniformMatrix4fv(camera_.uniform("viewProjection"), 1, GL_FALSE, glm::value_ptr(matrix));
  drawBuffers();
}

} // namespace depthcue::renderer

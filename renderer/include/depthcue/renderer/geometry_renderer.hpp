#pragma once

// Draws a GeometryMesh with OpenGL, through a light field projector or a linear camera, into
// whatever framebuffer and viewport are bound. Needs a current GlContext.

#include "depthcue/renderer/geometry_mesh.hpp"
#include "depthcue/renderer/light_field_projection.hpp"
#include "depthcue/renderer/shader_program.hpp"

#include <glm/mat4x4.hpp>

namespace depthcue::renderer {

class GeometryRenderer {
public:
  GeometryRenderer();
  ~GeometryRenderer();
  GeometryRenderer(const GeometryRenderer&) = delete;
  GeometryRenderer& operator=(const GeometryRenderer&) = delete;

  // Replaces the mesh on the GPU (once per scene, never per frame).
  void upload(const GeometryMesh& mesh);

  void drawLightField(const LightFieldProjectionParams& projector) const;
  void drawCamera(const glm::dmat4& viewProjection) const;

private:
  void drawBuffers() const;

  ShaderProgram lightField_;
  ShaderProgram camera_;
  GLuint vao_ = 0;
  GLuint buffer_ = 0;
  GLsizei lineVertices_ = 0;
  GLsizei triangleVertices_ = 0;
};

} // namespace depthcue::renderer

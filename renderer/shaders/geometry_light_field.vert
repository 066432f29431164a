#version 450 core
// Scene geometry through one light field projector (uniforms in light_field_project.glsl).
#include "light_field_project.glsl"
layout(location = 0) in vec3 positionMm;
layout(location = 1) in vec4 colourIn;
out vec4 colour;
out float gl_ClipDistance[1];
void main() {
  colour = colourIn;
  gl_Position = vec4(projectLightField(positionMm), 1.0);
  // Points at or behind the emitter plane cannot be shown by this projector.
  gl_ClipDistance[0] = positionMm.z - emitterMm.z - 1e-3;
}

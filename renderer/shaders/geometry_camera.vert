#version 450 core
// Scene geometry through a linear camera (2D monitor, stereo eye).
uniform mat4 viewProjection;
layout(location = 0) in vec3 positionMm;
layout(location = 1) in vec4 colourIn;
out vec4 colour;
void main() {
  colour = colourIn;
  gl_Position = viewProjection * vec4(positionMm, 1.0);
}

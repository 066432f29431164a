#version 450 core
// Fills with one colour; the GL smoke test and clears of sub-rectangles use it.
uniform vec4 colour;
out vec4 fragColour;
void main() { fragColour = colour; }

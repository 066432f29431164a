#version 450 core
in vec4 colour;
out vec4 fragColour;
void main() { fragColour = colour; }

#version 460
// A constant half-transparent colour, blended like a shell.
layout(location = 0) out vec4 out_color;
void main() { out_color = vec4(0.1, 0.05, 0.02, 0.5); }

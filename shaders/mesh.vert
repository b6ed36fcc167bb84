#version 460
// placeholder
void main() { gl_Position = vec4(0.0); }

#version 460
#include "srgb.glsl"
// The observer's points and lines: the colour the vertex shader chose (linear), encoded
// by srgb.glsl.
layout(location = 0) in vec3 color;
layout(location = 0) out vec4 fragColor;

void main() {
  fragColor = encodeSrgb(vec4(color, 1.0));
}

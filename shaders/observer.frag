#version 460
// The observer's points and lines: the colour the vertex shader chose (linear; the sRGB
// attachment encodes it).
layout(location = 0) in vec3 color;
layout(location = 0) out vec4 fragColor;

void main() {
  fragColor = vec4(color, 1.0);
}

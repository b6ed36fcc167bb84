#version 460
#include "srgb.glsl"
// Flat shading as mesh.frag: each triangle's normal from the screen-space derivatives of the
// world position (planar across the triangle), turned toward the observer and lit from its eye,
// so the objects read as solids without changing their decision colour's hue. Output is linear
// until srgb.glsl encodes it.
layout(location = 0) in vec3 worldPos;
layout(location = 1) flat in vec3 baseColor;
layout(location = 2) flat in vec3 eye;
layout(location = 0) out vec4 color;

void main() {
  vec3 n = cross(dFdx(worldPos), dFdy(worldPos));
  const float len = length(n);
  const vec3 toEye = normalize(eye - worldPos);
  n = len > 0.0 ? n / len : toEye;
  if (dot(n, toEye) < 0.0) n = -n;
  const float diffuse = max(dot(n, toEye), 0.0);
  color = encodeSrgb(vec4(baseColor * (0.45 + 0.55 * diffuse), 1.0));
}

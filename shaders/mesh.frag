#version 460
#include "srgb.glsl"
// Flat shading: each triangle's normal from the screen-space derivatives of the view position
// (planar across the triangle, so the cross product is the face normal), lit by a fixed light in
// view space, then faded toward the background with distance so depth reads at a glance. Output
// is linear until encodeSrgb (srgb.glsl) writes it to the UNORM target.
layout(location = 0) in vec3 viewPos;
layout(location = 1) in float depth01;
layout(location = 2) in vec3 baseColor;
layout(location = 3) flat in vec3 fogColor;  // the background (linear), from the draw params
layout(location = 0) out vec4 color;

const vec3 kToLight = vec3(-0.408248, 0.816497, -0.408248);  // unit: up, left, toward the eye

void main() {
  vec3 n = cross(dFdx(viewPos), dFdy(viewPos));
  const float len = length(n);
  // The eye is the view-space origin: turn n to face it, whichever way the derivatives ran. So a
  // triangle seen from behind is lit as its front is (meshes are drawn from both sides).
  n = len > 0.0 ? n / len : vec3(0.0, 0.0, -1.0);
  if (dot(n, viewPos) > 0.0) n = -n;
  const float diffuse = max(dot(n, kToLight), 0.0);
  const vec3 lit = baseColor * (0.15 + 0.85 * diffuse);
  color = encodeSrgb(vec4(mix(lit, fogColor, 0.85 * depth01), 1.0));
}

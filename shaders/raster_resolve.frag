#version 460
// The compute rasterizer's words into the camera's target: where a point won the pixel, its depth
// (so meshes drawn after are tested against it, as against the pipeline's points) and its colour,
// computed from its view z as points.vert and points.frag compute it. Elsewhere nothing is
// written: the background stays as cleared.
#include "shared.h"
#include "points_color.glsl"

layout(push_constant) uniform Params { RasterParams params; };
layout(std430, binding = kBindingRasterSurvivors) readonly buffer Survivors { vec4 survivors[]; };
layout(std430, binding = kBindingRasterPixels) readonly buffer Pixels { uvec2 pixels[]; };

layout(location = 0) out vec4 color;

void main() {
  const uvec2 word = pixels[uint(gl_FragCoord.y) * params.width + uint(gl_FragCoord.x)];
  if (word.y == kRasterEmpty) discard;
  gl_FragDepth = uintBitsToFloat(word.y);
  const vec4 v = survivors[word.x];
  color = pointColor(depth01Of(v.z, params.depthRange));
}

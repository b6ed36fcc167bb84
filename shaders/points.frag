#version 460
// The points' colour (points_color.glsl) from the distance along Out the vertex passes on.
#include "points_color.glsl"
#include "srgb.glsl"

layout(location = 0) in float depth01;
layout(location = 0) out vec4 color;

void main() {
  color = encodeSrgb(pointColor(depth01));
}

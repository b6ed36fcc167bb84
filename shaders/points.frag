#version 460
// The point's own colour, already sRGB (written as it is), or the depth ramp (points_color.glsl)
// from the distance along Out the vertex passes on.
#include "points_color.glsl"
#include "srgb.glsl"

layout(location = 0) in float depth01;
layout(location = 1) flat in uint ownColor;
layout(location = 0) out vec4 color;

void main() {
  color = ownColor != 0u ? unpackUnorm4x8(ownColor) : encodeSrgb(pointColor(depth01));
}

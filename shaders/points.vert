#version 460
// Draws the cull's survivors, already in view space (x = Right, y = Up, z = Out distance).
#include "shared.h"
#include "points_color.glsl"

layout(push_constant) uniform Params { DrawParams params; };

layout(location = 0) in vec4 viewPos;
layout(location = 0) out float depth01;

void main() {
  gl_Position = params.projection * vec4(viewPos.xyz, 1.0);
  gl_PointSize = params.pointSize;
  depth01 = depth01Of(viewPos.z, params.depthRange);
}

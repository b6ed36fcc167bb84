#version 460
// Draws the cull's survivors, already in view space (x = Right, y = Up, z = Out distance). A
// point with its own colour finds it by its input index, which the cull wrote beside it
// (gl_VertexIndex is the survivor's global slot, firstVertex + k; this chunk's index and colour
// bindings start at its first point, and a chunk's survivors are its own inputs).
#include "shared.h"
#include "points_color.glsl"

layout(push_constant) uniform Params { DrawParams params; };
layout(std430, binding = kBindingSurvivorInputIndex) readonly buffer InputIndex {
  uint inputIndex[];
};
layout(std430, binding = kBindingPointColors) readonly buffer Colors { uint pointColors[]; };

layout(location = 0) in vec4 viewPos;
layout(location = 0) out float depth01;
layout(location = 1) flat out uint color;  // RGBA8 sRGB; 0 (alpha 0) for the depth ramp

void main() {
  gl_Position = params.projection * vec4(viewPos.xyz, 1.0);
  gl_PointSize = params.pointSize;
  depth01 = depth01Of(viewPos.z, params.depthRange);
  const uint slot = uint(gl_VertexIndex) - params.firstPoint;
  color = params.pointColors != 0u ? pointColors[inputIndex[slot] - params.firstPoint] | 0xFF000000u
                                   : 0u;
}

#version 460
#extension GL_EXT_control_flow_attributes : require
#include "cull_common.glsl"

layout(local_size_x = kCullWorkgroupSize) in;

void main() {
  const View v = loadView();
  const uint stride = gl_NumWorkGroups.x * gl_WorkGroupSize.x;
  for (uint i = gl_GlobalInvocationID.x; i < chunk.count; i += stride) {
    const vec4 p = pointsIn[i];
    const bool keep = classify(p, v) == kKept;
    survivors[i] = vec4((v.Tr * vec4(p.xyz, 1.0)).xyz, keep ? 1.0 : 0.0);
  }
}

#version 460
// Bench baseline: the device's ceiling for this kernel. The same loads, decision and transform
// as cull_points.comp (kPointsPerInvocation per invocation), but every point is written to its
// own slot (w = 1 kept, 0 culled): no compaction, no prefix sum, no barrier.
#extension GL_EXT_control_flow_attributes : require
#include "cull_common.glsl"

layout(local_size_x = kCullWorkgroupSize) in;

void main() {
  const uint segments = (chunk.count + kPointsPerSegment - 1u) / kPointsPerSegment;
  for (uint segment = gl_WorkGroupID.x; segment < segments; segment += gl_NumWorkGroups.x) {
    const uint first = segment * kPointsPerSegment + gl_LocalInvocationID.x * kPointsPerInvocation;
    [[unroll]] for (uint k = 0u; k < kPointsPerInvocation; ++k) {
      const uint i = first + k;
      if (i < chunk.count) {
        const vec4 p = pointsIn[i];
        const bool keep = classify(p) == kKept;
        survivors[i] = vec4((params.Tr * vec4(p.xyz, 1.0)).xyz, keep ? 1.0 : 0.0);
      }
    }
  }
}

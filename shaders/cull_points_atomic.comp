#version 460
// Bench baseline: the peers' way. One point per invocation, survivors appended with one global
// atomicAdd each, count into drawCmds[0]. Fast to write, slow on lavapipe (every atomic is a
// cache-line transfer between cores), and the output order changes from run to run.
#include "cull_common.glsl"

layout(local_size_x = kCullWorkgroupSize) in;

void main() {
  const View v = loadView();
  const uint stride = gl_NumWorkGroups.x * gl_WorkGroupSize.x;
  for (uint i = gl_GlobalInvocationID.x; i < chunk.count; i += stride) {
    const vec4 p = pointsIn[i];
    if (classify(p, v) == kKept) {
      const uint slot = atomicAdd(drawCmds[0].vertexCount, 1u);
      survivors[slot] = v.Tr * vec4(p.xyz, 1.0);
    }
  }
}

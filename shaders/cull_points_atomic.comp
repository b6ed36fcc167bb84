#version 460
// Bench baseline: the peers' way. One point per invocation, survivors appended with one global
// atomicAdd each, count into drawCmds[0]. Fast to write, slow on lavapipe (every atomic is a
// cache-line transfer between cores), and the output order changes from run to run.
#include "cull_common.glsl"

layout(local_size_x = kCullWorkgroupSize) in;

// In one mode, a constant (see classifyIn), so the loop carries the same decision code as the
// stable kernel's.
void cullShare(View v, const bool frustum) {
  const uint count = chunk.count;
  const uint stride = gl_NumWorkGroups.x * gl_WorkGroupSize.x;
  for (uint i = gl_GlobalInvocationID.x; i < count; i += stride) {
    const vec4 p = pointsIn[i];
    if (classifyIn(p, v, frustum) == kKept) {
      const uint slot = atomicAdd(drawCmds[0].vertexCount, 1u);
      survivors[slot] = v.Tr * vec4(p.xyz, 1.0);
    }
  }
}

void main() {
  const View v = loadView();
  if (frustumMode(v))
    cullShare(v, true);
  else
    cullShare(v, false);
}

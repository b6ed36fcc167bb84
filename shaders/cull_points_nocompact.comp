#version 460
// Bench ceiling (`lookout bench`, row nocompact): the stable cull's loads, decision, transform
// and stores, with no compaction (every point written to its own place, w = 1 if kept, 0 if
// not), so the bench's ratio measures what compaction costs. Its work split follows the
// device's stable kernel, chosen by the host (constant_id 0): a segment per invocation on a CPU
// device, as cull_points.comp, which is the faster split there; else one point per invocation,
// neighbouring lanes on neighbouring points, as a GPU's memory wants (docs/performance.md).
#extension GL_EXT_control_flow_attributes : require
#include "cull_common.glsl"

layout(local_size_x = kCullWorkgroupSize) in;
layout(constant_id = 0) const bool kSegmentPerInvocation = true;

void transformOne(uint i, View v, const bool frustum) {
  const vec4 p = pointsIn[i];
  const bool keep = classifyIn(p, v, frustum) == kKept;
  survivors[i] = vec4((v.Tr * vec4(p.xyz, 1.0)).xyz, keep ? 1.0 : 0.0);
}

// Every point of this invocation's share, in one mode (a constant: see classifyIn).
void transformShare(View v, const bool frustum) {
  const uint count = chunk.count;
  const uint stride = gl_NumWorkGroups.x * gl_WorkGroupSize.x;
  if (kSegmentPerInvocation) {
    const uint segments = (count + kPointsPerSegment - 1u) / kPointsPerSegment;
    for (uint segment = gl_GlobalInvocationID.x; segment < segments; segment += stride) {
      const uint end = min((segment + 1u) * kPointsPerSegment, count);
      [[dont_unroll]] for (uint i = segment * kPointsPerSegment; i < end; ++i)
        transformOne(i, v, frustum);
    }
  } else {
    for (uint i = gl_GlobalInvocationID.x; i < count; i += stride) transformOne(i, v, frustum);
  }
}

void main() {
  const View v = loadView();
  if (frustumMode(v))
    transformShare(v, true);
  else
    transformShare(v, false);
}

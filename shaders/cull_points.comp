#version 460
// The article's "An Optimization", in bulk: transform every point by Tr and keep it only if it is
// in front of the camera, (p - eye).Out > t (and, in frustum mode, inside the other five planes).
//
// Stable compaction with no atomics and no cross-lane work: each invocation owns whole segments
// of kPointsPerSegment consecutive points (shared.h) and walks one alone, keeping a cursor for
// the next survivor. Survivors land at the front of the same segment of the output, in input
// order; the invocation then writes the segment's DrawCmd and SegmentStats. Same input, same
// bytes, on every run and device. This is the work split for a CPU device (lavapipe), where an
// invocation is one SIMD lane and the lanes of a subgroup run together on one core: each lane
// streams through its own memory, and nothing is exchanged between lanes. A GPU, which wants
// neighbouring lanes to touch neighbouring addresses, gets cull_points_subgroup.comp instead;
// both write the same survivors, DrawCmds and stats (tests/work_split_test.cpp).
//
// Why it is written so (docs/performance.md has what each choice measured in `lookout bench`):
// - a segment per invocation, not per subgroup: no ballots, nothing crosses lanes;
// - every point stored at the survivor cursor, a culled one overwritten by the next survivor:
//   one output stream per lane, and no store under divergent control flow;
// - the removal reasons counted a byte each in one word: one add per point;
// - a loop of its own for each cull mode: no branch on the mode runs per point;
// - writeIndex tested inside the loop: a loop of its own for it is no faster and costs cold
//   start-up (more code for llvmpipe to compile).
#extension GL_EXT_control_flow_attributes : require
#include "cull_common.glsl"

layout(local_size_x = kCullWorkgroupSize) in;

// This invocation's segments: each one's survivors to its front, in input order, then its
// DrawCmd and SegmentStats. Called with a constant `frustum`, so each call is its own loop with
// no test of the mode inside, and only the values its mode reads are live in it.
void cullSegments(View v, const bool writeIndex, const bool frustum) {
  const uint count = chunk.count;
  const uint firstPoint = chunk.firstPoint;
  const uint firstSegment = chunk.firstSegment;
  const uint segments = (count + kPointsPerSegment - 1u) / kPointsPerSegment;
  const uint stride = gl_NumWorkGroups.x * gl_WorkGroupSize.x;
  for (uint segment = gl_GlobalInvocationID.x; segment < segments; segment += stride) {
    const uint start = segment * kPointsPerSegment;
    const uint end = min(start + kPointsPerSegment, count);
    uint slot = start;  // the next survivor's place
    uint removed = 0u;  // the removals by reason, a byte each (classify()'s codes)
    [[dont_unroll]] for (uint i = start; i < end; ++i) {
      const vec4 p = pointsIn[i];
      const uint why = classifyIn(p, v, frustum);
      removed += why;
      // Stored whether kept or not: a culled point's value is overwritten by the next
      // survivor, or left past the segment's vertexCount, where nothing reads it. A store under
      // divergent control flow costs lavapipe a mispredicted branch per lane.
      survivors[slot] = vec4((v.Tr * vec4(p.xyz, 1.0)).xyz, 1.0);
      if (writeIndex) survivorIndex[slot] = firstPoint + i;
      slot += why == kKept ? 1u : 0u;
    }
    drawCmds[segment] = DrawCmd(slot - start, 1u, firstSegment * kPointsPerSegment + start, 0u);
    segmentStats[segment] = SegmentStats(removed & 0xffu, (removed >> 8) & 0xffu,
                                         (removed >> 16) & 0xffu, removed >> 24);
  }
}

void main() {
  // Read once (see loadView); push constants too, else they are reloaded after every store.
  const View v = loadView();
  const bool writeIndex = (chunk.flags & kChunkWriteIndex) != 0u;
  if (frustumMode(v))
    cullSegments(v, writeIndex, true);
  else
    cullSegments(v, writeIndex, false);
}

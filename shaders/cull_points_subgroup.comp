#version 460
// The point cull for a GPU: the same stable output as cull_points.comp (which tells the whole
// story), with the work split a GPU wants. Each subgroup owns whole segments and walks one in
// steps of gl_SubgroupSize consecutive points, one per lane, so neighbouring lanes read and write
// neighbouring addresses; a ballot gives each kept point its slot, in input order, from the
// segment's start, and one lane writes the segment's DrawCmd and SegmentStats. The host picks
// this kernel for any device that is not a CPU (gpu/cull_pass.cpp). On lavapipe it is the slower
// split (`lookout bench`, row stable_subgroups; docs/performance.md); the tests run both.
#extension GL_KHR_shader_subgroup_basic : require
#extension GL_KHR_shader_subgroup_arithmetic : require
#extension GL_KHR_shader_subgroup_ballot : require
#extension GL_EXT_control_flow_attributes : require
#include "cull_common.glsl"

// Full subgroups are required at pipeline creation (REQUIRE_FULL_SUBGROUPS).
layout(local_size_x = kCullWorkgroupSize) in;

// This subgroup's segments in one mode, a constant (see classifyIn).
void cullSegments(View v, const bool frustum) {
  // Push constants too are read once (see loadView).
  const uint count = chunk.count;
  const uint firstPoint = chunk.firstPoint;
  const uint firstSegment = chunk.firstSegment;
  const bool writeIndex = (chunk.flags & kChunkWriteIndex) != 0u;
  const uint segments = (count + kPointsPerSegment - 1u) / kPointsPerSegment;
  const uint stride = gl_NumWorkGroups.x * gl_NumSubgroups;
  for (uint segment = gl_WorkGroupID.x * gl_NumSubgroups + gl_SubgroupID; segment < segments;
       segment += stride) {
    const uint start = segment * kPointsPerSegment;
    const uint valid = min(kPointsPerSegment, count - start);
    uint slot = start;               // next survivor, from the front
    uint junk = start + valid - 1u;  // next culled point's value, from the back; never read
    uint removed = 0u;  // this lane's removals by reason, a byte each (classify()'s codes)
    [[dont_unroll]] for (uint step = 0u; step < valid; step += gl_SubgroupSize) {
      const uint i = start + step + gl_SubgroupInvocationID;
      bool kept = false;
      vec4 view = vec4(0.0);
      if (i < count) {
        const vec4 p = pointsIn[i];
        const uint r = classifyIn(p, v, frustum);
        kept = r == kKept;
        view = v.Tr * vec4(p.xyz, 1.0);
        removed += r;
      }
      const uvec4 ballot = subgroupBallot(kept);
      const uint keptBefore = subgroupBallotExclusiveBitCount(ballot);
      // Every point is stored, kept or not: lavapipe pays far more for a store under divergent
      // control flow than for one more store.
      if (i < count) {
        const uint at = kept ? slot + keptBefore : junk - (gl_SubgroupInvocationID - keptBefore);
        survivors[at] = view;
        if (writeIndex) survivorIndex[at] = firstPoint + i;
      }
      const uint keptHere = subgroupBallotBitCount(ballot);
      slot += keptHere;
      junk -= min(gl_SubgroupSize, valid - step) - keptHere;
    }
    // A segment's count of any reason fits its byte, so the sum cannot carry between them.
    const uint why = subgroupAdd(removed);
    if (subgroupElect()) {
      drawCmds[segment] = DrawCmd(slot - start, 1u, firstSegment * kPointsPerSegment + start, 0u);
      segmentStats[segment] =
          SegmentStats(why & 0xffu, (why >> 8) & 0xffu, (why >> 16) & 0xffu, why >> 24);
    }
  }
}

void main() {
  const View v = loadView();
  if (frustumMode(v))
    cullSegments(v, true);
  else
    cullSegments(v, false);
}

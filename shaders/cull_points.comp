#version 460
// The article's "An Optimization", in bulk: transform every point by Tr and keep it only if it is
// in front of the camera, (p - eye).Out > t (and, in frustum mode, inside the other five planes).
//
// Stable compaction without global atomics, shared memory or barriers: each subgroup owns whole
// segments of kPointsPerSegment consecutive points (shared.h). It walks a segment in steps of
// gl_SubgroupSize consecutive points, one per lane; a ballot gives each kept point its slot, in
// input order, from the segment's start, and the segment's DrawCmd and SegmentStats are written
// by one lane at the end. Same input, same bytes, on every run and device.
//
// Measured on lavapipe with `lookout bench` (2 cores, 16M points, half culled), each choice
// against the one before it: one point per lane per step in a loop that is not unrolled, 2.7x
// faster than 16 points per invocation unrolled into registers; a subgroup per segment, so no
// barrier and no shared memory; the camera uniform and push constants read once before the loop
// (else they are reloaded after every storage write), 1.45x; every point stored, culled ones at
// the back of the segment, rather than a store under divergent control flow, 1.1x.
#extension GL_KHR_shader_subgroup_basic : require
#extension GL_KHR_shader_subgroup_arithmetic : require
#extension GL_KHR_shader_subgroup_ballot : require
#extension GL_EXT_control_flow_attributes : require
#include "cull_common.glsl"

// Full subgroups are required at pipeline creation (REQUIRE_FULL_SUBGROUPS).
layout(local_size_x = kCullWorkgroupSize) in;

void main() {
  const View v = loadView();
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
    uvec4 removed = uvec4(0u);  // this lane's: nonFinite, behind, beyondFar, outsideSides
    [[dont_unroll]] for (uint step = 0u; step < valid; step += gl_SubgroupSize) {
      const uint i = start + step + gl_SubgroupInvocationID;
      bool kept = false;
      vec4 view = vec4(0.0);
      if (i < count) {
        const vec4 p = pointsIn[i];
        const uint r = classify(p, v);
        kept = r == kKept;
        view = v.Tr * vec4(p.xyz, 1.0);
        if (!kept) removed[r - 1u] += 1u;
      }
      const uvec4 ballot = subgroupBallot(kept);
      const uint keptBefore = subgroupBallotExclusiveBitCount(ballot);
      // Every point is stored, kept or not: lavapipe pays far more for a store under divergent
      // control flow than for one more store (lookout bench).
      if (i < count) {
        const uint at = kept ? slot + keptBefore : junk - (gl_SubgroupInvocationID - keptBefore);
        survivors[at] = view;
        if (writeIndex) survivorIndex[at] = firstPoint + i;
      }
      const uint keptHere = subgroupBallotBitCount(ballot);
      slot += keptHere;
      junk -= min(gl_SubgroupSize, valid - step) - keptHere;
    }
    const uvec4 why = subgroupAdd(removed);
    if (subgroupElect()) {
      drawCmds[segment] = DrawCmd(slot - start, 1u, firstSegment * kPointsPerSegment + start, 0u);
      segmentStats[segment] = SegmentStats(why.x, why.y, why.z, why.w);
    }
  }
}

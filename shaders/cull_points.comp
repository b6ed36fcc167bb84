#version 460
// The article's "An Optimization", in bulk: transform every point by Tr and keep it only if it is
// in front of the camera, (p - eye).Out > t (and, in frustum mode, inside the other five planes).
//
// Stable compaction without global atomics (see shared.h): workgroup w owns segment w of
// kPointsPerSegment points. Each invocation classifies kPointsPerInvocation consecutive points,
// keeping the transformed survivors in registers; a workgroup prefix sum of the per-invocation
// counts (subgroup scan, then the subgroups' totals through shared memory) gives every survivor
// its slot, in input order, inside the segment. The segment's DrawCmd and SegmentStats are
// written by one invocation. Same input, same bytes, on every run and device.
#extension GL_KHR_shader_subgroup_basic : require
#extension GL_KHR_shader_subgroup_arithmetic : require
#extension GL_EXT_control_flow_attributes : require
#include "cull_common.glsl"

layout(local_size_x = kCullWorkgroupSize) in;

shared uint subgroupKept[kCullWorkgroupSize];
shared uvec4 subgroupRemoved[kCullWorkgroupSize];

void main() {
  const uint segments = (chunk.count + kPointsPerSegment - 1u) / kPointsPerSegment;
  // Grid-stride over segments: the host may dispatch fewer groups than segments.
  for (uint segment = gl_WorkGroupID.x; segment < segments; segment += gl_NumWorkGroups.x) {
    const uint first = segment * kPointsPerSegment + gl_LocalInvocationID.x * kPointsPerInvocation;
    vec4 view[kPointsPerInvocation];
    uint keptMask = 0u;
    uvec4 removed = uvec4(0u);  // nonFinite, behind, beyondFar, outsideSides
    [[unroll]] for (uint k = 0u; k < kPointsPerInvocation; ++k) {
      view[k] = vec4(0.0);
      const uint i = first + k;
      if (i < chunk.count) {
        const vec4 p = pointsIn[i];
        const uint r = classify(p);
        if (r == kKept) {
          keptMask |= 1u << k;
          view[k] = params.Tr * vec4(p.xyz, 1.0);
        } else {
          removed[r - 1u] += 1u;
        }
      }
    }

    const uint myKept = bitCount(keptMask);
    const uint before = subgroupExclusiveAdd(myKept);
    const uint subgroupTotal = subgroupAdd(myKept);
    const uvec4 subgroupRemovedTotal = subgroupAdd(removed);
    if (subgroupElect()) {
      subgroupKept[gl_SubgroupID] = subgroupTotal;
      subgroupRemoved[gl_SubgroupID] = subgroupRemovedTotal;
    }
    // Shared writes of the subgroup totals -> every invocation's reads of them.
    barrier();

    uint slot = segment * kPointsPerSegment + before;
    for (uint s = 0u; s < gl_SubgroupID; ++s) slot += subgroupKept[s];
    [[unroll]] for (uint k = 0u; k < kPointsPerInvocation; ++k) {
      if ((keptMask & (1u << k)) != 0u) {
        survivors[slot] = view[k];
        if ((chunk.flags & kChunkWriteIndex) != 0u) survivorIndex[slot] = chunk.firstPoint + first + k;
        ++slot;
      }
    }

    if (gl_LocalInvocationIndex == 0u) {
      uint total = 0u;
      uvec4 why = uvec4(0u);
      for (uint s = 0u; s < gl_NumSubgroups; ++s) {
        total += subgroupKept[s];
        why += subgroupRemoved[s];
      }
      drawCmds[segment] = DrawCmd(total, 1u, (chunk.firstSegment + segment) * kPointsPerSegment, 0u);
      segmentStats[segment] = SegmentStats(why.x, why.y, why.z, why.w);
    }
    // This segment's reads of the shared totals -> the next segment's writes of them.
    barrier();
  }
}

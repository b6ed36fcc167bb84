#version 460
// The article's "An Optimization", in bulk: transform every point by Tr and keep it only if it
// is in front of the camera, (p - eye).Out > t. Survivors are appended to a vertex buffer and
// counted into a VkDrawIndirectCommand, so the draw never needs the CPU to know the count.
//
// This first version appends with one atomicAdd per kept point: survivors come out as a set
// whose order may change from run to run. (Stable, ordered compaction is issue 3.)
#include "shared.h"

layout(local_size_x = kCullWorkgroupSize) in;

layout(push_constant) uniform Params { CullParams params; };

layout(std430, binding = kBindingPointsIn) readonly buffer PointsIn { vec4 pointsIn[]; };
layout(std430, binding = kBindingSurvivors) writeonly buffer Survivors { vec4 survivors[]; };
layout(std430, binding = kBindingDrawCmd) buffer Draw { DrawCmd drawCmd; };
layout(std430, binding = kBindingCullStats) buffer Stats { CullStats stats; };
// Which input each survivor came from: the append order is not the input order, so consumers
// (CSV output, the CPU comparison) need it.
layout(std430, binding = kBindingSurvivorIndex) writeonly buffer SurvivorIndex { uint survivorIndex[]; };

void main() {
  const vec3 eye = params.eye.xyz;
  const vec3 o = params.Out.xyz;
  const float t = params.Out.w;
  // Grid-stride: the host may dispatch fewer groups than points need (maxComputeWorkGroupCount).
  const uint stride = gl_NumWorkGroups.x * gl_WorkGroupSize.x;
  for (uint i = gl_GlobalInvocationID.x; i < params.count; i += stride) {
    const vec4 p = pointsIn[i];
    // NaN fails `d > t` by itself, but an Inf can pass it (d = +Inf): non-finite points are
    // culled and counted explicitly.
    if (any(isnan(p.xyz)) || any(isinf(p.xyz))) {
      atomicAdd(stats.nonFinite, 1u);
      continue;
    }
    // Written out term by term and `precise` (no FMA contraction, fixed order) so the CPU
    // reference, built with -ffp-contract=off, computes the same d to the bit.
    precise float d = (p.x - eye.x) * o.x + (p.y - eye.y) * o.y + (p.z - eye.z) * o.z;
    // Exactly `d > t` (never `!(d <= t)`), as the article's test with tolerance t.
    if (d > t) {
      const uint slot = atomicAdd(drawCmd.vertexCount, 1u);
      survivors[slot] = params.Tr * vec4(p.xyz, 1.0);
      survivorIndex[slot] = i;
    }
  }
}

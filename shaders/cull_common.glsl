// The point-cull pipelines' interface and the keep/cull decision, shared by cull_points.comp
// (stable, the one lookout uses) and the bench baselines. host/cpu/cull.cpp mirrors classify()
// term by term; both must decide the same for every point, even within an ulp of a plane.
#include "shared.h"

layout(push_constant) uniform Chunk { CullChunk chunk; };
layout(std140, binding = kBindingCullParams) uniform Params { CullParams params; };
layout(std430, binding = kBindingPointsIn) readonly buffer PointsIn { vec4 pointsIn[]; };
layout(std430, binding = kBindingSurvivors) writeonly buffer Survivors { vec4 survivors[]; };
layout(std430, binding = kBindingDrawCmds) buffer DrawCmds { DrawCmd drawCmds[]; };
layout(std430, binding = kBindingSegmentStats) writeonly buffer Stats { SegmentStats segmentStats[]; };
layout(std430, binding = kBindingSurvivorIndex) writeonly buffer SurvivorIndex { uint survivorIndex[]; };

// classify() results: kKept, or 1 + the SegmentStats member that counts the removal.
const uint kKept = 0u;
const uint kRemovedNonFinite = 1u;
const uint kRemovedBehind = 2u;
const uint kRemovedBeyondFar = 3u;
const uint kRemovedOutsideSides = 4u;

// (p - eye).n, term by term, `precise`: no FMA contraction and a fixed order, so the CPU
// reference (built with -ffp-contract=off) computes the same float.
float planeDistance(vec4 p, vec4 n) {
  precise float d = (p.x - params.eye.x) * n.x + (p.y - params.eye.y) * n.y +
                    (p.z - params.eye.z) * n.z;
  return d;
}

uint classify(vec4 p) {
  // NaN fails d > t by itself, but an Inf can pass it (d = +Inf): reject non-finite first.
  if (any(isnan(p.xyz)) || any(isinf(p.xyz))) return kRemovedNonFinite;
  const float d = planeDistance(p, params.Out);
  // The article's test, exactly `d > t` (never `!(d <= t)`).
  if (d > params.Out.w) {
    if (params.mode == kModeFrustum) {
      if (d >= params.farPlane.x) return kRemovedBeyondFar;
      for (uint s = 0u; s < 4u; ++s)
        if (planeDistance(p, params.sides[s]) < 0.0) return kRemovedOutsideSides;
    }
    return kKept;
  }
  return kRemovedBehind;
}

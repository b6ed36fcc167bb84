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

// The camera's values, read from the uniform once per invocation: read inside the loop, the
// compiler reloads them after every storage write it cannot prove does not alias them.
struct View {
  mat4 Tr;
  vec3 eye;
  vec4 Out;  // w: t
  uint mode;
};
View loadView() { return View(params.Tr, params.eye.xyz, params.Out, params.mode); }

// (p - eye).n, term by term, `precise`: no FMA contraction and a fixed order, so the CPU
// reference (built with -ffp-contract=off) computes the same float.
float planeDistance(vec4 p, vec3 eye, vec4 n) {
  precise float d = (p.x - eye.x) * n.x + (p.y - eye.y) * n.y + (p.z - eye.z) * n.z;
  return d;
}

uint classify(vec4 p, View v) {
  // NaN fails d > t by itself, but an Inf can pass it (d = +Inf): reject non-finite first.
  if (any(isnan(p.xyz)) || any(isinf(p.xyz))) return kRemovedNonFinite;
  const float d = planeDistance(p, v.eye, v.Out);
  // The article's test, exactly `d > t` (never `!(d <= t)`).
  if (d > v.Out.w) {
    if (v.mode == kModeFrustum) {
      if (d >= params.farPlane.x) return kRemovedBeyondFar;
      for (uint s = 0u; s < 4u; ++s)
        if (planeDistance(p, v.eye, params.sides[s]) < 0.0) return kRemovedOutsideSides;
    }
    return kKept;
  }
  return kRemovedBehind;
}

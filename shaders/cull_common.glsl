// The point-cull pipelines' interface, shared by cull_points.comp (stable, the one lookout uses)
// and the bench baselines; the keep/cull decision itself, classify(), is in cull_classify.glsl.
#include "shared.h"

layout(push_constant) uniform Chunk { CullChunk chunk; };
layout(std140, binding = kBindingCullParams) uniform Params { CullParams params; };
layout(std430, binding = kBindingPointsIn) readonly buffer PointsIn { vec4 pointsIn[]; };
layout(std430, binding = kBindingSurvivors) writeonly buffer Survivors { vec4 survivors[]; };
layout(std430, binding = kBindingDrawCmds) buffer DrawCmds { DrawCmd drawCmds[]; };
layout(std430, binding = kBindingSegmentStats) writeonly buffer Stats { SegmentStats segmentStats[]; };
layout(std430, binding = kBindingSurvivorIndex) writeonly buffer SurvivorIndex { uint survivorIndex[]; };

#include "cull_classify.glsl"

// The cull mode the pipeline is made for (constant_id 1): kCullModeBehind or kCullModeFrustum
// compiles only that mode's loop (llvmpipe compiles a pipeline's code at its first dispatch, and
// a run uses one mode); kSpecModeAny keeps both and reads the mode from the uniform.
const uint kSpecModeAny = 2u;
layout(constant_id = 1) const uint kSpecCullMode = kSpecModeAny;
bool frustumMode(View v) {
  return kSpecCullMode == kSpecModeAny ? v.cullMode == kCullModeFrustum
                                       : kSpecCullMode == kCullModeFrustum;
}

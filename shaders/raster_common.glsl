// The compute rasterizer's projection and coverage rule, shared by its kernels (and mirrored term
// by term by host/cpu/raster.cpp). A survivor v (view space) goes through RasterParams'
// projection as points.vert sends it to the pipeline; a point whose vertex is outside the view
// volume's near or far plane is discarded, and one outside its sides too where the device's
// pointClippingBehavior clips points at every plane; otherwise its framebuffer position is snapped
// to the device's subpixel precision (subPixelPrecisionBits) and it covers the pixels whose centres
// lie in the size x size square around its framebuffer position, left and top edges in, right and
// bottom edges out (the top-left rule the pipeline's point quads follow).
#include "shared.h"

layout(push_constant) uniform Params { RasterParams params; };
layout(std430, binding = kBindingRasterSurvivors) readonly buffer Survivors { vec4 survivors[]; };
layout(std430, binding = kBindingRasterDrawCmds) readonly buffer DrawCmds { DrawCmd drawCmds[]; };
layout(std430, binding = kBindingSurvivorInputIndex) readonly buffer InputIndex {
  uint inputIndex[];
};
layout(std430, binding = kBindingPointColors) readonly buffer Colors { uint pointColors[]; };

// What a won pixel keeps besides its depth: the point's own colour (opaque RGBA8 sRGB), found by
// its input index (this chunk's bindings start at its first point), or the bits of its view z,
// which the resolve computes the depth ramp's colour from.
uint payloadOf(uint slot, vec4 v) {
  if (params.pointColors == 0u) return floatBitsToUint(v.z);
  return pointColors[inputIndex[slot - params.firstPoint] - params.firstPoint] | 0xFF000000u;
}

struct Splat {
  ivec2 lo, hi;  // inclusive pixel range, clamped to the image; empty when lo > hi
  uint depthBits;
};

Splat splatOf(vec4 v) {
  Splat s;
  s.lo = ivec2(1);
  s.hi = ivec2(0);
  s.depthBits = kRasterEmpty;
  const mat4 P = params.projection;
  // Term by term and `precise`, in the CPU reference's order.
  precise float cx = P[0][0] * v.x + P[1][0] * v.y + P[2][0] * v.z + P[3][0];
  precise float cy = P[0][1] * v.x + P[1][1] * v.y + P[2][1] * v.z + P[3][1];
  precise float cz = P[0][2] * v.x + P[1][2] * v.y + P[2][2] * v.z + P[3][2];
  precise float cw = P[0][3] * v.x + P[1][3] * v.y + P[2][3] * v.z + P[3][3];
  if (!(cw > 0.0) || !(cz >= 0.0) || !(cz <= cw)) return s;
  if (params.clipXY != 0u && (!(abs(cx) <= cw) || !(abs(cy) <= cw))) return s;
  precise float z = cz / cw;
  // The framebuffer position, snapped to the device's subpixel grid as its rasterizer snaps it.
  precise float xf = roundEven((cx / cw * 0.5 + 0.5) * float(params.width) * params.subpixels) /
                     params.subpixels;
  precise float yf = roundEven((cy / cw * 0.5 + 0.5) * float(params.height) * params.subpixels) /
                     params.subpixels;
  const float halfSize = params.pointSize * 0.5;
  precise float x0 = ceil(xf - halfSize - 0.5), x1 = ceil(xf + halfSize - 0.5) - 1.0;
  precise float y0 = ceil(yf - halfSize - 0.5), y1 = ceil(yf + halfSize - 0.5) - 1.0;
  // Clamped before the conversion: a point far off the image (clipXY 0) stays an empty range.
  const vec2 size = vec2(params.width, params.height);
  s.lo = ivec2(clamp(vec2(x0, y0), vec2(0.0), size));
  s.hi = ivec2(clamp(vec2(x1, y1), vec2(-1.0), size - 1.0));
  s.depthBits = floatBitsToUint(z);
  return s;
}

// The work split (constant_id 0), chosen by the host by the kind of device as for the cull: a
// whole segment per invocation on a CPU device, where an invocation is a SIMD lane and each lane
// then streams through its own survivors; else a slot per invocation, neighbouring invocations
// on neighbouring slots. Slots past a segment's vertexCount hold no survivor and are skipped.
layout(constant_id = 0) const bool kSegmentPerInvocation = false;

#define FOR_EACH_SURVIVOR(slot, v)                                                         \
  const uint stride_ = gl_NumWorkGroups.x * gl_WorkGroupSize.x;                            \
  const uint items_ =                                                                      \
      kSegmentPerInvocation ? params.segments : params.segments * kPointsPerSegment;       \
  for (uint i_ = gl_GlobalInvocationID.x; i_ < items_; i_ += stride_) {                    \
    const DrawCmd cmd_ = drawCmds[kSegmentPerInvocation ? i_ : i_ / kPointsPerSegment];    \
    const uint k0_ = kSegmentPerInvocation ? 0u : i_ % kPointsPerSegment;                  \
    const uint k1_ = kSegmentPerInvocation ? cmd_.vertexCount : min(k0_ + 1u, cmd_.vertexCount); \
    for (uint k_ = k0_; k_ < k1_; ++k_) {                                                  \
      const uint slot = cmd_.firstVertex + k_;                                             \
      const vec4 v = survivors[slot - params.firstPoint];
#define END_FOR_EACH_SURVIVOR \
  }                           \
  }

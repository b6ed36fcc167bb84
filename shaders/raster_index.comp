#version 460
// --index-out (gpu/pixel_readback.h): after every draw of the frame, each survivor is splatted
// again by the compute rasterizer's rule and matched against the final depth of the pixels it
// covers, in two passes over the survivors: the least distance (in depth texel steps, at most
// kMatchSteps) of any point's depth to the pixel's, then the lowest input index of the points at
// that distance. The compute rasterizers leave a winner's own depth (distance 0); the pipeline's
// fixed-function depth can differ from the splat's by a rounding step or two, hence the
// tolerance. A mesh in front leaves a depth no point is near, and the pixel keeps kRasterEmpty.
// Each pixel is a uvec2 as the raster words are: x the index, y the distance.
#include "raster_common.glsl"

layout(local_size_x = kRasterWorkgroupSize) in;
layout(std430, binding = kBindingRasterDepths) readonly buffer Depths {
  uint depths[];
};
layout(std430, binding = kBindingRasterIndices) buffer Indices {
  uvec2 matches[];
};

// The depth attachment's texel as copied to a buffer (constant_id 1): kRasterDepthFloat or
// kRasterDepthUnorm24 (X8_D24: the depth in the low 24 bits, the top 8 undefined).
layout(constant_id = 1) const uint kDepthTexel = kRasterDepthFloat;
const uint kMatchSteps = 4u;

void main() {
  FOR_EACH_SURVIVOR(slot, v)
  const Splat s = splatOf(v);
  const float depth = uintBitsToFloat(s.depthBits);
  // The resolve's and the pipeline's rule: a point at depth 1 (the clear value) is not drawn.
  if (s.lo.x > s.hi.x || s.lo.y > s.hi.y || !(depth < 1.0)) continue;
  const bool unorm = kDepthTexel == kRasterDepthUnorm24;
  // Non-negative floats order as their bits: a distance in float steps, as in unorm steps.
  const int texel = int(unorm ? uint(round(depth * 16777215.0)) : s.depthBits);
  const uint mask = unorm ? 0x00FFFFFFu : 0xFFFFFFFFu;
  const uint index = inputIndex[slot - params.firstPoint];
  for (int y = s.lo.y; y <= s.hi.y; ++y)
    for (int x = s.lo.x; x <= s.hi.x; ++x) {
      const uint p = uint(y) * params.width + uint(x);
      const uint distance = uint(abs(int(depths[p] & mask) - texel));
      if (distance > kMatchSteps) continue;
      if (params.pass == kRasterPassDepth)
        atomicMin(matches[p].y, distance);
      else if (matches[p].y == distance)
        atomicMin(matches[p].x, index);
    }
  END_FOR_EACH_SURVIVOR
}

#version 460
// The compute rasterizer's words into the camera's colour and depth, one pixel per invocation:
// where a point won the pixel, its colour — its own, the word's payload, or the depth ramp's,
// computed from its view z (then the payload) as points.vert and points.frag compute it — and its depth (so meshes drawn after are tested against
// it, as against the pipeline's points); elsewhere the background and the depth clear value.
// Both are copied into the target's images in place of its clear (RenderTarget::begin).
#include "shared.h"
#include "points_color.glsl"
#include "srgb.glsl"

layout(local_size_x = kRasterWorkgroupSize) in;
layout(push_constant) uniform Params { RasterParams params; };
layout(std430, binding = kBindingRasterPixels) readonly buffer Pixels { uvec2 pixels[]; };
layout(std430, binding = kBindingRasterColors) writeonly buffer Colors { uint colors[]; };
layout(std430, binding = kBindingRasterDepths) writeonly buffer Depths { uint depths[]; };

// The depth image's texel (constant_id 0): kRasterDepthFloat (D32_SFLOAT) or kRasterDepthUnorm24
// (X8_D24_UNORM_PACK32), the two formats of which the spec requires one.
layout(constant_id = 0) const uint kDepthTexel = kRasterDepthFloat;

void main() {
  const uint n = params.width * params.height;
  const uint stride = gl_NumWorkGroups.x * gl_WorkGroupSize.x;
  for (uint i = gl_GlobalInvocationID.x; i < n; i += stride) {
    const uvec2 word = pixels[i];
    // The pipeline's points pass a LESS test against the cleared 1.0: so must these.
    const bool won = word.y != kRasterEmpty && uintBitsToFloat(word.y) < 1.0;
    const float depth = won ? uintBitsToFloat(word.y) : 1.0;
    if (!won)
      colors[i] = params.background;
    else if (params.pointColors != 0u)
      colors[i] = word.x;
    else
      colors[i] = packUnorm4x8(
          encodeSrgb(pointColor(depth01Of(uintBitsToFloat(word.x), params.depthRange))));
    if (params.resolveDepth == 0u) continue;
    if (kDepthTexel == kRasterDepthFloat)
      depths[i] = floatBitsToUint(depth);
    else
      depths[i] = uint(round(depth * 16777215.0));
  }
}

#version 460
// The compute rasterizer's words into the camera's colour and depth, four pixels per invocation
// (one 16-byte load per two words, one per four texels: a CPU device's lanes pay per access, not
// per byte): where a point won the pixel, its colour — its own, the word's payload, or the depth
// ramp's, computed from its view z (then the payload) as points.vert and points.frag compute
// it — and its depth (so meshes drawn after are tested against it, as against the pipeline's
// points); elsewhere the background and the depth clear value. Both are copied into the target's
// images in place of its clear (RenderTarget::begin). The buffers hold whole quads: the texels
// past the image's last pixel are written and never copied.
#include "points_color.glsl"
#include "shared.h"
#include "srgb.glsl"

layout(local_size_x = kRasterWorkgroupSize) in;
layout(push_constant) uniform Params {
  RasterParams params;
};
layout(std430, binding = kBindingRasterPixels) readonly buffer Pixels {
  uvec4 wordPairs[];
};
layout(std430, binding = kBindingRasterColors) writeonly buffer Colors {
  uvec4 colors[];
};
layout(std430, binding = kBindingRasterDepths) writeonly buffer Depths {
  uvec4 depths[];
};

// The depth image's texel (constant_id 0): kRasterDepthFloat (D32_SFLOAT) or kRasterDepthUnorm24
// (X8_D24_UNORM_PACK32), the two formats of which the spec requires one.
layout(constant_id = 0) const uint kDepthTexel = kRasterDepthFloat;

// One pixel's word (payload, depth bits): its colour texel, and its depth in `depth`.
uint resolve(uvec2 word, out float depth) {
  // The pipeline's points pass a LESS test against the cleared 1.0: so must these.
  const bool won = word.y != kRasterEmpty && uintBitsToFloat(word.y) < 1.0;
  depth = won ? uintBitsToFloat(word.y) : 1.0;
  if (!won) return params.background;
  if (params.pointColors != 0u) return word.x;
  return packUnorm4x8(
      encodeSrgb(pointColor(depth01Of(uintBitsToFloat(word.x), params.depthRange))));
}

uint depthTexel(float depth) {
  return kDepthTexel == kRasterDepthFloat ? floatBitsToUint(depth)
                                          : uint(round(depth * 16777215.0));
}

void main() {
  const uint quads = (params.width * params.height + 3u) / 4u;
  const uint stride = gl_NumWorkGroups.x * gl_WorkGroupSize.x;
  for (uint q = gl_GlobalInvocationID.x; q < quads; q += stride) {
    const uvec4 ab = wordPairs[2u * q], cd = wordPairs[2u * q + 1u];
    vec4 depth;
    colors[q] = uvec4(resolve(ab.xy, depth.x), resolve(ab.zw, depth.y), resolve(cd.xy, depth.z),
                      resolve(cd.zw, depth.w));
    if (params.resolveDepth != 0u)
      depths[q] =
          uvec4(depthTexel(depth.x), depthTexel(depth.y), depthTexel(depth.z), depthTexel(depth.w));
  }
}

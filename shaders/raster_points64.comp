#version 460
// The compute rasterizer with 64-bit atomics: every covered pixel keeps
// min(depth << 32 | payload) (shared.h, "Compute raster").
#extension GL_EXT_shader_atomic_int64 : require
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require
#include "raster_common.glsl"

layout(local_size_x = kRasterWorkgroupSize) in;
layout(std430, binding = kBindingRasterPixels) buffer Pixels { uint64_t pixels[]; };

void main() {
  FOR_EACH_SURVIVOR(slot, v)
    const Splat s = splatOf(v);
    if (s.lo.x > s.hi.x || s.lo.y > s.hi.y) continue;
    const uint64_t word = (uint64_t(s.depthBits) << 32) | uint64_t(payloadOf(slot, v));
    for (int y = s.lo.y; y <= s.hi.y; ++y)
      for (int x = s.lo.x; x <= s.hi.x; ++x)
        atomicMin(pixels[uint(y) * params.width + uint(x)], word);
  END_FOR_EACH_SURVIVOR
}

#version 460
// The compute rasterizer for a device without 64-bit atomics, in two passes over the same
// survivors: the nearest depth of each pixel, then the lowest payload of those at that depth. The
// words end as the 64-bit kernel leaves them (shared.h, "Compute raster").
#include "raster_common.glsl"

layout(local_size_x = kRasterWorkgroupSize) in;
layout(std430, binding = kBindingRasterPixels) buffer Pixels { uvec2 pixels[]; };

void main() {
  FOR_EACH_SURVIVOR(slot, v)
    const Splat s = splatOf(v);
    if (s.lo.x > s.hi.x || s.lo.y > s.hi.y) continue;
    const uint payload = params.pass == kRasterPassDepth ? 0u : payloadOf(slot, v);
    for (int y = s.lo.y; y <= s.hi.y; ++y)
      for (int x = s.lo.x; x <= s.hi.x; ++x) {
        const uint p = uint(y) * params.width + uint(x);
        if (params.pass == kRasterPassDepth)
          atomicMin(pixels[p].y, s.depthBits);
        else if (pixels[p].y == s.depthBits)
          atomicMin(pixels[p].x, payload);
      }
  END_FOR_EACH_SURVIVOR
}

// GPU time of a frame's stages from timestamp queries: frame start, after the cull, after the
// draw, after the copies back (kFrameTimestamps queries, written by the frame's recorder).
#pragma once

#include "gpu/context.h"

namespace lookout::gpu {

inline constexpr uint32_t kFrameTimestamps = 4;

struct GpuTimes {
  bool valid = false;  // false when the queue has no timestamps
  double cullMs = 0, drawMs = 0, copyMs = 0;
};

// Waits for and reads the pool's kFrameTimestamps results, masked to the queue's valid bits and
// scaled by timestampPeriod.
GpuTimes readFrameTimes(const Context& ctx, VkQueryPool pool);

}  // namespace lookout::gpu

#include "gpu/frame_timer.h"

#include "gpu/check.h"

namespace lookout::gpu {

GpuTimes readFrameTimes(const Context& ctx, VkQueryPool pool) {
  uint64_t ticks[kFrameTimestamps] = {};
  VK_CHECK(vkGetQueryPoolResults(ctx.device, pool, 0, kFrameTimestamps, sizeof(ticks), ticks,
                                 sizeof(uint64_t),
                                 VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT));
  // Bits above timestampValidBits are undefined (VkQueueFamilyProperties).
  const uint32_t bits = ctx.timestampValidBits;
  if (bits < 64)
    for (uint64_t& t : ticks) t &= (uint64_t(1) << bits) - 1;
  const double msPerTick = ctx.properties.limits.timestampPeriod * 1e-6;
  GpuTimes times;
  times.valid = true;
  times.cullMs = double(ticks[1] - ticks[0]) * msPerTick;
  times.drawMs = double(ticks[2] - ticks[1]) * msPerTick;
  times.copyMs = double(ticks[3] - ticks[2]) * msPerTick;
  return times;
}

}  // namespace lookout::gpu

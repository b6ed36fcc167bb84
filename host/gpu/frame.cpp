#include "gpu/frame.h"

#include "vk/check.h"
#include "vk/debug_utils.h"
#include "vk/vk_objects.h"

#include <chrono>

namespace lookout::gpu {

Frame::Frame(std::initializer_list<Pass*> passes) {
  for (Pass* p : passes)
    if (p) passes_.push_back(p);
}

double Frame::run(Submitter& submitter) const {
  VkCommandBuffer cmd = submitter.begin();
  for (Pass* p : passes_) {
    if (!p->label()) {
      p->record(cmd);
      continue;
    }
    const DebugLabel label(submitter.context(), cmd, p->label());
    p->record(cmd);
  }
  const auto start = std::chrono::steady_clock::now();
  submitter.submitAndWait();
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  for (Pass* p : passes_) p->collect();
  return ms;
}

FrameClock::FrameClock(const Context& ctx) : ctx_(ctx) {
  if (ctx.timestampValidBits > 0)
    pool_ = makeQueryPool(ctx, VK_QUERY_TYPE_TIMESTAMP, 4, "frame clock");
  const VkPipelineStageFlags2 stages[4] = {
      VK_PIPELINE_STAGE_2_TOP_OF_PIPE_BIT, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
      // The view's last work is a draw (the meshes, or the compute raster's resolve) writing the
      // colour target; ALL_GRAPHICS would be a coarser mark (best practices).
      VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_PIPELINE_STAGE_2_COPY_BIT};
  for (uint32_t i = 0; i < 4; ++i) {
    marks_[i].clock = this;
    marks_[i].index = i;
    marks_[i].stage = stages[i];
  }
}

void FrameClock::Mark::record(VkCommandBuffer cmd) {
  if (!clock->pool_) return;
  if (index == 0) vkCmdResetQueryPool(cmd, clock->pool_, 0, 4);
  vkCmdWriteTimestamp2(cmd, stage, clock->pool_, index);
}

GpuTimes FrameClock::times() const {
  GpuTimes times;
  if (!pool_) return times;
  uint64_t ticks[4] = {};
  VK_CHECK(vkGetQueryPoolResults(ctx_.device, pool_, 0, 4, sizeof(ticks), ticks, sizeof(uint64_t),
                                 VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT));
  // Bits above timestampValidBits are undefined (VkQueueFamilyProperties).
  const uint32_t bits = ctx_.timestampValidBits;
  if (bits < 64)
    for (uint64_t& t : ticks) t &= (uint64_t(1) << bits) - 1;
  const double msPerTick = ctx_.properties.limits.timestampPeriod * 1e-6;
  times.valid = true;
  times.cullMs = double(ticks[1] - ticks[0]) * msPerTick;
  times.drawMs = double(ticks[2] - ticks[1]) * msPerTick;
  times.copyMs = double(ticks[3] - ticks[2]) * msPerTick;
  return times;
}

InvocationCounter::InvocationCounter(const Context& ctx) : ctx_(ctx) {
  if (ctx.features.pipelineStatisticsQuery)
    pool_ = makeQueryPool(ctx, VK_QUERY_TYPE_PIPELINE_STATISTICS, 1, "invocation counter",
                          VK_QUERY_PIPELINE_STATISTIC_COMPUTE_SHADER_INVOCATIONS_BIT);
}

void InvocationCounter::begin(VkCommandBuffer cmd) const {
  if (!pool_) return;
  vkCmdResetQueryPool(cmd, pool_, 0, 1);
  vkCmdBeginQuery(cmd, pool_, 0, 0);
}

void InvocationCounter::end(VkCommandBuffer cmd) const {
  if (pool_) vkCmdEndQuery(cmd, pool_, 0);
}

uint64_t InvocationCounter::count() const {
  if (!pool_) return 0;
  uint64_t invocations = 0;
  VK_CHECK(vkGetQueryPoolResults(ctx_.device, pool_, 0, 1, sizeof(invocations), &invocations,
                                 sizeof(uint64_t),
                                 VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT));
  return invocations;
}

}  // namespace lookout::gpu

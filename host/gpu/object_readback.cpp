#include "gpu/object_readback.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>

namespace lookout::gpu {

namespace {

constexpr VkDeviceSize kCmdSize = sizeof(DrawIndexedCmd);

}  // namespace

ObjectReadback::ObjectReadback(const Context& ctx) : ctx_(ctx) {
  stats_ = Buffer(ctx, sizeof(ObjectStats), VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUse::Readback);
}

void ObjectReadback::set(const Objects& objects, DrawPath path,
                         std::vector<DrawIndexedCmd>* commands) {
  objects_ = &objects;
  path_ = path;
  commands_ = commands;
  // The previous frame has finished: its buffers can be replaced.
  if (counts_.size < objects.drawCounts().size)
    counts_ = Buffer(ctx_, objects.drawCounts().size, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                     MemoryUse::Readback);
  if (commands && commandsReadback_.size < objects.commands().size)
    commandsReadback_ = Buffer(ctx_, objects.commands().size, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                               MemoryUse::Readback);
}

void ObjectReadback::record(VkCommandBuffer cmd) {
  const Objects& o = *objects_;
  const uint32_t calls = std::max(1u, o.callCount());
  copyBuffer(cmd, o.stats(), stats_, 0, sizeof(ObjectStats));
  copyBuffer(cmd, o.drawCounts(), counts_, 0, VkDeviceSize(calls) * sizeof(uint32_t));
  // The whole command range: how many are packed is known on the host only afterwards.
  if (commands_)
    copyBuffer(cmd, o.commands(), commandsReadback_, 0, VkDeviceSize(o.count()) * kCmdSize);
  // The copies' writes -> the host's reads after the fence.
  memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
}

void ObjectReadback::collect() {
  const Objects& o = *objects_;
  const uint32_t count = o.count();
  ObjectResult result;
  std::memcpy(&result.stats, stats_.mapped, sizeof(ObjectStats));
  const uint32_t calls = std::max(1u, o.callCount());
  const auto* counts = static_cast<const uint32_t*>(counts_.mapped);
  uint64_t total = 0;
  for (uint32_t k = 0; k < calls; ++k) total += counts[k];
  if (total != result.stats.kept || result.stats.kept > count)
    throw std::runtime_error("the objects cull reported " + std::to_string(result.stats.kept) +
                             " kept of " + std::to_string(count) + " but draw counts adding to " +
                             std::to_string(total));
  result.drawCount = uint32_t(total);
  if (commands_) {
    const auto* data = static_cast<const DrawIndexedCmd*>(commandsReadback_.mapped);
    commands_->assign(data, data + (path_ == DrawPath::IndirectCount ? result.drawCount : count));
  }
  result.path = path_;
  result_ = result;
}

}  // namespace lookout::gpu

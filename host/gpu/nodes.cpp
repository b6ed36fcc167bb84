#include "gpu/nodes.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace lookout::gpu {

namespace {

// A zero-size buffer is invalid (VUID-VkBufferCreateInfo-size-00912): at least 16 bytes.
Buffer storage(const Context& ctx, VkDeviceSize bytes, VkBufferUsageFlags extra) {
  return Buffer(ctx, std::max<VkDeviceSize>(bytes, 16), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | extra,
                MemoryUse::DeviceLocal);
}

}  // namespace

Nodes::Nodes(const Context& ctx, std::span<const glm::vec4> spheres,
             std::span<const float> spacings) {
  if (spheres.size() != spacings.size())
    throw std::invalid_argument("Nodes: " + std::to_string(spheres.size()) + " spheres but " +
                                std::to_string(spacings.size()) + " spacings");
  const uint64_t n = spheres.size();
  const VkDeviceSize range = ctx.properties.limits.maxStorageBufferRange;
  // The largest binding per node is its sphere or its test (16 bytes each).
  if (n > UINT32_MAX || n * sizeof(NodeTest) > range)
    throw std::runtime_error(
        std::to_string(n) + " nodes need " + std::to_string(n * sizeof(NodeTest)) +
        " bytes of tests, more than one storage binding holds on this device (" +
        std::to_string(range) + " bytes)");
  count_ = uint32_t(n);
  maxWorkGroups_ = ctx.properties.limits.maxComputeWorkGroupCount[0];
  spheres_ = storage(ctx, n * sizeof(glm::vec4), VK_BUFFER_USAGE_TRANSFER_DST_BIT);
  spacings_ = storage(ctx, n * sizeof(float), VK_BUFFER_USAGE_TRANSFER_DST_BIT);
  tests_ = storage(ctx, n * sizeof(NodeTest), VK_BUFFER_USAGE_TRANSFER_SRC_BIT);
  Submitter uploads(ctx);  // one-shot staging copies, outside any frame
  upload(ctx, uploads, spheres_, std::as_bytes(spheres));
  upload(ctx, uploads, spacings_, std::as_bytes(spacings));
}

}  // namespace lookout::gpu

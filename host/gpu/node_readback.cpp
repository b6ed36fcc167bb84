#include "gpu/node_readback.h"

#include <algorithm>

namespace lookout::gpu {

void NodeReadback::set(const Nodes& nodes, std::vector<NodeTest>* tests) {
  nodes_ = &nodes;
  tests_ = tests;
  // The previous frame has finished: its buffer can be replaced.
  if (readback_.size < nodes.tests().size)
    readback_ =
        Buffer(ctx_, nodes.tests().size, VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUse::Readback);
}

void NodeReadback::record(VkCommandBuffer cmd) {
  copyBuffer(cmd, nodes_->tests(), readback_, 0, VkDeviceSize(nodes_->count()) * sizeof(NodeTest));
  // The copy's writes -> the host's reads after the fence.
  memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
}

void NodeReadback::collect() {
  const auto* data = static_cast<const NodeTest*>(readback_.mapped);
  tests_->assign(data, data + nodes_->count());
}

}  // namespace lookout::gpu

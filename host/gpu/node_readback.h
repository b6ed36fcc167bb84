// The node cull's tests brought back to the host: one gpu::NodeTest per node, in node order.
#pragma once

#include "gpu/nodes.h"
#include "gpu/pass.h"
#include "shared.h"
#include "vk/resources.h"

#include <vector>

namespace lookout::gpu {

class NodeReadback : public Pass {
 public:
  explicit NodeReadback(const Context& ctx) : ctx_(ctx) {}
  // This frame's nodes and where their tests go after the fence; both must outlive the frame.
  void set(const Nodes& nodes, std::vector<NodeTest>* tests);
  void record(VkCommandBuffer cmd) override;
  const char* label() const override { return "node readback"; }
  void collect() override;

 private:
  const Context& ctx_;
  const Nodes* nodes_ = nullptr;
  std::vector<NodeTest>* tests_ = nullptr;
  Buffer readback_;
};

}  // namespace lookout::gpu

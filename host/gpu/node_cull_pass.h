// The node cull as a pass of the frame (shaders/node_cull.comp): every node of an octree index
// through the article's sphere test (the objects cull's classifySphere) and the level-of-detail
// test, one gpu::NodeTest per node in the nodes' tests buffer (gpu/nodes.h). One dispatch, no
// compaction: the host walks the tree on the tests (index::selectNodes). Its own barriers: the
// previous frame's copy of the tests -> its writes, and its writes -> this frame's copy.
#pragma once

#include "gpu/nodes.h"
#include "gpu/pass.h"
#include "vk/descriptors.h"
#include "vk/owned.h"

namespace lookout::gpu {

class NodeCullPass : public Pass {
 public:
  explicit NodeCullPass(const Context& ctx);
  // This frame's nodes (they must outlive it) and camera; params.count is set from the nodes.
  void set(const Nodes& nodes, const NodeCullParams& params);
  void record(VkCommandBuffer cmd) override;
  const char* label() const override { return "node cull"; }

 private:
  PipelineBindings bindings_;  // the spheres, the spacings, the tests
  vk::Pipeline pipeline_;
  const Nodes* nodes_ = nullptr;
  NodeCullParams params_{};
};

}  // namespace lookout::gpu

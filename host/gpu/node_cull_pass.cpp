#include "gpu/node_cull_pass.h"

#include "vk/embedded_shaders.h"
#include "vk/vk_objects.h"

#include <algorithm>

namespace lookout::gpu {

namespace {

constexpr VkDescriptorType kStorage = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;

}  // namespace

NodeCullPass::NodeCullPass(const Context& ctx)
    : bindings_(ctx, VK_PIPELINE_BIND_POINT_COMPUTE, VK_SHADER_STAGE_COMPUTE_BIT,
                {{kBindingNodeSpheres, kStorage},
                 {kBindingNodeSpacings, kStorage},
                 {kBindingNodeTests, kStorage}},
                sizeof(NodeCullParams)) {
  pipeline_ = makeComputePipeline(ctx, bindings_.layout(), spirv::nodeCullComp());
}

void NodeCullPass::set(const Nodes& nodes, const NodeCullParams& params) {
  nodes_ = &nodes;
  params_ = params;
  params_.count = nodes.count();
}

void NodeCullPass::record(VkCommandBuffer cmd) {
  const Nodes& n = *nodes_;
  // The previous frame's copy of the tests (transfer read) -> this frame's writes of them:
  // write-after-read needs only the execution dependency.
  memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_NONE,
                VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_NONE);
  const uint64_t groups =
      (uint64_t(n.count()) + kNodeCullWorkgroupSize - 1) / kNodeCullWorkgroupSize;
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_);
  bindings_.bind(cmd,
                 {bufferRange(n.spheres()), bufferRange(n.spacings()), bufferRange(n.tests())});
  bindings_.pushConstants(cmd, &params_, sizeof(params_));
  // Capped at the device's limit; the shader's grid-stride loop covers the rest.
  if (groups > 0) vkCmdDispatch(cmd, uint32_t(std::min<uint64_t>(groups, n.maxWorkGroups())), 1, 1);
  // The cull's writes of the tests -> the readback's copy of them.
  memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
}

}  // namespace lookout::gpu

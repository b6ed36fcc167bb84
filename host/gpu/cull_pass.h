// The compute pass of shaders/cull_points.comp: p_view = Tr p for every point, kept iff
// (p - eye).Out > t, survivors appended to a vertex buffer and counted into a DrawCmd.
#pragma once

#include "gpu/resources.h"
#include "shared.h"

namespace lookout::gpu {

class CullPass {
 public:
  explicit CullPass(const Context& ctx);
  ~CullPass();
  CullPass(const CullPass&) = delete;
  CullPass& operator=(const CullPass&) = delete;

  // Points the descriptor set at the buffers (each bound whole).
  void bind(const Buffer& pointsIn, const Buffer& survivors, const Buffer& drawCmd,
            const Buffer& stats, const Buffer& survivorIndex);
  // Records the dispatch. The caller has reset drawCmd/stats and barriered them (see
  // PointRenderer). Groups are capped at maxComputeWorkGroupCount[0]; the shader strides.
  void record(VkCommandBuffer cmd, const CullParams& params) const;

 private:
  const Context& ctx_;
  VkDescriptorSetLayout setLayout_ = VK_NULL_HANDLE;
  VkPipelineLayout layout_ = VK_NULL_HANDLE;
  VkPipeline pipeline_ = VK_NULL_HANDLE;
  VkDescriptorPool pool_ = VK_NULL_HANDLE;
  VkDescriptorSet set_ = VK_NULL_HANDLE;
  void release();
};

}  // namespace lookout::gpu

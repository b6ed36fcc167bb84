#include "gpu/pipeline_raster.h"

#include "vk/embedded_shaders.h"
#include "vk/graphics_pipeline.h"
#include "vk/vk_objects.h"

#include <algorithm>
#include <stdexcept>

namespace lookout::gpu {

PipelineRaster::PipelineRaster(const Context& ctx) : ctx_(ctx) {
  maxPointSize_ = ctx.features.largePoints ? ctx.properties.limits.pointSizeRange[1] : 1.0f;
  const VkDescriptorSetLayoutBinding bindings[2] = {
      layoutBinding(kBindingSurvivorInputIndex, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
                    VK_SHADER_STAGE_VERTEX_BIT),
      layoutBinding(kBindingPointColors, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
                    VK_SHADER_STAGE_VERTEX_BIT)};
  setLayout_ = makeSetLayout(ctx.device, bindings);
  layout_ = makePipelineLayout(ctx.device, {setLayout_},
                               {{VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(DrawParams)}});
  GraphicsPipelineDesc desc;
  desc.vert = spirv::pointsVert();
  desc.frag = spirv::pointsFrag();
  desc.colorFormat = kTargetColorFormat;
  desc.depthFormat = targetDepthFormat(ctx);
  pipeline_ = createGraphicsPipeline(ctx, layout_, desc);
}

void PipelineRaster::bindCull(const RasterBindings& b) {
  chunks_ = b.chunks;
  pointColors_ = b.colors != nullptr;
  chunkSets_.clear();
  pool_.reset();
  if (chunks_.empty()) return;
  const uint32_t n = uint32_t(chunks_.size());
  pool_ = makeDescriptorPool(ctx_.device, n, {{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 2 * n}});
  for (const Chunk& k : chunks_) {
    const VkDescriptorSet set = allocateSet(ctx_.device, pool_, setLayout_);
    chunkSets_.push_back(set);
    const VkDeviceSize first = VkDeviceSize(k.firstPoint) * 4, bytes = VkDeviceSize(k.count) * 4;
    writeBufferDescriptor(ctx_.device, set, kBindingSurvivorInputIndex,
                          VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, b.survivorIndex->handle, first, bytes);
    // Without colours the binding is never read; it is bound to something valid all the same.
    writeBufferDescriptor(ctx_.device, set, kBindingPointColors, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
                          (b.colors ? b.colors : b.survivorIndex)->handle, first, bytes);
  }
}

void PipelineRaster::recordInTarget(VkCommandBuffer cmd, const RenderTarget& target) {
  const PointDraw& draw = draw_;
  if (target.depthFormat() != targetDepthFormat(ctx_))
    throw std::runtime_error("PipelineRaster: the target's depth format is not the pipeline's");
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_);
  if (draw.segments == 0) return;
  if (chunks_.empty()) throw std::logic_error("PipelineRaster: bindCull before the first frame");
  DrawParams p = draw.params;
  p.pointSize = std::min(p.pointSize, maxPointSize_);
  p.pointColors = pointColors_ ? 1u : 0u;
  VkDeviceSize offset = 0;
  vkCmdBindVertexBuffers(cmd, 0, 1, draw.survivors->handle.ptr(), &offset);
  // One multi-draw when the device has multiDrawIndirect (at most maxDrawIndirectCount per
  // call), else one call per command; draws run in order, so points stay in input order.
  const uint32_t perCall =
      ctx_.features.multiDrawIndirect ? ctx_.properties.limits.maxDrawIndirectCount : 1u;
  for (size_t c = 0; c < chunks_.size(); ++c) {
    const Chunk& k = chunks_[c];
    p.firstPoint = k.firstPoint;
    vkCmdPushConstants(cmd, layout_, VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(p), &p);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_, 0, 1, &chunkSets_[c], 0,
                            nullptr);
    const uint32_t end = k.firstSegment + k.segments;
    for (uint32_t first = k.firstSegment; first < end; first += perCall)
      vkCmdDrawIndirect(cmd, draw.drawCmds->handle, VkDeviceSize(first) * sizeof(DrawCmd),
                        std::min(perCall, end - first), sizeof(DrawCmd));
  }
}

}  // namespace lookout::gpu

#include "gpu/draw_pass.h"

#include "gpu/check.h"
#include "gpu/embedded_shaders.h"
#include "gpu/graphics_pipeline.h"

#include <algorithm>
#include <string>

namespace lookout::gpu {

DrawPass::DrawPass(const Context& ctx, uint32_t width, uint32_t height)
    : ctx_(ctx), target_(ctx, width, height) {
  maxPointSize_ = ctx.features.largePoints ? ctx.properties.limits.pointSizeRange[1] : 1.0f;
  try {
    VkPushConstantRange push = {VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(DrawParams)};
    VkPipelineLayoutCreateInfo layoutInfo = {VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    layoutInfo.pushConstantRangeCount = 1;
    layoutInfo.pPushConstantRanges = &push;
    VK_CHECK(vkCreatePipelineLayout(ctx.device, &layoutInfo, nullptr, &layout_));
    GraphicsPipelineDesc desc;
    desc.vert = spirv::pointsVert();
    desc.frag = spirv::pointsFrag();
    desc.colorFormat = target_.colorFormat();
    desc.depthFormat = target_.depthFormat();
    pipeline_ = createGraphicsPipeline(ctx, layout_, desc);
  } catch (...) {
    release();
    throw;
  }
}

DrawPass::~DrawPass() {
  release();
}

void DrawPass::release() {
  if (pipeline_) vkDestroyPipeline(ctx_.device, pipeline_, nullptr);
  if (layout_) vkDestroyPipelineLayout(ctx_.device, layout_, nullptr);
  pipeline_ = VK_NULL_HANDLE;
  layout_ = VK_NULL_HANDLE;
}

void DrawPass::record(VkCommandBuffer cmd, const Buffer& survivors, const Buffer& drawCmds,
                      uint32_t drawCount, const DrawParams& params, const vec4& background) const {
  target_.begin(cmd, background);
  recordPoints(cmd, survivors, drawCmds, drawCount, params);
  target_.end(cmd);
}

void DrawPass::recordPoints(VkCommandBuffer cmd, const Buffer& survivors, const Buffer& drawCmds,
                            uint32_t drawCount, const DrawParams& params) const {
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_);
  DrawParams p = params;
  p.pointSize = std::min(p.pointSize, maxPointSize_);
  vkCmdPushConstants(cmd, layout_, VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(p), &p);
  VkDeviceSize offset = 0;
  vkCmdBindVertexBuffers(cmd, 0, 1, &survivors.handle, &offset);
  // One multi-draw when the device has multiDrawIndirect (at most maxDrawIndirectCount per
  // call), else one call per command; draws run in order, so points stay in input order.
  const uint32_t perCall =
      ctx_.features.multiDrawIndirect ? ctx_.properties.limits.maxDrawIndirectCount : 1u;
  for (uint32_t first = 0; first < drawCount; first += perCall)
    vkCmdDrawIndirect(cmd, drawCmds.handle, VkDeviceSize(first) * sizeof(DrawCmd),
                      std::min(perCall, drawCount - first), sizeof(DrawCmd));
}

}  // namespace lookout::gpu

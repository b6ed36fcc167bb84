#include "gpu/pipeline_raster.h"

#include "gpu/embedded_shaders.h"
#include "gpu/graphics_pipeline.h"
#include "gpu/vk_objects.h"

#include <algorithm>
#include <stdexcept>

namespace lookout::gpu {

PipelineRaster::PipelineRaster(const Context& ctx) : ctx_(ctx) {
  maxPointSize_ = ctx.features.largePoints ? ctx.properties.limits.pointSizeRange[1] : 1.0f;
  layout_ =
      makePipelineLayout(ctx.device, {}, {{VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(DrawParams)}});
  GraphicsPipelineDesc desc;
  desc.vert = spirv::pointsVert();
  desc.frag = spirv::pointsFrag();
  desc.colorFormat = kTargetColorFormat;
  desc.depthFormat = targetDepthFormat(ctx);
  pipeline_ = createGraphicsPipeline(ctx, layout_, desc);
}

void PipelineRaster::recordInTarget(VkCommandBuffer cmd, const RenderTarget& target) {
  const PointDraw& draw = draw_;
  if (target.depthFormat() != targetDepthFormat(ctx_))
    throw std::runtime_error("PipelineRaster: the target's depth format is not the pipeline's");
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_);
  DrawParams p = draw.params;
  p.pointSize = std::min(p.pointSize, maxPointSize_);
  vkCmdPushConstants(cmd, layout_, VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(p), &p);
  VkDeviceSize offset = 0;
  vkCmdBindVertexBuffers(cmd, 0, 1, draw.survivors->handle.ptr(), &offset);
  // One multi-draw when the device has multiDrawIndirect (at most maxDrawIndirectCount per
  // call), else one call per command; draws run in order, so points stay in input order.
  const uint32_t perCall =
      ctx_.features.multiDrawIndirect ? ctx_.properties.limits.maxDrawIndirectCount : 1u;
  for (uint32_t first = 0; first < draw.segments; first += perCall)
    vkCmdDrawIndirect(cmd, draw.drawCmds->handle, VkDeviceSize(first) * sizeof(DrawCmd),
                      std::min(perCall, draw.segments - first), sizeof(DrawCmd));
}

}  // namespace lookout::gpu

#include "gpu/pipeline_raster.h"

#include "vk/embedded_shaders.h"
#include "vk/graphics_pipeline.h"
#include "vk/vk_objects.h"

#include <algorithm>
#include <stdexcept>

namespace lookout::gpu {

PipelineRaster::PipelineRaster(const Context& ctx)
    : ctx_(ctx),
      bindings_(ctx, VK_PIPELINE_BIND_POINT_GRAPHICS, VK_SHADER_STAGE_VERTEX_BIT,
                {{kBindingSurvivorInputIndex, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER},
                 {kBindingPointColors, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER}},
                sizeof(DrawParams)) {
  maxPointSize_ = ctx.features.largePoints ? ctx.properties.limits.pointSizeRange[1] : 1.0f;
  GraphicsPipelineDesc desc;
  desc.vert = spirv::pointsVert();
  desc.frag = spirv::pointsFrag();
  desc.colorFormat = kTargetColorFormat;
  desc.depthFormat = targetDepthFormat(ctx);
  pipeline_ = createGraphicsPipeline(ctx, bindings_.layout(), desc);
}

void PipelineRaster::bindCull(const RasterBindings& b) {
  cull_ = b;
}

void PipelineRaster::recordInTarget(VkCommandBuffer cmd, const RenderTarget& target) {
  const PointDraw& draw = draw_;
  if (target.depthFormat() != targetDepthFormat(ctx_))
    throw std::runtime_error("PipelineRaster: the target's depth format is not the pipeline's");
  const DebugLabel label(ctx_, cmd, "pipeline raster");
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_);
  if (draw.segments == 0) return;
  if (cull_.chunks.empty())
    throw std::logic_error("PipelineRaster: bindCull before the first frame");
  DrawParams p = draw.params;
  p.pointSize = std::min(p.pointSize, maxPointSize_);
  p.pointColors = cull_.colors ? 1u : 0u;
  VkDeviceSize offset = 0;
  vkCmdBindVertexBuffers(cmd, 0, 1, draw.survivors->handle.ptr(), &offset);
  // One multi-draw when the device has multiDrawIndirect (at most maxDrawIndirectCount per
  // call), else one call per command; draws run in order, so points stay in input order.
  const uint32_t perCall =
      ctx_.features.multiDrawIndirect ? ctx_.properties.limits.maxDrawIndirectCount : 1u;
  for (const Chunk& k : cull_.chunks) {
    p.firstPoint = k.firstPoint;
    bindings_.pushConstants(cmd, &p, sizeof(p));
    const VkDeviceSize index = VkDeviceSize(k.firstPoint) * 4, bytes = VkDeviceSize(k.count) * 4;
    // Without colours the binding is never read; it is bound to something valid all the same.
    bindings_.bind(
        cmd, {bufferRange(*cull_.survivorIndex, index, bytes),
              bufferRange(cull_.colors ? *cull_.colors : *cull_.survivorIndex, index, bytes)});
    const uint32_t end = k.firstSegment + k.segments;
    for (uint32_t first = k.firstSegment; first < end; first += perCall)
      vkCmdDrawIndirect(cmd, draw.drawCmds->handle, VkDeviceSize(first) * sizeof(DrawCmd),
                        std::min(perCall, end - first), sizeof(DrawCmd));
  }
}

}  // namespace lookout::gpu

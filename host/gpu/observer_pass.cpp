#include "gpu/observer_pass.h"

#include "gpu/object_observer_draw.h"
#include "vk/check.h"
#include "vk/embedded_shaders.h"
#include "vk/graphics_pipeline.h"
#include "vk/vk_objects.h"

#include <algorithm>
#include <cstring>

namespace lookout::gpu {

ObserverPass::ObserverPass(const Context& ctx, uint32_t width, uint32_t height)
    : target_(ctx, width, height),
      // The lines shader does not read the uniform.
      bindings_(ctx, VK_PIPELINE_BIND_POINT_GRAPHICS, VK_SHADER_STAGE_VERTEX_BIT,
                {{kBindingCullParams, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER}},
                sizeof(ObserverDrawParams)) {
  maxPointSize_ = ctx.features.largePoints ? ctx.properties.limits.pointSizeRange[1] : 1.0f;
  params_ = Buffer(ctx, sizeof(CullParams), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, MemoryUse::Upload);
  lines_ = Buffer(ctx, kMaxLineVertices * sizeof(vec4), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT,
                  MemoryUse::Upload);
  GraphicsPipelineDesc desc;
  desc.vert = spirv::observerPointsVert();
  desc.frag = spirv::observerFrag();
  desc.colorFormat = target_.colorFormat();
  desc.depthFormat = target_.depthFormat();
  pointsPipeline_ = createGraphicsPipeline(ctx, bindings_.layout(), desc);
  // The lines are the diagram: drawn over the points, never hidden by them.
  desc.vert = spirv::observerLinesVert();
  desc.topology = VK_PRIMITIVE_TOPOLOGY_LINE_LIST;
  desc.depthTest = false;
  linesPipeline_ = createGraphicsPipeline(ctx, bindings_.layout(), desc);
}

void ObserverPass::set(const Buffer& points, uint32_t count, const CullParams& camera,
                       const ObserverView& observer, const ObserverObjects* objects) {
  points_ = &points;
  count_ = count;
  camera_ = camera;
  observer_ = &observer;
  objects_ = objects ? std::optional<ObserverObjects>(*objects) : std::nullopt;
}

void ObserverPass::record(VkCommandBuffer cmd) {
  const Buffer& points = *points_;
  const uint32_t count = count_;
  const CullParams& camera = camera_;
  const ObserverView& observer = *observer_;
  const std::optional<ObserverObjects>& objects = objects_;
  // Host writes before the submission: vkQueueSubmit makes them visible to the device.
  std::memcpy(params_.mapped, &camera, sizeof(camera));
  const uint32_t lineVertices =
      uint32_t(std::min<size_t>(observer.lines.size(), kMaxLineVertices)) & ~1u;
  // No lines means no source at all (data() may be null, which memcpy may not take even for 0).
  if (lineVertices > 0)
    std::memcpy(lines_.mapped, observer.lines.data(), lineVertices * sizeof(vec4));

  ObserverDrawParams p{};
  p.viewProjection = projection(observer.view) * glm::mat4(transformOf(observer.camera));
  p.pointSize = std::min(observer.view.pointSize, maxPointSize_);
  p.pixelX = 2.0f / float(target_.width());
  p.pixelY = 2.0f / float(target_.height());

  target_.begin(cmd, observer.view.background);
  bindings_.bind(cmd, {bufferRange(params_, 0, sizeof(CullParams))});
  bindings_.pushConstants(cmd, &p, sizeof(p));
  const VkDeviceSize offset = 0;
  if (count > 0) {
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pointsPipeline_);
    vkCmdBindVertexBuffers(cmd, 0, 1, points.handle.ptr(), &offset);
    vkCmdDraw(cmd, count, 1, 0, 0);
  }
  // The meshes bind their own pipeline, layout and sets; the lines rebind this pass's below.
  // Same rendering scope: attachment writes are ordered by rasterization order, no barrier.
  if (objects)
    objects->draw->record(cmd, target_, p.viewProjection, glm::vec3(observer.camera.eye),
                          *objects->objects, objects->params);
  if (lineVertices > 0) {
    if (objects) {
      bindings_.bind(cmd, {bufferRange(params_, 0, sizeof(CullParams))});
      bindings_.pushConstants(cmd, &p, sizeof(p));
    }
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, linesPipeline_);
    vkCmdBindVertexBuffers(cmd, 0, 1, lines_.handle.ptr(), &offset);
    vkCmdDraw(cmd, lineVertices, kObserverLineInstances, 0, 0);
  }
  target_.end(cmd);
}

}  // namespace lookout::gpu

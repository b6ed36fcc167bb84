#include "gpu/observer_pass.h"

#include "gpu/check.h"
#include "gpu/embedded_shaders.h"
#include "gpu/graphics_pipeline.h"
#include "gpu/object_renderer.h"

#include <algorithm>
#include <cstring>

namespace lookout::gpu {

ObserverPass::ObserverPass(const Context& ctx, uint32_t width, uint32_t height)
    : ctx_(ctx), target_(ctx, width, height) {
  maxPointSize_ = ctx.features.largePoints ? ctx.properties.limits.pointSizeRange[1] : 1.0f;
  params_ = Buffer(ctx, sizeof(CullParams), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, MemoryUse::Upload);
  lines_ = Buffer(ctx, kMaxLineVertices * sizeof(vec4), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT,
                  MemoryUse::Upload);
  try {
    VkDescriptorSetLayoutBinding binding = {};
    binding.binding = kBindingCullParams;
    binding.descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
    binding.descriptorCount = 1;
    binding.stageFlags = VK_SHADER_STAGE_VERTEX_BIT;
    VkDescriptorSetLayoutCreateInfo setInfo = {VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    setInfo.bindingCount = 1;
    setInfo.pBindings = &binding;
    VK_CHECK(vkCreateDescriptorSetLayout(ctx.device, &setInfo, nullptr, &setLayout_));

    VkDescriptorPoolSize size = {VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1};
    VkDescriptorPoolCreateInfo poolInfo = {VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    poolInfo.maxSets = 1;
    poolInfo.poolSizeCount = 1;
    poolInfo.pPoolSizes = &size;
    VK_CHECK(vkCreateDescriptorPool(ctx.device, &poolInfo, nullptr, &pool_));
    VkDescriptorSetAllocateInfo allocInfo = {VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    allocInfo.descriptorPool = pool_;
    allocInfo.descriptorSetCount = 1;
    allocInfo.pSetLayouts = &setLayout_;
    VK_CHECK(vkAllocateDescriptorSets(ctx.device, &allocInfo, &set_));
    VkDescriptorBufferInfo bufferInfo = {params_.handle, 0, sizeof(CullParams)};
    VkWriteDescriptorSet write = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    write.dstSet = set_;
    write.dstBinding = kBindingCullParams;
    write.descriptorCount = 1;
    write.descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
    write.pBufferInfo = &bufferInfo;
    vkUpdateDescriptorSets(ctx.device, 1, &write, 0, nullptr);

    // One layout for both pipelines: the lines shader does not read the uniform.
    VkPushConstantRange push = {VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(ObserverDrawParams)};
    VkPipelineLayoutCreateInfo layoutInfo = {VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    layoutInfo.setLayoutCount = 1;
    layoutInfo.pSetLayouts = &setLayout_;
    layoutInfo.pushConstantRangeCount = 1;
    layoutInfo.pPushConstantRanges = &push;
    VK_CHECK(vkCreatePipelineLayout(ctx.device, &layoutInfo, nullptr, &layout_));

    GraphicsPipelineDesc desc;
    desc.vert = spirv::observerPointsVert();
    desc.frag = spirv::observerFrag();
    desc.colorFormat = target_.colorFormat();
    desc.depthFormat = target_.depthFormat();
    pointsPipeline_ = createGraphicsPipeline(ctx, layout_, desc);
    // The lines are the diagram: drawn over the points, never hidden by them.
    desc.vert = spirv::observerLinesVert();
    desc.topology = VK_PRIMITIVE_TOPOLOGY_LINE_LIST;
    desc.depthTest = false;
    linesPipeline_ = createGraphicsPipeline(ctx, layout_, desc);
  } catch (...) {
    release();
    throw;
  }
}

ObserverPass::~ObserverPass() {
  release();
}

void ObserverPass::release() {
  const VkDevice d = ctx_.device;
  if (linesPipeline_) vkDestroyPipeline(d, linesPipeline_, nullptr);
  if (pointsPipeline_) vkDestroyPipeline(d, pointsPipeline_, nullptr);
  if (layout_) vkDestroyPipelineLayout(d, layout_, nullptr);
  if (pool_) vkDestroyDescriptorPool(d, pool_, nullptr);  // frees the set
  if (setLayout_) vkDestroyDescriptorSetLayout(d, setLayout_, nullptr);
  linesPipeline_ = pointsPipeline_ = VK_NULL_HANDLE;
  layout_ = VK_NULL_HANDLE;
  pool_ = VK_NULL_HANDLE;
  setLayout_ = VK_NULL_HANDLE;
}

void ObserverPass::record(VkCommandBuffer cmd, const Buffer& points, uint32_t count,
                          const CullParams& camera, const ObserverView& observer,
                          const ObserverObjects* objects) {
  // Host writes before the submission: vkQueueSubmit makes them visible to the device.
  std::memcpy(params_.mapped, &camera, sizeof(camera));
  const uint32_t lineVertices =
      uint32_t(std::min<size_t>(observer.lines.size(), kMaxLineVertices)) & ~1u;
  std::memcpy(lines_.mapped, observer.lines.data(), lineVertices * sizeof(vec4));

  ObserverDrawParams p{};
  p.viewProjection = projection(observer.view) * glm::mat4(transformOf(observer.camera));
  p.pointSize = std::min(observer.view.pointSize, maxPointSize_);
  p.pixelX = 2.0f / float(target_.width());
  p.pixelY = 2.0f / float(target_.height());

  target_.begin(cmd, observer.view.background);
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_, 0, 1, &set_, 0, nullptr);
  vkCmdPushConstants(cmd, layout_, VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(p), &p);
  const VkDeviceSize offset = 0;
  if (count > 0) {
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pointsPipeline_);
    vkCmdBindVertexBuffers(cmd, 0, 1, &points.handle, &offset);
    vkCmdDraw(cmd, count, 1, 0, 0);
  }
  // The meshes bind their own pipeline, layout and sets; the lines rebind this pass's below.
  // Same rendering scope: attachment writes are ordered by rasterization order, no barrier.
  if (objects)
    objects->renderer.recordObserverDraw(cmd, target_, p.viewProjection,
                                         glm::vec3(observer.camera.eye), objects->params);
  if (lineVertices > 0) {
    if (objects) {
      vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_, 0, 1, &set_, 0,
                              nullptr);
      vkCmdPushConstants(cmd, layout_, VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(p), &p);
    }
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, linesPipeline_);
    vkCmdBindVertexBuffers(cmd, 0, 1, &lines_.handle, &offset);
    vkCmdDraw(cmd, lineVertices, kObserverLineInstances, 0, 0);
  }
  target_.end(cmd);
}

}  // namespace lookout::gpu

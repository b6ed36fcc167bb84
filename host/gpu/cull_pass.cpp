#include "gpu/cull_pass.h"

#include "gpu/check.h"
#include "gpu/embedded_shaders.h"

#include <algorithm>
#include <array>

namespace lookout::gpu {

CullPass::CullPass(const Context& ctx) : ctx_(ctx) {
  try {
    std::array<VkDescriptorSetLayoutBinding, 5> bindings{};
    const uint32_t numbers[] = {kBindingPointsIn, kBindingSurvivors, kBindingDrawCmd,
                                kBindingCullStats, kBindingSurvivorIndex};
    for (size_t i = 0; i < bindings.size(); ++i) {
      bindings[i].binding = numbers[i];
      bindings[i].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
      bindings[i].descriptorCount = 1;
      bindings[i].stageFlags = VK_SHADER_STAGE_COMPUTE_BIT;
    }
    VkDescriptorSetLayoutCreateInfo setInfo = {VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    setInfo.bindingCount = uint32_t(bindings.size());
    setInfo.pBindings = bindings.data();
    VK_CHECK(vkCreateDescriptorSetLayout(ctx.device, &setInfo, nullptr, &setLayout_));

    VkPushConstantRange push = {VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(CullParams)};
    VkPipelineLayoutCreateInfo layoutInfo = {VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    layoutInfo.setLayoutCount = 1;
    layoutInfo.pSetLayouts = &setLayout_;
    layoutInfo.pushConstantRangeCount = 1;
    layoutInfo.pPushConstantRanges = &push;
    VK_CHECK(vkCreatePipelineLayout(ctx.device, &layoutInfo, nullptr, &layout_));

    VkShaderModule module = createShaderModule(ctx.device, spirv::cullPointsComp());
    VkComputePipelineCreateInfo info = {VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
    info.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
    info.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
    info.stage.module = module;
    info.stage.pName = "main";
    info.layout = layout_;
    VkResult r =
        vkCreateComputePipelines(ctx.device, VK_NULL_HANDLE, 1, &info, nullptr, &pipeline_);
    vkDestroyShaderModule(ctx.device, module, nullptr);
    VK_CHECK(r);

    VkDescriptorPoolSize size = {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, uint32_t(bindings.size())};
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
  } catch (...) {
    release();
    throw;
  }
}

CullPass::~CullPass() {
  release();
}

void CullPass::release() {
  VkDevice d = ctx_.device;
  if (pool_) vkDestroyDescriptorPool(d, pool_, nullptr);  // frees set_
  if (pipeline_) vkDestroyPipeline(d, pipeline_, nullptr);
  if (layout_) vkDestroyPipelineLayout(d, layout_, nullptr);
  if (setLayout_) vkDestroyDescriptorSetLayout(d, setLayout_, nullptr);
  pool_ = VK_NULL_HANDLE;
  pipeline_ = VK_NULL_HANDLE;
  layout_ = VK_NULL_HANDLE;
  setLayout_ = VK_NULL_HANDLE;
}

void CullPass::bind(const Buffer& pointsIn, const Buffer& survivors, const Buffer& drawCmd,
                    const Buffer& stats, const Buffer& survivorIndex) {
  const Buffer* buffers[] = {&pointsIn, &survivors, &drawCmd, &stats, &survivorIndex};
  const uint32_t numbers[] = {kBindingPointsIn, kBindingSurvivors, kBindingDrawCmd,
                              kBindingCullStats, kBindingSurvivorIndex};
  std::array<VkDescriptorBufferInfo, 5> infos{};
  std::array<VkWriteDescriptorSet, 5> writes{};
  for (size_t i = 0; i < writes.size(); ++i) {
    infos[i] = {buffers[i]->handle, 0, VK_WHOLE_SIZE};
    writes[i] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    writes[i].dstSet = set_;
    writes[i].dstBinding = numbers[i];
    writes[i].descriptorCount = 1;
    writes[i].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    writes[i].pBufferInfo = &infos[i];
  }
  vkUpdateDescriptorSets(ctx_.device, uint32_t(writes.size()), writes.data(), 0, nullptr);
}

void CullPass::record(VkCommandBuffer cmd, const CullParams& params) const {
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_);
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout_, 0, 1, &set_, 0, nullptr);
  vkCmdPushConstants(cmd, layout_, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(params), &params);
  // Round up so the last partial group runs (the shader bounds-checks); cap at the device's
  // limit and let the shader's grid-stride loop cover the rest.
  const uint64_t needed = (uint64_t(params.count) + kCullWorkgroupSize - 1) / kCullWorkgroupSize;
  const uint32_t groups =
      uint32_t(std::min<uint64_t>(needed, ctx_.properties.limits.maxComputeWorkGroupCount[0]));
  if (groups > 0) vkCmdDispatch(cmd, groups, 1, 1);
}

}  // namespace lookout::gpu

#include "vk/vk_objects.h"

#include "vk/check.h"

namespace lookout::gpu {

vk::ShaderModule makeShaderModule(VkDevice device, std::span<const uint32_t> spirv) {
  VkShaderModuleCreateInfo info = {VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
  info.codeSize = spirv.size_bytes();
  info.pCode = spirv.data();
  VkShaderModule module = VK_NULL_HANDLE;
  VK_CHECK(vkCreateShaderModule(device, &info, nullptr, &module));
  return vk::ShaderModule(device, module);
}

VkDescriptorSetLayoutBinding layoutBinding(uint32_t binding, VkDescriptorType type,
                                           VkShaderStageFlags stages) {
  VkDescriptorSetLayoutBinding b = {};
  b.binding = binding;
  b.descriptorType = type;
  b.descriptorCount = 1;
  b.stageFlags = stages;
  return b;
}

vk::DescriptorSetLayout makeSetLayout(VkDevice device,
                                      std::span<const VkDescriptorSetLayoutBinding> bindings,
                                      VkDescriptorSetLayoutCreateFlags flags) {
  VkDescriptorSetLayoutCreateInfo info = {VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  info.flags = flags;
  info.bindingCount = uint32_t(bindings.size());
  info.pBindings = bindings.data();
  VkDescriptorSetLayout layout = VK_NULL_HANDLE;
  VK_CHECK(vkCreateDescriptorSetLayout(device, &info, nullptr, &layout));
  return vk::DescriptorSetLayout(device, layout);
}

vk::PipelineLayout makePipelineLayout(VkDevice device,
                                      std::initializer_list<VkDescriptorSetLayout> sets,
                                      std::initializer_list<VkPushConstantRange> pushes) {
  VkPipelineLayoutCreateInfo info = {VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  info.setLayoutCount = uint32_t(sets.size());
  info.pSetLayouts = sets.begin();
  info.pushConstantRangeCount = uint32_t(pushes.size());
  info.pPushConstantRanges = pushes.begin();
  VkPipelineLayout layout = VK_NULL_HANDLE;
  VK_CHECK(vkCreatePipelineLayout(device, &info, nullptr, &layout));
  return vk::PipelineLayout(device, layout);
}

vk::DescriptorPool makeDescriptorPool(VkDevice device, uint32_t maxSets,
                                      std::span<const VkDescriptorPoolSize> sizes) {
  VkDescriptorPoolCreateInfo info = {VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  info.maxSets = maxSets;
  info.poolSizeCount = uint32_t(sizes.size());
  info.pPoolSizes = sizes.data();
  VkDescriptorPool pool = VK_NULL_HANDLE;
  VK_CHECK(vkCreateDescriptorPool(device, &info, nullptr, &pool));
  return vk::DescriptorPool(device, pool);
}

VkDescriptorSet allocateSet(VkDevice device, VkDescriptorPool pool, VkDescriptorSetLayout layout) {
  VkDescriptorSetAllocateInfo info = {VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  info.descriptorPool = pool;
  info.descriptorSetCount = 1;
  info.pSetLayouts = &layout;
  VkDescriptorSet set = VK_NULL_HANDLE;
  VK_CHECK(vkAllocateDescriptorSets(device, &info, &set));
  return set;
}

vk::Pipeline makeComputePipeline(const Context& ctx, VkPipelineLayout layout,
                                 std::span<const uint32_t> spirv,
                                 const VkSpecializationInfo* specialization,
                                 VkPipelineShaderStageCreateFlags flags,
                                 std::source_location where) {
  const vk::ShaderModule module = makeShaderModule(ctx.device, spirv);
  VkComputePipelineCreateInfo info = {VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
  info.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
  info.stage.flags = flags;
  info.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
  info.stage.module = module;
  info.stage.pName = "main";
  info.stage.pSpecializationInfo = specialization;
  info.layout = layout;
  VkPipeline pipeline = VK_NULL_HANDLE;
  VK_CHECK(vkCreateComputePipelines(ctx.device, ctx.pipelineCache, 1, &info, nullptr, &pipeline));
  nameObject(ctx, VK_OBJECT_TYPE_PIPELINE, pipeline, siteName("compute pipeline", where));
  return vk::Pipeline(ctx.device, pipeline);
}

vk::QueryPool makeQueryPool(VkDevice device, VkQueryType type, uint32_t count,
                            VkQueryPipelineStatisticFlags statistics) {
  VkQueryPoolCreateInfo info = {VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
  info.queryType = type;
  info.queryCount = count;
  info.pipelineStatistics = statistics;
  VkQueryPool pool = VK_NULL_HANDLE;
  VK_CHECK(vkCreateQueryPool(device, &info, nullptr, &pool));
  return vk::QueryPool(device, pool);
}

}  // namespace lookout::gpu

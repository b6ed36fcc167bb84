#include "vk/vk_objects.h"

#include "vk/check.h"

namespace lookout::gpu {

vk::ShaderModule makeShaderModule(const Context& ctx, std::span<const uint32_t> spirv,
                                  const std::string& name) {
  VkShaderModuleCreateInfo info = {VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
  info.codeSize = spirv.size_bytes();
  info.pCode = spirv.data();
  return makeObject<vk::ShaderModule>(ctx, vkCreateShaderModule, "vkCreateShaderModule", info,
                                      VK_OBJECT_TYPE_SHADER_MODULE, name);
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

vk::DescriptorSetLayout makeSetLayout(const Context& ctx,
                                      std::span<const VkDescriptorSetLayoutBinding> bindings,
                                      VkDescriptorSetLayoutCreateFlags flags,
                                      const std::string& name) {
  VkDescriptorSetLayoutCreateInfo info = {VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  info.flags = flags;
  info.bindingCount = uint32_t(bindings.size());
  info.pBindings = bindings.data();
  return makeObject<vk::DescriptorSetLayout>(ctx, vkCreateDescriptorSetLayout,
                                             "vkCreateDescriptorSetLayout", info,
                                             VK_OBJECT_TYPE_DESCRIPTOR_SET_LAYOUT, name);
}

vk::PipelineLayout makePipelineLayout(const Context& ctx,
                                      std::initializer_list<VkDescriptorSetLayout> sets,
                                      std::initializer_list<VkPushConstantRange> pushes,
                                      const std::string& name) {
  VkPipelineLayoutCreateInfo info = {VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  info.setLayoutCount = uint32_t(sets.size());
  info.pSetLayouts = sets.begin();
  info.pushConstantRangeCount = uint32_t(pushes.size());
  info.pPushConstantRanges = pushes.begin();
  return makeObject<vk::PipelineLayout>(ctx, vkCreatePipelineLayout, "vkCreatePipelineLayout", info,
                                        VK_OBJECT_TYPE_PIPELINE_LAYOUT, name);
}

vk::DescriptorPool makeDescriptorPool(const Context& ctx, uint32_t maxSets,
                                      std::span<const VkDescriptorPoolSize> sizes,
                                      const std::string& name) {
  VkDescriptorPoolCreateInfo info = {VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  info.maxSets = maxSets;
  info.poolSizeCount = uint32_t(sizes.size());
  info.pPoolSizes = sizes.data();
  return makeObject<vk::DescriptorPool>(ctx, vkCreateDescriptorPool, "vkCreateDescriptorPool", info,
                                        VK_OBJECT_TYPE_DESCRIPTOR_POOL, name);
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
  const vk::ShaderModule module = makeShaderModule(ctx, spirv, siteName("compute shader", where));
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
  return adopt<vk::Pipeline>(ctx.device, pipeline);
}

vk::QueryPool makeQueryPool(const Context& ctx, VkQueryType type, uint32_t count, const char* name,
                            VkQueryPipelineStatisticFlags statistics) {
  VkQueryPoolCreateInfo info = {VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
  info.queryType = type;
  info.queryCount = count;
  info.pipelineStatistics = statistics;
  return makeObject<vk::QueryPool>(ctx, vkCreateQueryPool, "vkCreateQueryPool", info,
                                   VK_OBJECT_TYPE_QUERY_POOL, name);
}

}  // namespace lookout::gpu

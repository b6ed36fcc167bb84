// Makers for the Vulkan objects lookout's passes build, each returning its owner (vk/owned.h):
// a pass's constructor is then a list of these calls, with nothing to undo by hand on failure.
#pragma once

#include "vk/context.h"
#include "vk/owned.h"

#include <cstdint>
#include <initializer_list>
#include <source_location>
#include <span>

namespace lookout::gpu {

vk::ShaderModule makeShaderModule(VkDevice device, std::span<const uint32_t> spirv);

VkDescriptorSetLayoutBinding layoutBinding(uint32_t binding, VkDescriptorType type,
                                           VkShaderStageFlags stages);
vk::DescriptorSetLayout makeSetLayout(VkDevice device,
                                      std::span<const VkDescriptorSetLayoutBinding> bindings,
                                      VkDescriptorSetLayoutCreateFlags flags = 0);
vk::PipelineLayout makePipelineLayout(VkDevice device,
                                      std::initializer_list<VkDescriptorSetLayout> sets,
                                      std::initializer_list<VkPushConstantRange> pushes);
vk::DescriptorPool makeDescriptorPool(VkDevice device, uint32_t maxSets,
                                      std::span<const VkDescriptorPoolSize> sizes);
// Sets are freed with their pool.
VkDescriptorSet allocateSet(VkDevice device, VkDescriptorPool pool, VkDescriptorSetLayout layout);

// "main" of `spirv`, through the context's pipeline cache.
vk::Pipeline makeComputePipeline(const Context& ctx, VkPipelineLayout layout,
                                 std::span<const uint32_t> spirv,
                                 const VkSpecializationInfo* specialization = nullptr,
                                 VkPipelineShaderStageCreateFlags flags = 0,
                                 std::source_location where = std::source_location::current());

vk::QueryPool makeQueryPool(VkDevice device, VkQueryType type, uint32_t count,
                            VkQueryPipelineStatisticFlags statistics = 0);

}  // namespace lookout::gpu

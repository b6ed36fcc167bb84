// Makers for the Vulkan objects lookout's passes build, each returning its owner (vk/owned.h):
// a pass's constructor is then a list of these calls, with nothing to undo by hand on failure.
#pragma once

#include "vk/check.h"
#include "vk/context.h"
#include "vk/owned.h"

#include <cstdint>
#include <initializer_list>
#include <source_location>
#include <span>
#include <string>

namespace lookout::gpu {

// `create` (vkCreateBuffer, ...; `call` names it in an error) with `info`, its handle owned and
// named: how a device object made from one create info is made, in one place.
template <typename Owner, typename Info, typename H>
Owner makeObject(const Context& ctx,
                 VkResult (*create)(VkDevice, const Info*, const VkAllocationCallbacks*, H*),
                 const char* call, const Info& info, VkObjectType type, const std::string& name) {
  H handle = VK_NULL_HANDLE;
  check(create(ctx.device, &info, nullptr, &handle), call);
  Owner owner = adopt<Owner>(ctx.device, handle);
  nameObject(ctx, type, handle, name);
  return owner;
}

// `name`: the stage and the site of the pipeline it is made for (siteName).
vk::ShaderModule makeShaderModule(const Context& ctx, std::span<const uint32_t> spirv,
                                  const std::string& name);

VkDescriptorSetLayoutBinding layoutBinding(uint32_t binding, VkDescriptorType type,
                                           VkShaderStageFlags stages);
vk::DescriptorSetLayout makeSetLayout(const Context& ctx,
                                      std::span<const VkDescriptorSetLayoutBinding> bindings,
                                      VkDescriptorSetLayoutCreateFlags flags,
                                      const std::string& name);
vk::PipelineLayout makePipelineLayout(const Context& ctx,
                                      std::initializer_list<VkDescriptorSetLayout> sets,
                                      std::initializer_list<VkPushConstantRange> pushes,
                                      const std::string& name);
vk::DescriptorPool makeDescriptorPool(const Context& ctx, uint32_t maxSets,
                                      std::span<const VkDescriptorPoolSize> sizes,
                                      const std::string& name);
// Sets are freed with their pool.
VkDescriptorSet allocateSet(VkDevice device, VkDescriptorPool pool, VkDescriptorSetLayout layout);

// "main" of `spirv`, through the context's pipeline cache.
vk::Pipeline makeComputePipeline(const Context& ctx, VkPipelineLayout layout,
                                 std::span<const uint32_t> spirv,
                                 const VkSpecializationInfo* specialization = nullptr,
                                 VkPipelineShaderStageCreateFlags flags = 0,
                                 std::source_location where = std::source_location::current());

vk::QueryPool makeQueryPool(const Context& ctx, VkQueryType type, uint32_t count, const char* name,
                            VkQueryPipelineStatisticFlags statistics = 0);

}  // namespace lookout::gpu

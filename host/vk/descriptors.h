// One way to give a pipeline its buffers, as niagara's Program: a pipeline's bindings, listed
// once, make its set layout, its pipeline layout and a descriptor update template; a dispatch or
// draw then records its buffers into the command buffer with bind(). Where the device has
// VK_KHR_push_descriptor (core only from Vulkan 1.4; lavapipe, the desktop drivers and MoltenVK
// have it, older Android drivers may not) they are pushed, and nothing is allocated; elsewhere
// they are written through the same template into a set of this recording's and bound. No pass
// owns a pool or a set per chunk.
#pragma once

#include "vk/context.h"
#include "vk/owned.h"
#include "vk/resources.h"

#include <cstdint>
#include <initializer_list>
#include <source_location>
#include <span>
#include <vector>

namespace lookout::gpu {

struct Binding {
  uint32_t binding;
  VkDescriptorType type;  // a buffer type: storage or uniform
};

// A range of a buffer for one binding.
inline VkDescriptorBufferInfo bufferRange(const Buffer& buffer, VkDeviceSize offset = 0,
                                          VkDeviceSize size = VK_WHOLE_SIZE) {
  return {buffer.handle, offset, size};
}

class PipelineBindings {
 public:
  // The bindings, all seen by `stages`, and one push-constant range (size 0: none), for
  // pipelines of `point`.
  PipelineBindings(const Context& ctx, VkPipelineBindPoint point, VkShaderStageFlags stages,
                   std::initializer_list<Binding> bindings, uint32_t pushConstantBytes,
                   std::source_location where = std::source_location::current());
  VkPipelineLayout layout() const { return layout_; }
  bool pushes() const { return push_; }  // false: the fallback's sets

  // One range per binding, in the order listed, for the dispatches or draws recorded next.
  // Without push descriptors the set written stays valid until the context's next recording
  // begins (Submitter::begin), which comes after this one has completed.
  void bind(VkCommandBuffer cmd, std::span<const VkDescriptorBufferInfo> buffers) const;
  void bind(VkCommandBuffer cmd, std::initializer_list<VkDescriptorBufferInfo> buffers) const {
    bind(cmd, std::span(buffers.begin(), buffers.size()));
  }
  // vkCmdPushConstants of `bytes` at offset 0 to the stages.
  void pushConstants(VkCommandBuffer cmd, const void* data, uint32_t bytes) const;

 private:
  VkDescriptorSet nextSet() const;

  const Context& ctx_;
  VkPipelineBindPoint point_;
  VkShaderStageFlags stages_;
  std::vector<Binding> bindings_;
  bool push_ = false;
  vk::DescriptorSetLayout setLayout_;
  vk::PipelineLayout layout_;
  vk::DescriptorUpdateTemplate template_;
  // The fallback: this recording's sets, scratch that recording a pass uses (so bind() is const),
  // from pools reset when the next recording begins.
  mutable std::vector<vk::DescriptorPool> pools_;
  mutable size_t used_ = 0;  // sets of this recording
  mutable uint64_t recording_ = UINT64_MAX;
};

}  // namespace lookout::gpu

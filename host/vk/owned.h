// One owner for every Vulkan object lookout creates: the handle, what it was made from (the
// device, or the instance), and the call that destroys it. Move-only. A class declares its
// Vulkan objects as members in the order it makes them and writes no destructor: C++ destroys
// members in reverse declaration order, which is the order Vulkan needs (a pipeline before its
// layout, a buffer before its memory, the device before the instance).
#pragma once

#include <vulkan/vulkan.h>

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <utility>

namespace lookout::gpu {

// Vulkan objects alive in this process that lookout made and owns: what `bench --soak` watches
// stay constant along a path.
inline std::atomic<int64_t> g_liveVulkanObjects{0};
inline int64_t liveVulkanObjects() {
  return g_liveVulkanObjects.load(std::memory_order_relaxed);
}

template <typename H, typename Parent, void (*Destroy)(Parent, H, const VkAllocationCallbacks*)>
class Owned {
 public:
  Owned() = default;
  Owned(Parent parent, H handle) : parent_(parent), handle_(handle) {
    if (handle_ != VK_NULL_HANDLE) g_liveVulkanObjects.fetch_add(1, std::memory_order_relaxed);
  }
  ~Owned() { reset(); }
  Owned(const Owned&) = delete;
  Owned& operator=(const Owned&) = delete;
  Owned(Owned&& o) noexcept
      : parent_(o.parent_), handle_(std::exchange(o.handle_, static_cast<H>(VK_NULL_HANDLE))) {}
  // Swaps: what this held is destroyed with `o`. For the usual `member = Owned(...)` from a
  // temporary that is at once, and a class of several owners assigned member by member then
  // destroys its old objects in its own reverse declaration order, as its destructor does.
  Owned& operator=(Owned&& o) noexcept {
    std::swap(parent_, o.parent_);
    std::swap(handle_, o.handle_);
    return *this;
  }

  H get() const { return handle_; }
  operator H() const { return handle_; }     // NOLINT: passed straight to vk* calls
  const H* ptr() const { return &handle_; }  // for the calls that take an array of one
  explicit operator bool() const { return handle_ != VK_NULL_HANDLE; }
  void reset() {
    if (handle_ == VK_NULL_HANDLE) return;
    Destroy(parent_, handle_, nullptr);
    handle_ = VK_NULL_HANDLE;
    g_liveVulkanObjects.fetch_sub(1, std::memory_order_relaxed);
  }

 private:
  Parent parent_{};
  H handle_ = VK_NULL_HANDLE;
};

namespace detail {
// The objects whose destroy call takes no parent, or is an extension's (looked up on the
// instance).
inline void destroyInstance(std::nullptr_t, VkInstance h, const VkAllocationCallbacks* a) {
  vkDestroyInstance(h, a);
}
inline void destroyDevice(std::nullptr_t, VkDevice h, const VkAllocationCallbacks* a) {
  vkDestroyDevice(h, a);
}
inline void destroyMessenger(VkInstance instance, VkDebugUtilsMessengerEXT h,
                             const VkAllocationCallbacks* a) {
  auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
      vkGetInstanceProcAddr(instance, "vkDestroyDebugUtilsMessengerEXT"));
  if (destroy) destroy(instance, h, a);
}
}  // namespace detail

// Named for the Vulkan type they own: vk::Pipeline owns a VkPipeline.
namespace vk {
using Instance = Owned<VkInstance, std::nullptr_t, detail::destroyInstance>;
using DebugMessenger = Owned<VkDebugUtilsMessengerEXT, VkInstance, detail::destroyMessenger>;
using Device = Owned<VkDevice, std::nullptr_t, detail::destroyDevice>;
using CommandPool = Owned<VkCommandPool, VkDevice, vkDestroyCommandPool>;
using PipelineCache = Owned<VkPipelineCache, VkDevice, vkDestroyPipelineCache>;
using DeviceMemory = Owned<VkDeviceMemory, VkDevice, vkFreeMemory>;
using Buffer = Owned<VkBuffer, VkDevice, vkDestroyBuffer>;
using Image = Owned<VkImage, VkDevice, vkDestroyImage>;
using ImageView = Owned<VkImageView, VkDevice, vkDestroyImageView>;
using Fence = Owned<VkFence, VkDevice, vkDestroyFence>;
using ShaderModule = Owned<VkShaderModule, VkDevice, vkDestroyShaderModule>;
using DescriptorSetLayout = Owned<VkDescriptorSetLayout, VkDevice, vkDestroyDescriptorSetLayout>;
using DescriptorPool = Owned<VkDescriptorPool, VkDevice, vkDestroyDescriptorPool>;
using PipelineLayout = Owned<VkPipelineLayout, VkDevice, vkDestroyPipelineLayout>;
using DescriptorUpdateTemplate =
    Owned<VkDescriptorUpdateTemplate, VkDevice, vkDestroyDescriptorUpdateTemplate>;
using Pipeline = Owned<VkPipeline, VkDevice, vkDestroyPipeline>;
using QueryPool = Owned<VkQueryPool, VkDevice, vkDestroyQueryPool>;
}  // namespace vk

}  // namespace lookout::gpu

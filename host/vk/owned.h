// One owner for every Vulkan object lookout creates: the handle, what it was made from (the
// device, or the instance), and the call that destroys it. Move-only. An owner is made by
// `adopt` (vk/live_objects.h), which with the aliases' destroy calls keeps the live count. A class
// declares its Vulkan objects as members in the order it makes them and writes no destructor: C++
// destroys members in reverse declaration order, which is the order Vulkan needs (a pipeline before
// its layout, a buffer before its memory, the device before the instance).
#pragma once

#include <vulkan/vulkan.h>

#include "vk/live_objects.h"

#include <cstddef>
#include <utility>

namespace lookout::gpu {

template <typename H, typename Parent, void (*Destroy)(Parent, H, const VkAllocationCallbacks*)>
class Owned {
 public:
  Owned() = default;
  Owned(Parent parent, H handle) : parent_(parent), handle_(handle) {}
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

// Named for the Vulkan type they own: vk::Pipeline owns a VkPipeline. Each is the owner for
// what its destroy call destroys, which counts the object gone (vk/live_objects.h).
namespace vk {
template <auto Destroy>
using OwnerFor =
    Owned<typename detail::Counted<Destroy>::Handle, typename detail::Counted<Destroy>::Parent,
          detail::Counted<Destroy>::destroy>;

using Instance = OwnerFor<detail::destroyInstance>;
using DebugMessenger = OwnerFor<detail::destroyMessenger>;
using Device = OwnerFor<detail::destroyDevice>;
using CommandPool = OwnerFor<vkDestroyCommandPool>;
using PipelineCache = OwnerFor<vkDestroyPipelineCache>;
using DeviceMemory = OwnerFor<vkFreeMemory>;
using Buffer = OwnerFor<vkDestroyBuffer>;
using Image = OwnerFor<vkDestroyImage>;
using ImageView = OwnerFor<vkDestroyImageView>;
using Fence = OwnerFor<vkDestroyFence>;
using ShaderModule = OwnerFor<vkDestroyShaderModule>;
using DescriptorSetLayout = OwnerFor<vkDestroyDescriptorSetLayout>;
using DescriptorPool = OwnerFor<vkDestroyDescriptorPool>;
using PipelineLayout = OwnerFor<vkDestroyPipelineLayout>;
using DescriptorUpdateTemplate = OwnerFor<vkDestroyDescriptorUpdateTemplate>;
using Pipeline = OwnerFor<vkDestroyPipeline>;
using QueryPool = OwnerFor<vkDestroyQueryPool>;
}  // namespace vk

}  // namespace lookout::gpu

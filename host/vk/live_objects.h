// How many Vulkan objects lookout has made and not yet destroyed, in this process: what
// `bench --soak` watches stay constant along a path. Counted at the two ends of an object's life,
// outside its owner: `adopt` where a made handle is given to its owner, and the destroy call of
// each owner type (vk/owned.h's aliases). Owned itself only owns.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>

namespace lookout::gpu {

int64_t liveVulkanObjects();

namespace detail {
void countMade();
void countDestroyed();

// `Destroy`, then one object fewer: the destroy call an owner type is declared with.
template <auto Destroy>
struct Counted;
template <typename ParentT, typename H, void (*Destroy)(ParentT, H, const VkAllocationCallbacks*)>
struct Counted<Destroy> {
  using Handle = H;
  using Parent = ParentT;
  static void destroy(ParentT parent, H handle, const VkAllocationCallbacks* allocator) {
    Destroy(parent, handle, allocator);
    countDestroyed();
  }
};
}  // namespace detail

// `handle`, just made from `parent`, given to its owner (a vk:: type): every owner with a handle
// is made here, so each destroy its owner makes has its count.
template <typename Owner, typename Parent, typename H>
Owner adopt(const Parent& parent, H handle) {
  if (handle != VK_NULL_HANDLE) detail::countMade();
  return Owner(parent, handle);
}

}  // namespace lookout::gpu

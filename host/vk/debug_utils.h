// Names for Vulkan objects and labels for passes (VK_EXT_debug_utils, on when validating,
// vk/context.cpp): a validation message or a capture then says "cull_pass.cpp:94 pipeline" or
// "point cull" where it would show a bare handle. When the extension is off each call is one
// null test.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <source_location>
#include <string>

namespace lookout::gpu {

class Context;

// The extension's calls, null when it is off.
struct DebugUtils {
  PFN_vkSetDebugUtilsObjectNameEXT setName = nullptr;
  PFN_vkCmdBeginDebugUtilsLabelEXT beginLabel = nullptr;
  PFN_vkCmdEndDebugUtilsLabelEXT endLabel = nullptr;
  bool on() const { return setName != nullptr; }
};
DebugUtils loadDebugUtils(VkInstance instance);  // null calls if the instance lacks them

// "<what> <file>:<line>", the file without its directory: the name of an object made there.
std::string siteName(const char* what, const std::source_location& where);

void nameObject(const Context& ctx, VkObjectType type, uint64_t handle, const std::string& name);
template <typename H>
void nameObject(const Context& ctx, VkObjectType type, H handle, const std::string& name) {
  nameObject(ctx, type, uint64_t(reinterpret_cast<uintptr_t>(handle)), name);
}
// Names set since the process started (a test checks that what a frame makes is named).
uint64_t objectsNamed();

// Labels begun since the process started (a test checks that a frame labels each pass).
uint64_t labelsBegun();

// A label around the commands recorded in its lifetime.
class DebugLabel {
 public:
  DebugLabel(const Context& ctx, VkCommandBuffer cmd, const char* name);
  ~DebugLabel();
  DebugLabel(const DebugLabel&) = delete;
  DebugLabel& operator=(const DebugLabel&) = delete;

 private:
  const DebugUtils& debug_;
  VkCommandBuffer cmd_;
};

}  // namespace lookout::gpu

// Every VkResult is checked, in every build type (no assert), and a failure names the call.
#pragma once

#include <vulkan/vulkan.h>

#include <stdexcept>
#include <string>

namespace lookout::gpu {

struct VulkanError : std::runtime_error {
  VulkanError(const std::string& what, VkResult r) : std::runtime_error(what), result(r) {}
  VkResult result;
};

// "VK_ERROR_OUT_OF_DEVICE_MEMORY" etc.
const char* resultName(VkResult r);

// Throws VulkanError("vkCreateBuffer: VK_ERROR_...") unless r is VK_SUCCESS.
void check(VkResult r, const char* call);

}  // namespace lookout::gpu

// Names the function called (the text before its argument list) in the error.
#define VK_CHECK(call) ::lookout::gpu::check((call), #call)

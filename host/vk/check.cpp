#include "vk/check.h"

#include <vulkan/vk_enum_string_helper.h>

#include <string_view>

namespace lookout::gpu {

const char* resultName(VkResult r) {
  return string_VkResult(r);
}

void check(VkResult r, const char* call) {
  if (r == VK_SUCCESS) return;
  std::string_view text(call);
  text = text.substr(0, text.find('('));
  throw VulkanError(std::string(text) + " failed: " + resultName(r), r);
}

}  // namespace lookout::gpu

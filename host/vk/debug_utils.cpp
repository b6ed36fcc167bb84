#include "vk/debug_utils.h"

#include "vk/context.h"

#include <atomic>

namespace lookout::gpu {

namespace {

std::atomic<uint64_t> g_named{0};
std::atomic<uint64_t> g_labels{0};

}  // namespace

DebugUtils loadDebugUtils(VkInstance instance) {
  DebugUtils d;
  d.setName = reinterpret_cast<PFN_vkSetDebugUtilsObjectNameEXT>(
      vkGetInstanceProcAddr(instance, "vkSetDebugUtilsObjectNameEXT"));
  d.beginLabel = reinterpret_cast<PFN_vkCmdBeginDebugUtilsLabelEXT>(
      vkGetInstanceProcAddr(instance, "vkCmdBeginDebugUtilsLabelEXT"));
  d.endLabel = reinterpret_cast<PFN_vkCmdEndDebugUtilsLabelEXT>(
      vkGetInstanceProcAddr(instance, "vkCmdEndDebugUtilsLabelEXT"));
  if (!d.setName || !d.beginLabel || !d.endLabel) return {};
  return d;
}

std::string siteName(const char* what, const std::source_location& where) {
  const std::string file = where.file_name();
  const size_t slash = file.find_last_of('/');
  return std::string(what) + " " + (slash == std::string::npos ? file : file.substr(slash + 1)) +
         ":" + std::to_string(where.line());
}

void nameObject(const Context& ctx, VkObjectType type, uint64_t handle, const std::string& name) {
  if (!ctx.debug.on() || handle == 0 || !ctx.device) return;
  VkDebugUtilsObjectNameInfoEXT info = {VK_STRUCTURE_TYPE_DEBUG_UTILS_OBJECT_NAME_INFO_EXT};
  info.objectType = type;
  info.objectHandle = handle;
  info.pObjectName = name.c_str();
  // A name is a debugging aid: a failure to set one is not worth stopping for.
  if (ctx.debug.setName(ctx.device, &info) == VK_SUCCESS)
    g_named.fetch_add(1, std::memory_order_relaxed);
}

uint64_t objectsNamed() {
  return g_named.load(std::memory_order_relaxed);
}

DebugLabel::DebugLabel(const Context& ctx, VkCommandBuffer cmd, const char* name)
    : debug_(ctx.debug), cmd_(cmd) {
  if (!debug_.on()) return;
  VkDebugUtilsLabelEXT label = {VK_STRUCTURE_TYPE_DEBUG_UTILS_LABEL_EXT};
  label.pLabelName = name;
  debug_.beginLabel(cmd_, &label);
  g_labels.fetch_add(1, std::memory_order_relaxed);
}

uint64_t labelsBegun() {
  return g_labels.load(std::memory_order_relaxed);
}

DebugLabel::~DebugLabel() {
  if (debug_.on()) debug_.endLabel(cmd_);
}

}  // namespace lookout::gpu

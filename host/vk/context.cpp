#include "vk/context.h"

#include "vk/check.h"
#include "vk/keep_libraries.h"
#include "vk/memory_blocks.h"
#include "vk/pipeline_cache.h"

#include <sys/resource.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <string>
#include <string_view>

namespace lookout::gpu {

namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";
constexpr const char* kNoDriverHint =
    "no Vulkan driver answered; for the CPU device lavapipe install the Debian package "
    "mesa-vulkan-drivers (scripts/setup does)";

VKAPI_ATTR VkBool32 VKAPI_CALL onValidationMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                   VkDebugUtilsMessageTypeFlagsEXT types,
                                                   const VkDebugUtilsMessengerCallbackDataEXT* data,
                                                   void* user) {
  auto* log = static_cast<ValidationLog*>(user);
  const bool error = severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  const char* kind = (types & VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT)  ? "performance"
                     : (types & VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT) ? "validation"
                                                                                : "general";
  std::string text = std::string("vulkan ") + kind + (error ? " error: " : " warning: ") +
                     (data->pMessage ? data->pMessage : "(no message)");
  std::fprintf(stderr, "%s\n", text.c_str());
  std::lock_guard lock(log->mutex);
  log->messages.push_back(std::move(text));
  return VK_FALSE;  // never abort the call: the count is what fails a test
}

VkDebugUtilsMessengerCreateInfoEXT messengerInfo(ValidationLog* log) {
  VkDebugUtilsMessengerCreateInfoEXT info = {
      VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
  info.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT |
                         VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  info.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                     VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                     VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
  info.pfnUserCallback = onValidationMessage;
  info.pUserData = log;
  return info;
}

bool layerPresent(const char* name) {
  uint32_t n = 0;
  VK_CHECK(vkEnumerateInstanceLayerProperties(&n, nullptr));
  std::vector<VkLayerProperties> layers(n);
  VK_CHECK(vkEnumerateInstanceLayerProperties(&n, layers.data()));
  return std::any_of(layers.begin(), layers.end(), [&](const VkLayerProperties& l) {
    return std::strcmp(l.layerName, name) == 0;
  });
}

// VK_INSTANCE_LAYERS is a ':'-separated list of layer names.
bool layerInEnvironment(const char* name) {
  const char* env = std::getenv("VK_INSTANCE_LAYERS");
  if (!env) return false;
  const std::string_view list(env);
  for (size_t start = 0; start <= list.size();) {
    size_t end = list.find(':', start);
    if (end == std::string_view::npos) end = list.size();
    if (list.substr(start, end - start) == name) return true;
    start = end + 1;
  }
  return false;
}

// With validation, `log` receives messages from instance creation on (the messenger is chained
// into VkInstanceCreateInfo) and the caller creates the lasting messenger.
VkInstance createInstance(bool validation, ValidationLog* log) {
  VkApplicationInfo app = {VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.pApplicationName = "lookout";
  app.applicationVersion = VK_MAKE_API_VERSION(0, 0, 1, 0);
  app.apiVersion = VK_API_VERSION_1_3;

  std::vector<const char*> layers, extensions;
  // Core validation is on by default in the layer; synchronization validation must be asked for.
  VkValidationFeatureEnableEXT enables[] = {
      VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT};
  VkValidationFeaturesEXT features = {VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT};
  VkDebugUtilsMessengerCreateInfoEXT messenger = messengerInfo(log);
  if (validation) {
    if (!layerPresent(kValidationLayer))
      throw std::runtime_error(std::string("validation was asked for but ") + kValidationLayer +
                               " is not installed (Debian package vulkan-validationlayers)");
    // The loader adds the layers named in VK_INSTANCE_LAYERS itself, and warns of one named
    // twice (a message that would fail every validated run): ask for it only if it is not there.
    if (!layerInEnvironment(kValidationLayer)) layers.push_back(kValidationLayer);
    extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
    features.enabledValidationFeatureCount = 1;
    features.pEnabledValidationFeatures = enables;
    features.pNext = &messenger;
  }
  VkInstanceCreateInfo info = {VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
  info.pNext = validation ? &features : nullptr;
  info.pApplicationInfo = &app;
  info.enabledLayerCount = uint32_t(layers.size());
  info.ppEnabledLayerNames = layers.data();
  info.enabledExtensionCount = uint32_t(extensions.size());
  info.ppEnabledExtensionNames = extensions.data();
  VkInstance instance = VK_NULL_HANDLE;
  VkResult r = vkCreateInstance(&info, nullptr, &instance);
  if (r == VK_ERROR_INCOMPATIBLE_DRIVER)
    throw VulkanError(std::string("vkCreateInstance: ") + kNoDriverHint, r);
  VK_CHECK(r);
  keepLoadedLibraries();  // the driver and layers, for LeakSanitizer (a no-op unless sanitized)
  return instance;
}

std::string lower(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

int typeRank(VkPhysicalDeviceType t) {
  switch (t) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU:
      return 0;
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU:
      return 1;
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU:
      return 2;
    case VK_PHYSICAL_DEVICE_TYPE_CPU:
      return 3;
    default:
      return 4;
  }
}

int findQueueFamily(VkPhysicalDevice pd) {
  uint32_t n = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(pd, &n, nullptr);
  std::vector<VkQueueFamilyProperties> families(n);
  vkGetPhysicalDeviceQueueFamilyProperties(pd, &n, families.data());
  const VkQueueFlags need = VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_COMPUTE_BIT;
  for (uint32_t i = 0; i < n; ++i)
    if ((families[i].queueFlags & need) == need) return int(i);
  return -1;
}

struct FeatureChain {
  VkPhysicalDeviceFeatures2 core = {VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
  VkPhysicalDeviceVulkan12Features v12 = {VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES};
  VkPhysicalDeviceVulkan13Features v13 = {VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
  FeatureChain() {
    core.pNext = &v12;
    v12.pNext = &v13;
  }
  FeatureChain(const FeatureChain&) = delete;
};

DeviceInfo describe(VkPhysicalDevice pd) {
  VkPhysicalDeviceDriverProperties driver = {VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES};
  VkPhysicalDeviceProperties2 props = {VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2};
  props.pNext = &driver;
  vkGetPhysicalDeviceProperties2(pd, &props);
  DeviceInfo d;
  d.name = props.properties.deviceName;
  d.type = props.properties.deviceType;
  d.apiVersion = props.properties.apiVersion;
  d.driver = std::string(driver.driverName) + " " + driver.driverInfo;
  if (d.apiVersion < VK_API_VERSION_1_3) {
    d.whyNot = "Vulkan " + std::to_string(VK_API_VERSION_MAJOR(d.apiVersion)) + "." +
               std::to_string(VK_API_VERSION_MINOR(d.apiVersion)) + "; lookout needs 1.3";
    return d;
  }
  FeatureChain f;
  vkGetPhysicalDeviceFeatures2(pd, &f.core);
  if (!f.v13.synchronization2)
    d.whyNot = "no synchronization2";
  else if (!f.v13.dynamicRendering)
    d.whyNot = "no dynamicRendering";
  else if (findQueueFamily(pd) < 0)
    d.whyNot = "no queue family with graphics and compute";
  d.suitable = d.whyNot.empty();
  return d;
}

std::vector<VkPhysicalDevice> physicalDevices(VkInstance instance) {
  uint32_t n = 0;
  VK_CHECK(vkEnumeratePhysicalDevices(instance, &n, nullptr));
  std::vector<VkPhysicalDevice> pds(n);
  VK_CHECK(vkEnumeratePhysicalDevices(instance, &n, pds.data()));
  if (pds.empty()) throw std::runtime_error(kNoDriverHint);
  return pds;
}

}  // namespace

const char* deviceTypeName(VkPhysicalDeviceType t) {
  switch (t) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU:
      return "discrete GPU";
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU:
      return "integrated GPU";
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU:
      return "virtual GPU";
    case VK_PHYSICAL_DEVICE_TYPE_CPU:
      return "CPU";
    default:
      return "other";
  }
}

size_t chooseDevice(const std::vector<DeviceInfo>& devices, const std::string& wanted) {
  std::string names;
  for (const auto& d : devices) names += (names.empty() ? "" : ", ") + ("'" + d.name + "'");
  if (!wanted.empty()) {
    for (size_t i = 0; i < devices.size(); ++i) {
      if (lower(devices[i].name).find(lower(wanted)) == std::string::npos) continue;
      if (!devices[i].suitable)
        throw std::runtime_error("device '" + devices[i].name +
                                 "' cannot run lookout: " + devices[i].whyNot);
      return i;
    }
    throw std::runtime_error("no Vulkan device matches '" + wanted + "' (devices: " + names + ")");
  }
  size_t best = devices.size();
  for (size_t i = 0; i < devices.size(); ++i)
    if (devices[i].suitable &&
        (best == devices.size() || typeRank(devices[i].type) < typeRank(devices[best].type)))
      best = i;
  if (best == devices.size())
    throw std::runtime_error(
        "no Vulkan device can run lookout (needs Vulkan 1.3 with "
        "synchronization2 and dynamicRendering; devices: " +
        (names.empty() ? std::string("none") : names) + ")");
  return best;
}

ContextOptions contextOptionsFromEnvironment() {
  ContextOptions o;
  const char* v = std::getenv("LOOKOUT_VALIDATION");
  o.validation = v && std::strcmp(v, "0") != 0 && *v;
  if (const char* d = std::getenv("LOOKOUT_DEVICE")) o.device = d;
  // LOOKOUT_PUSH_DESCRIPTORS=0: the descriptor-set path even where the device pushes. The
  // GPU-assisted validation of Debian's layer reports pushed descriptors as uninitialized
  // (Vulkan-ValidationLayers issue 5321), so scripts/test runs that pass on the set path.
  const char* p = std::getenv("LOOKOUT_PUSH_DESCRIPTORS");
  if (p && std::strcmp(p, "0") == 0) o.pushDescriptors = false;
  return o;
}

std::vector<DeviceInfo> listDevices() {
  const auto instance = adopt<vk::Instance>(nullptr, createInstance(false, nullptr));
  std::vector<DeviceInfo> out;
  for (VkPhysicalDevice pd : physicalDevices(instance)) out.push_back(describe(pd));
  return out;
}

Context::Context(const ContextOptions& options) : log_(std::make_shared<ValidationLog>()) {
  // A throw below destroys, through the members' owners, what was made before it.
  instance = adopt<vk::Instance>(nullptr, createInstance(options.validation, log_.get()));
  if (options.validation) {
    auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance, "vkCreateDebugUtilsMessengerEXT"));
    if (!create) throw std::runtime_error("vkCreateDebugUtilsMessengerEXT is not available");
    VkDebugUtilsMessengerCreateInfoEXT info = messengerInfo(log_.get());
    VkDebugUtilsMessengerEXT messenger = VK_NULL_HANDLE;
    VK_CHECK(create(instance, &info, nullptr, &messenger));
    messenger_ = adopt<vk::DebugMessenger>(instance, messenger);
    debug = loadDebugUtils(instance);
  }
  std::vector<VkPhysicalDevice> pds = physicalDevices(instance);
  for (VkPhysicalDevice pd : pds) devices.push_back(describe(pd));
  chosen = chooseDevice(devices, options.device);
  physical = pds[chosen];
  readProperties();
  checkAddressSpace();
  createDevice(options.pushDescriptors);
  createPipelineCache();
  nameObject(*this, VK_OBJECT_TYPE_DEVICE, device.get(), "lookout device");
  nameObject(*this, VK_OBJECT_TYPE_QUEUE, queue, "lookout queue");
  nameObject(*this, VK_OBJECT_TYPE_PIPELINE_CACHE, pipelineCache.get(), "pipeline cache");
  // Instance-level objects are named through a device made from the same instance
  // (VUID-vkSetDebugUtilsObjectNameEXT-pNameInfo-07872), so only now. Not the messenger, which
  // the spec allows too: the loader hands its name down to the driver, and lavapipe (Mesa 22.3)
  // takes the loader's messenger for one of its own objects and crashes.
  nameObject(*this, VK_OBJECT_TYPE_INSTANCE, instance.get(), "lookout instance");
  memoryBlocks =
      std::make_unique<MemoryBlocks>(*this, properties.deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU);
}

namespace {

// This process's mapped address space (VmSize), in bytes; 0 where /proc cannot say.
uint64_t mappedBytes() {
  std::FILE* f = std::fopen("/proc/self/status", "r");
  if (!f) return 0;
  char line[256];
  unsigned long long kib = 0;
  while (std::fgets(line, sizeof line, f))
    if (std::sscanf(line, "VmSize: %llu kB", &kib) == 1) break;
  std::fclose(f);
  return uint64_t(kib) << 10;
}

}  // namespace

void Context::checkAddressSpace() const {
  // A CPU device (lavapipe) maps its threads' stacks and JIT memory inside vkCreateDevice and
  // does not survive a failed mmap there or in the first pipelines: under a tight address-space
  // limit (ulimit -v) it crashes instead of returning an error. Measured with lavapipe (LLVM 15),
  // a 32x24 frame of 1000 points: 33-63 MiB beyond what was mapped before the call crashed, 72
  // MiB drew the frame. Below 128 MiB the run is refused with a message.
  constexpr uint64_t kDeviceHeadroom = uint64_t(128) << 20;
  rlimit limit{};
  if (properties.deviceType != VK_PHYSICAL_DEVICE_TYPE_CPU || getrlimit(RLIMIT_AS, &limit) != 0 ||
      limit.rlim_cur == RLIM_INFINITY)
    return;
  const uint64_t used = mappedBytes();
  if (used + kDeviceHeadroom <= uint64_t(limit.rlim_cur)) return;
  throw std::runtime_error(
      "not enough address space for the Vulkan device: the limit (ulimit -v) is " +
      std::to_string(uint64_t(limit.rlim_cur) >> 20) + " MiB, " + std::to_string(used >> 20) +
      " MiB are in use (the scene's points among them) and '" + properties.deviceName +
      "' needs about " + std::to_string(kDeviceHeadroom >> 20) +
      " MiB more; raise the limit or draw fewer points");
}

void Context::readProperties() {
  vkGetPhysicalDeviceProperties(physical, &properties);
  vkGetPhysicalDeviceMemoryProperties(physical, &memory);
  {
    VkPhysicalDeviceVulkan11Properties v11 = {
        VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_1_PROPERTIES};
    VkPhysicalDeviceVulkan13Properties v13 = {
        VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_PROPERTIES};
    v11.pNext = &v13;
    VkPhysicalDeviceProperties2 props2 = {VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2};
    props2.pNext = &v11;
    vkGetPhysicalDeviceProperties2(physical, &props2);
    maxMemoryAllocationSize = v11.maxMemoryAllocationSize;
    maxBufferSize = v13.maxBufferSize;
    maxSubgroupSize = v13.maxSubgroupSize;
    subgroupSize = v11.subgroupSize;
    pointsClippedAtSides = v11.pointClippingBehavior == VK_POINT_CLIPPING_BEHAVIOR_ALL_CLIP_PLANES;
    for (uint32_t h = 0; h < memory.memoryHeapCount; ++h)
      if (memory.memoryHeaps[h].flags & VK_MEMORY_HEAP_DEVICE_LOCAL_BIT)
        largestDeviceLocalHeap = std::max(largestDeviceLocalHeap, memory.memoryHeaps[h].size);
  }
  queueFamily = uint32_t(findQueueFamily(physical));
  {
    uint32_t n = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(physical, &n, nullptr);
    std::vector<VkQueueFamilyProperties> families(n);
    vkGetPhysicalDeviceQueueFamilyProperties(physical, &n, families.data());
    timestampValidBits = families[queueFamily].timestampValidBits;
  }
}

namespace {

bool hasExtension(VkPhysicalDevice pd, const char* name) {
  uint32_t n = 0;
  VK_CHECK(vkEnumerateDeviceExtensionProperties(pd, nullptr, &n, nullptr));
  std::vector<VkExtensionProperties> extensions(n);
  VK_CHECK(vkEnumerateDeviceExtensionProperties(pd, nullptr, &n, extensions.data()));
  return std::any_of(extensions.begin(), extensions.end(), [&](const VkExtensionProperties& e) {
    return std::strcmp(e.extensionName, name) == 0;
  });
}

}  // namespace

void Context::createDevice(bool pushDescriptors) {
  features.pushDescriptors =
      pushDescriptors && hasExtension(physical, VK_KHR_PUSH_DESCRIPTOR_EXTENSION_NAME);
  if (features.pushDescriptors) {
    VkPhysicalDevicePushDescriptorPropertiesKHR push = {
        VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PUSH_DESCRIPTOR_PROPERTIES_KHR};
    VkPhysicalDeviceProperties2 props = {VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2};
    props.pNext = &push;
    vkGetPhysicalDeviceProperties2(physical, &props);
    maxPushDescriptors = push.maxPushDescriptors;
  }
  FeatureChain available;
  vkGetPhysicalDeviceFeatures2(physical, &available.core);
  features.largePoints = available.core.features.largePoints;
  features.multiDrawIndirect = available.core.features.multiDrawIndirect;
  features.pipelineStatisticsQuery = available.core.features.pipelineStatisticsQuery;
  features.drawIndirectCount = available.v12.drawIndirectCount;
  features.drawIndirectFirstInstance = available.core.features.drawIndirectFirstInstance;
  features.int64Atomics =
      available.core.features.shaderInt64 && available.v12.shaderBufferInt64Atomics;

  FeatureChain enable;
  enable.core.features.largePoints = features.largePoints;
  enable.core.features.multiDrawIndirect = features.multiDrawIndirect;
  enable.core.features.pipelineStatisticsQuery = features.pipelineStatisticsQuery;
  enable.v12.drawIndirectCount = features.drawIndirectCount;
  enable.core.features.drawIndirectFirstInstance = features.drawIndirectFirstInstance;
  enable.core.features.shaderInt64 = features.int64Atomics;
  enable.v12.shaderBufferInt64Atomics = features.int64Atomics;
  enable.v13.synchronization2 = VK_TRUE;
  enable.v13.dynamicRendering = VK_TRUE;
  // glslc targeting Vulkan 1.3 (SPIR-V 1.6) declares the workgroup size as LocalSizeId, which
  // needs maintenance4 (VUID-RuntimeSpirv-LocalSizeId-06434); every 1.3 device supports it.
  enable.v13.maintenance4 = VK_TRUE;
  // REQUIRE_FULL_SUBGROUPS on the stable cull (both are required features of Vulkan 1.3).
  enable.v13.subgroupSizeControl = VK_TRUE;
  enable.v13.computeFullSubgroups = VK_TRUE;

  float priority = 1.0f;
  VkDeviceQueueCreateInfo queueInfo = {VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  queueInfo.queueFamilyIndex = queueFamily;
  queueInfo.queueCount = 1;
  queueInfo.pQueuePriorities = &priority;
  VkDeviceCreateInfo info = {VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
  info.pNext = &enable.core;
  info.queueCreateInfoCount = 1;
  info.pQueueCreateInfos = &queueInfo;
  const char* pushExtension = VK_KHR_PUSH_DESCRIPTOR_EXTENSION_NAME;
  info.enabledExtensionCount = features.pushDescriptors ? 1 : 0;
  info.ppEnabledExtensionNames = &pushExtension;
  VkDevice created = VK_NULL_HANDLE;
  VK_CHECK(vkCreateDevice(physical, &info, nullptr, &created));
  device = adopt<vk::Device>(nullptr, created);
  vkGetDeviceQueue(device, queueFamily, 0, &queue);
  if (features.pushDescriptors) {
    cmdPushDescriptorSetWithTemplate = reinterpret_cast<PFN_vkCmdPushDescriptorSetWithTemplateKHR>(
        vkGetDeviceProcAddr(device, "vkCmdPushDescriptorSetWithTemplateKHR"));
    if (!cmdPushDescriptorSetWithTemplate)
      throw std::runtime_error("vkCmdPushDescriptorSetWithTemplateKHR is not available");
  }
}

void Context::createPipelineCache() {
  pipelineCacheFile = pipelineCachePath(properties);
  const std::vector<std::byte> cached = loadPipelineCache(pipelineCacheFile, properties);
  VkPipelineCacheCreateInfo cacheInfo = {VK_STRUCTURE_TYPE_PIPELINE_CACHE_CREATE_INFO};
  cacheInfo.initialDataSize = cached.size();
  cacheInfo.pInitialData = cached.empty() ? nullptr : cached.data();
  VkPipelineCache cache = VK_NULL_HANDLE;
  VK_CHECK(vkCreatePipelineCache(device, &cacheInfo, nullptr, &cache));
  pipelineCache = adopt<vk::PipelineCache>(device, cache);
  pipelineCacheBytesLoaded = cached.size();
}

Context::~Context() {
  if (!device) return;
  // A destructor cannot report a failure; a lost device is destroyed all the same.
  (void)vkDeviceWaitIdle(device);
  if (pipelineCache) savePipelineCache(device, pipelineCache, pipelineCacheFile);
}

bool Context::validationEnabled() const {
  return bool(messenger_);
}

uint32_t Context::validationMessages() const {
  return log_->count();
}

std::vector<std::string> Context::validationLog() const {
  std::lock_guard lock(log_->mutex);
  return log_->messages;
}

}  // namespace lookout::gpu

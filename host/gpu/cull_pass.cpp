#include "gpu/cull_pass.h"

#include "gpu/check.h"
#include "gpu/embedded_shaders.h"

#include <algorithm>
#include <string>

namespace lookout::gpu {

namespace {

constexpr uint32_t kBindingCount = 6;

struct Range {
  VkDeviceSize offset, size;
};

}  // namespace

const char* kernelName(CullKernel k) {
  switch (k) {
    case CullKernel::Stable:
      return "stable";
    case CullKernel::StableLanes:
      return "stable_lanes";
    case CullKernel::StableSubgroups:
      return "stable_subgroups";
    case CullKernel::Atomic:
      return "atomic";
    case CullKernel::TransformOnly:
      return "nocompact";
  }
  return "?";
}

bool isStable(CullKernel k) {
  return k == CullKernel::Stable || k == CullKernel::StableLanes ||
         k == CullKernel::StableSubgroups;
}

CullKernel stableKernelFor(const Context& ctx) {
  return ctx.properties.deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU ? CullKernel::StableLanes
                                                                  : CullKernel::StableSubgroups;
}

namespace {

// The subgroup kernel compacts with ballots and sums its stats with subgroupAdd, and maps
// points to (subgroup, lane) with every subgroup full.
void checkSubgroupKernelSupport(const Context& ctx) {
  VkPhysicalDeviceSubgroupProperties subgroup = {
      VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SUBGROUP_PROPERTIES};
  VkPhysicalDeviceProperties2 props = {VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2};
  props.pNext = &subgroup;
  vkGetPhysicalDeviceProperties2(ctx.physical, &props);
  const VkSubgroupFeatureFlags need = VK_SUBGROUP_FEATURE_BASIC_BIT |
                                      VK_SUBGROUP_FEATURE_ARITHMETIC_BIT |
                                      VK_SUBGROUP_FEATURE_BALLOT_BIT;
  if (!(subgroup.supportedStages & VK_SHADER_STAGE_COMPUTE_BIT) ||
      (subgroup.supportedOperations & need) != need)
    throw std::runtime_error("device '" + ctx.info().name +
                             "' lacks subgroup arithmetic and ballot in compute shaders (the "
                             "subgroup cull compacts with them)");
  // REQUIRE_FULL_SUBGROUPS needs the workgroup to be a multiple of the largest subgroup size
  // (VUID-VkPipelineShaderStageCreateInfo-flags-02759); a segment must hold a whole subgroup step.
  if (ctx.maxSubgroupSize == 0 || kCullWorkgroupSize % ctx.maxSubgroupSize != 0 ||
      ctx.maxSubgroupSize > kPointsPerSegment)
    throw std::runtime_error("device '" + ctx.info().name + "' has subgroups of up to " +
                             std::to_string(ctx.maxSubgroupSize) +
                             " lanes; the subgroup cull needs a divisor of " +
                             std::to_string(kCullWorkgroupSize));
}

}  // namespace

CullPass::CullPass(const Context& ctx) : ctx_(ctx), stable_(stableKernelFor(ctx)) {
  if (stable_ == CullKernel::StableSubgroups) checkSubgroupKernelSupport(ctx);
  try {
    VkDescriptorSetLayoutBinding bindings[kBindingCount] = {};
    for (uint32_t i = 0; i < kBindingCount; ++i) {
      bindings[i].binding = i;
      bindings[i].descriptorType = i == kBindingCullParams ? VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER
                                                           : VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
      bindings[i].descriptorCount = 1;
      bindings[i].stageFlags = VK_SHADER_STAGE_COMPUTE_BIT;
    }
    VkDescriptorSetLayoutCreateInfo setInfo = {VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    setInfo.bindingCount = kBindingCount;
    setInfo.pBindings = bindings;
    VK_CHECK(vkCreateDescriptorSetLayout(ctx.device, &setInfo, nullptr, &setLayout_));

    VkPushConstantRange push = {VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(CullChunk)};
    VkPipelineLayoutCreateInfo layoutInfo = {VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    layoutInfo.setLayoutCount = 1;
    layoutInfo.pSetLayouts = &setLayout_;
    layoutInfo.pushConstantRangeCount = 1;
    layoutInfo.pPushConstantRanges = &push;
    VK_CHECK(vkCreatePipelineLayout(ctx.device, &layoutInfo, nullptr, &layout_));
  } catch (...) {
    release();
    throw;
  }
}

CullPass::~CullPass() {
  release();
}

void CullPass::release() {
  VkDevice d = ctx_.device;
  if (pool_) vkDestroyDescriptorPool(d, pool_, nullptr);  // frees the sets
  for (VkPipeline& p : pipelines_) {
    if (p) vkDestroyPipeline(d, p, nullptr);
    p = VK_NULL_HANDLE;
  }
  if (layout_) vkDestroyPipelineLayout(d, layout_, nullptr);
  if (setLayout_) vkDestroyDescriptorSetLayout(d, setLayout_, nullptr);
  pool_ = VK_NULL_HANDLE;
  layout_ = VK_NULL_HANDLE;
  setLayout_ = VK_NULL_HANDLE;
  sets_.clear();
}

CullKernel CullPass::resolve(CullKernel kernel) const {
  return kernel == CullKernel::Stable ? stable_ : kernel;
}

VkPipeline CullPass::pipeline(CullKernel kernel) const {
  VkPipeline& p = pipelines_[size_t(kernel)];
  if (p) return p;
  if (kernel == CullKernel::StableSubgroups && stable_ != kernel) checkSubgroupKernelSupport(ctx_);
  std::span<const uint32_t> code;
  switch (kernel) {
    case CullKernel::Stable:
    case CullKernel::StableLanes:
      code = spirv::cullPointsComp();
      break;
    case CullKernel::StableSubgroups:
      code = spirv::cullPointsSubgroupComp();
      break;
    case CullKernel::Atomic:
      code = spirv::cullPointsAtomicComp();
      break;
    case CullKernel::TransformOnly:
      code = spirv::transformPointsComp();
      break;
  }
  VkShaderModule module = createShaderModule(ctx_.device, code);
  VkComputePipelineCreateInfo info = {VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
  info.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
  info.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
  info.stage.module = module;
  info.stage.pName = "main";
  // The subgroup kernel maps points to (subgroup, lane): every subgroup must be full.
  if (kernel == CullKernel::StableSubgroups)
    info.stage.flags = VK_PIPELINE_SHADER_STAGE_CREATE_REQUIRE_FULL_SUBGROUPS_BIT;
  // The ceiling takes the work split of the device's stable kernel (constant_id 0).
  const VkBool32 segmentPerInvocation = stable_ == CullKernel::StableLanes;
  const VkSpecializationMapEntry entry = {0, 0, sizeof(VkBool32)};
  const VkSpecializationInfo spec = {1, &entry, sizeof(segmentPerInvocation),
                                     &segmentPerInvocation};
  if (kernel == CullKernel::TransformOnly) info.stage.pSpecializationInfo = &spec;
  info.layout = layout_;
  VkResult r = vkCreateComputePipelines(ctx_.device, ctx_.pipelineCache, 1, &info, nullptr, &p);
  vkDestroyShaderModule(ctx_.device, module, nullptr);
  VK_CHECK(r);
  return p;
}

uint64_t CullPass::groupsFor(CullKernel kernel, const Chunk& k) const {
  // Rounded up: a segment per invocation, a segment per subgroup, or a point per invocation.
  const auto groups = [](uint64_t items, uint64_t perGroup) {
    return (items + perGroup - 1) / perGroup;
  };
  uint64_t n = 0;
  if (kernel == CullKernel::StableLanes ||
      (kernel == CullKernel::TransformOnly && stable_ == CullKernel::StableLanes))
    n = groups(k.segments, kCullWorkgroupSize);
  else if (kernel == CullKernel::StableSubgroups)
    n = groups(k.segments, std::max(kCullWorkgroupSize / std::max(ctx_.subgroupSize, 1u), 1u));
  else
    n = groups(k.count, kCullWorkgroupSize);
  return std::min<uint64_t>(n, maxGroups_);
}

void CullPass::bind(const CullBindings& b, const std::vector<Chunk>& chunks, uint32_t maxGroups) {
  if (pool_) vkDestroyDescriptorPool(ctx_.device, pool_, nullptr);
  pool_ = VK_NULL_HANDLE;
  sets_.clear();
  chunks_ = chunks;
  maxGroups_ = maxGroups;
  if (chunks.empty()) return;

  const uint32_t n = uint32_t(chunks.size());
  VkDescriptorPoolSize sizes[2] = {{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, n},
                                   {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, n * (kBindingCount - 1)}};
  VkDescriptorPoolCreateInfo poolInfo = {VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  poolInfo.maxSets = n;
  poolInfo.poolSizeCount = 2;
  poolInfo.pPoolSizes = sizes;
  VK_CHECK(vkCreateDescriptorPool(ctx_.device, &poolInfo, nullptr, &pool_));
  std::vector<VkDescriptorSetLayout> layouts(n, setLayout_);
  VkDescriptorSetAllocateInfo allocInfo = {VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  allocInfo.descriptorPool = pool_;
  allocInfo.descriptorSetCount = n;
  allocInfo.pSetLayouts = layouts.data();
  sets_.resize(n);
  VK_CHECK(vkAllocateDescriptorSets(ctx_.device, &allocInfo, sets_.data()));

  for (uint32_t c = 0; c < n; ++c) {
    const Chunk& k = chunks[c];
    const Range ranges[kBindingCount] = {
        {0, sizeof(CullParams)},
        {VkDeviceSize(k.firstPoint) * sizeof(vec4), VkDeviceSize(k.count) * sizeof(vec4)},
        {VkDeviceSize(k.firstPoint) * sizeof(vec4), VkDeviceSize(k.count) * sizeof(vec4)},
        {VkDeviceSize(k.firstSegment) * sizeof(DrawCmd),
         VkDeviceSize(k.segments) * sizeof(DrawCmd)},
        {VkDeviceSize(k.firstSegment) * sizeof(SegmentStats),
         VkDeviceSize(k.segments) * sizeof(SegmentStats)},
        {VkDeviceSize(k.firstPoint) * sizeof(uint32_t), VkDeviceSize(k.count) * sizeof(uint32_t)},
    };
    const Buffer* buffers[kBindingCount] = {b.params,   b.points,       b.survivors,
                                            b.drawCmds, b.segmentStats, b.survivorIndex};
    VkDescriptorBufferInfo infos[kBindingCount];
    VkWriteDescriptorSet writes[kBindingCount];
    for (uint32_t i = 0; i < kBindingCount; ++i) {
      infos[i] = {buffers[i]->handle, ranges[i].offset, ranges[i].size};
      writes[i] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
      writes[i].dstSet = sets_[c];
      writes[i].dstBinding = i;
      writes[i].descriptorCount = 1;
      writes[i].descriptorType = i == kBindingCullParams ? VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER
                                                         : VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
      writes[i].pBufferInfo = &infos[i];
    }
    vkUpdateDescriptorSets(ctx_.device, kBindingCount, writes, 0, nullptr);
  }
}

void CullPass::record(VkCommandBuffer cmd, CullKernel kernel, bool writeIndex) const {
  if (chunks_.empty()) return;
  kernel = resolve(kernel);
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline(kernel));
  for (size_t c = 0; c < chunks_.size(); ++c) {
    const Chunk& k = chunks_[c];
    const CullChunk push = {k.count, k.firstPoint, k.firstSegment,
                            writeIndex ? kChunkWriteIndex : 0u};
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout_, 0, 1, &sets_[c], 0,
                            nullptr);
    vkCmdPushConstants(cmd, layout_, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(push), &push);
    vkCmdDispatch(cmd, uint32_t(groupsFor(kernel, k)), 1, 1);
  }
}

}  // namespace lookout::gpu

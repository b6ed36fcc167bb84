#include "gpu/cull_pass.h"

#include "vk/check.h"
#include "vk/embedded_shaders.h"
#include "vk/vk_objects.h"

#include <algorithm>
#include <cstddef>
#include <string>

namespace lookout::gpu {

namespace {}  // namespace

const char* kernelName(CullKernel k) {
  switch (k) {
    case CullKernel::Stable:
      return "stable";
    case CullKernel::StableLanes:
      return "stable_lanes";
    case CullKernel::StableSubgroups:
      return "stable_subgroups";
  }
  return "?";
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

CullKernelCode kernelCode(const Context& ctx, CullKernel kernel) {
  if (kernel == CullKernel::Stable) kernel = stableKernelFor(ctx);
  if (kernel == CullKernel::StableLanes)
    return {kernelName(kernel), spirv::cullPointsComp(), WorkSplit::SegmentPerInvocation, {}};
  checkSubgroupKernelSupport(ctx);
  return {kernelName(kernel), spirv::cullPointsSubgroupComp(), WorkSplit::SegmentPerSubgroup, {}};
}

CullPass::CullPass(const Context& ctx)
    : ctx_(ctx),
      bindings_(ctx, VK_PIPELINE_BIND_POINT_COMPUTE, VK_SHADER_STAGE_COMPUTE_BIT,
                {{kBindingCullParams, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER},
                 {kBindingPointsIn, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER},
                 {kBindingSurvivors, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER},
                 {kBindingDrawCmds, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER},
                 {kBindingSegmentStats, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER},
                 {kBindingSurvivorIndex, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER}},
                sizeof(CullChunk)),
      kernel_(kernelCode(ctx, CullKernel::Stable)),
      invocations_(ctx) {}

void CullPass::setKernel(const CullKernelCode& kernel, uint32_t cullMode, bool writeIndex) {
  writeIndex_ = writeIndex;
  // Set every frame: the pipeline is looked up (and made, on first use) only on a change.
  if (current_ && kernel.name == kernel_.name && kernel.constant0 == kernel_.constant0 &&
      cullMode == cullMode_)
    return;
  kernel_ = kernel;
  cullMode_ = cullMode;
  current_ = VK_NULL_HANDLE;
}

VkPipeline CullPass::pipeline(const CullKernelCode& kernel, uint32_t cullMode) {
  const std::string key = kernel.name +
                          (kernel.constant0 ? (*kernel.constant0 ? "+1" : "+0") : "") + "/" +
                          std::to_string(cullMode);
  vk::Pipeline& p = pipelines_[key];
  if (p) return p;
  // constant_id 0: the kernel's own bool, when it takes one; 1: the cull mode.
  const struct {
    VkBool32 constant0;
    uint32_t cullMode;
  } values = {kernel.constant0.value_or(false), cullMode};
  const VkSpecializationMapEntry entries[2] = {
      {0, offsetof(decltype(values), constant0), sizeof(VkBool32)},
      {1, offsetof(decltype(values), cullMode), sizeof(uint32_t)}};
  const VkSpecializationInfo spec = {kernel.constant0 ? 2u : 1u,
                                     kernel.constant0 ? entries : entries + 1, sizeof(values),
                                     &values};
  // The subgroup kernel maps points to (subgroup, lane): every subgroup must be full.
  p = makeComputePipeline(ctx_, bindings_.layout(), kernel.spirv, &spec,
                          kernel.split == WorkSplit::SegmentPerSubgroup
                              ? VK_PIPELINE_SHADER_STAGE_CREATE_REQUIRE_FULL_SUBGROUPS_BIT
                              : 0);
  return p;
}

uint64_t CullPass::groupsFor(const CullKernelCode& kernel, const Chunk& k) const {
  // Rounded up: a segment per invocation, a segment per subgroup, or a point per invocation.
  const auto groups = [](uint64_t items, uint64_t perGroup) {
    return (items + perGroup - 1) / perGroup;
  };
  uint64_t n = 0;
  switch (kernel.split) {
    case WorkSplit::SegmentPerInvocation:
      n = groups(k.segments, kCullWorkgroupSize);
      break;
    case WorkSplit::SegmentPerSubgroup:
      n = groups(k.segments, std::max(kCullWorkgroupSize / std::max(ctx_.subgroupSize, 1u), 1u));
      break;
    case WorkSplit::PointPerInvocation:
      n = groups(k.count, kCullWorkgroupSize);
      break;
  }
  return std::min<uint64_t>(n, maxGroups_);
}

void CullPass::bind(const CullBindings& b, const std::vector<Chunk>& chunks, uint32_t maxGroups) {
  buffers_ = b;
  chunks_ = chunks;
  maxGroups_ = maxGroups;
}

void CullPass::record(VkCommandBuffer cmd) {
  // The previous frame's reads of the cull's outputs (indirect, vertex, copies, the compute
  // rasterizer's splat and resolve) -> this frame's writes of them (write-after-read: an
  // execution dependency is enough).
  memoryBarrier(
      cmd,
      VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT | VK_PIPELINE_STAGE_2_VERTEX_ATTRIBUTE_INPUT_BIT |
          VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_2_COPY_BIT |
          VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
      0, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, 0);
  invocations_.begin(cmd);
  if (!chunks_.empty()) {
    if (!current_) current_ = pipeline(kernel_, cullMode_);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, current_);
    for (size_t c = 0; c < chunks_.size(); ++c) {
      const Chunk& k = chunks_[c];
      const CullChunk push = {k.count, k.firstPoint, k.firstSegment,
                              writeIndex_ ? kChunkWriteIndex : 0u};
      const CullBindings& b = buffers_;
      const VkDeviceSize point = k.firstPoint, points = k.count;
      const VkDeviceSize segment = k.firstSegment, segments = k.segments;
      bindings_.bind(
          cmd,
          {bufferRange(*b.params, 0, sizeof(CullParams)),
           bufferRange(*b.points, point * sizeof(vec4), points * sizeof(vec4)),
           bufferRange(*b.survivors, point * sizeof(vec4), points * sizeof(vec4)),
           bufferRange(*b.drawCmds, segment * sizeof(DrawCmd), segments * sizeof(DrawCmd)),
           bufferRange(*b.segmentStats, segment * sizeof(SegmentStats),
                       segments * sizeof(SegmentStats)),
           bufferRange(*b.survivorIndex, point * sizeof(uint32_t), points * sizeof(uint32_t))});
      bindings_.pushConstants(cmd, &push, sizeof(push));
      vkCmdDispatch(cmd, uint32_t(groupsFor(kernel_, k)), 1, 1);
    }
  }
  invocations_.end(cmd);
  // The cull's writes of survivors, their input indices, DrawCmds and stats -> the indirect
  // draw's command read, the vertex fetch of the survivors, the vertex shader's reads of the
  // indices (points with their own colours), and the copies back to the host.
  memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT |
                    VK_PIPELINE_STAGE_2_VERTEX_ATTRIBUTE_INPUT_BIT |
                    VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_2_COPY_BIT,
                VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT | VK_ACCESS_2_VERTEX_ATTRIBUTE_READ_BIT |
                    VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_TRANSFER_READ_BIT);
}

}  // namespace lookout::gpu

#include "gpu/object_renderer.h"

#include "gpu/check.h"
#include "gpu/embedded_shaders.h"
#include "gpu/graphics_pipeline.h"
#include "gpu/render_target.h"

#include <glm/gtc/matrix_access.hpp>
#include <glm/gtc/packing.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <stdexcept>
#include <string>

namespace lookout::gpu {

namespace {

constexpr VkDeviceSize kCmdSize = sizeof(DrawIndexedCmd);

void copyBuffer(VkCommandBuffer cmd, const Buffer& src, const Buffer& dst, VkDeviceSize size) {
  if (size == 0) return;
  VkBufferCopy region = {0, 0, size};
  vkCmdCopyBuffer(cmd, src.handle, dst.handle, 1, &region);
}

// A zero-size buffer is invalid (VUID-VkBufferCreateInfo-size-00912): at least `minimum` bytes.
Buffer storage(const Context& ctx, VkDeviceSize bytes, VkBufferUsageFlags extra,
               VkDeviceSize minimum = 16) {
  return Buffer(ctx, std::max(bytes, minimum), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | extra,
                MemoryUse::DeviceLocal);
}

VkPipeline createComputePipeline(const Context& ctx, VkPipelineLayout layout) {
  VkShaderModule module = createShaderModule(ctx.device, spirv::cullObjectsComp());
  VkComputePipelineCreateInfo info = {VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
  info.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
  info.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
  info.stage.module = module;
  info.stage.pName = "main";
  info.layout = layout;
  VkPipeline pipeline = VK_NULL_HANDLE;
  VkResult r =
      vkCreateComputePipelines(ctx.device, ctx.pipelineCache, 1, &info, nullptr, &pipeline);
  vkDestroyShaderModule(ctx.device, module, nullptr);
  VK_CHECK(r);
  return pipeline;
}

// The meshes' pipeline state; the camera's draw (mesh.vert/.frag) and the observer's
// (observer_mesh.vert/.frag, the decision colour) differ only in their shaders.
VkPipeline createMeshPipeline(const Context& ctx, VkPipelineLayout layout, VkFormat depthFormat,
                              std::span<const uint32_t> vert, std::span<const uint32_t> frag) {
  GraphicsPipelineDesc desc;
  desc.vert = vert;
  desc.frag = frag;
  desc.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
  desc.colorFormat = kTargetColorFormat;
  desc.depthFormat = depthFormat;
  // Mesh positions are vec4 (w = 1) in the buffer; the shader reads xyz.
  desc.attributeFormat = VK_FORMAT_R32G32B32_SFLOAT;
  // Meshes are wound so cross(b - a, c - a) points outward (scene/meshes.h). Tr is a rotation
  // plus a translation, the scale r > 0, and the projection flips y, so an outward-facing
  // triangle in front of the eye is clockwise in framebuffer coordinates: cull the others.
  desc.cullMode = VK_CULL_MODE_BACK_BIT;
  desc.frontFace = VK_FRONT_FACE_CLOCKWISE;
  return createGraphicsPipeline(ctx, layout, desc);
}

constexpr uint32_t kBindingCount = 7;

}  // namespace

const char* drawPathName(DrawPath path) {
  return path == DrawPath::IndirectCount ? "IndirectCount" : "PerObjectFallback";
}

std::vector<MeshRange> meshRanges(const scene::MeshLibrary& meshes) {
  std::vector<MeshRange> ranges;
  for (const scene::Mesh& m : meshes.meshes)
    ranges.push_back({m.indexCount, m.firstIndex, m.vertexOffset, 0});
  return ranges;
}

ObjectRenderer::ObjectRenderer(const Context& ctx, const scene::MeshLibrary& meshes,
                               const ObjectRendererOptions& options)
    : ctx_(ctx), submitter_(ctx) {
  if (meshes.meshes.empty() || meshes.vertices.empty() || meshes.indices.empty())
    throw std::runtime_error("ObjectRenderer: the mesh library is empty");
  drawIndirectCount_ = options.useDrawIndirectCount && ctx.features.drawIndirectCount;
  multiDraw_ = options.useMultiDrawIndirect && ctx.features.multiDrawIndirect;
  firstInstance_ = options.useFirstInstance && ctx.features.drawIndirectFirstInstance;
  // Without multiDrawIndirect a device's maxDrawIndirectCount is 1; honour that when the option
  // pretends the feature away, too.
  drawsPerCall_ = multiDraw_ ? std::max(1u, ctx.properties.limits.maxDrawIndirectCount) : 1u;
  if (options.maxDrawsPerCall > 0) drawsPerCall_ = std::min(drawsPerCall_, options.maxDrawsPerCall);
  maxWorkGroups_ = ctx.properties.limits.maxComputeWorkGroupCount[0];
  if (options.maxWorkGroups > 0) maxWorkGroups_ = std::min(maxWorkGroups_, options.maxWorkGroups);
  meshCount_ = uint32_t(meshes.meshes.size());
  depthFormat_ = targetDepthFormat(ctx);
  try {
    for (const scene::Mesh& m : meshes.meshes)
      if (uint64_t(m.firstIndex) + m.indexCount > meshes.indices.size() || m.vertexOffset < 0)
        throw std::runtime_error("ObjectRenderer: mesh '" + m.name + "' is outside the buffers");
    const std::vector<MeshRange> ranges = meshRanges(meshes);
    hostRanges_ = ranges;
    vertices_ = Buffer(ctx, meshes.vertices.size() * sizeof(glm::vec4),
                       VK_BUFFER_USAGE_VERTEX_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                       MemoryUse::DeviceLocal);
    indices_ = Buffer(ctx, meshes.indices.size() * sizeof(uint32_t),
                      VK_BUFFER_USAGE_INDEX_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                      MemoryUse::DeviceLocal);
    meshRanges_ = storage(ctx, ranges.size() * sizeof(MeshRange), VK_BUFFER_USAGE_TRANSFER_DST_BIT);
    upload(ctx, submitter_, vertices_, std::as_bytes(std::span(meshes.vertices)));
    upload(ctx, submitter_, indices_, std::as_bytes(std::span(meshes.indices)));
    upload(ctx, submitter_, meshRanges_, std::as_bytes(std::span(ranges)));
    stats_ = storage(ctx, sizeof(ObjectStats), VK_BUFFER_USAGE_TRANSFER_SRC_BIT);
    statsReadback_ =
        Buffer(ctx, sizeof(ObjectStats), VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUse::Readback);

    // One set for both pipelines: the cull reads and writes everything, the vertex shader reads
    // the spheres and mesh ids (read-only, so vertexPipelineStoresAndAtomics is not needed).
    std::array<VkDescriptorSetLayoutBinding, kBindingCount> bindings{};
    const uint32_t numbers[kBindingCount] = {
        kBindingObjectSpheres, kBindingObjectMeshIds,    kBindingMeshRanges, kBindingObjectTiles,
        kBindingObjectCmds,    kBindingObjectDrawCounts, kBindingObjectStats};
    for (uint32_t i = 0; i < kBindingCount; ++i) {
      bindings[i].binding = numbers[i];
      bindings[i].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
      bindings[i].descriptorCount = 1;
      bindings[i].stageFlags = VK_SHADER_STAGE_COMPUTE_BIT;
      if (numbers[i] == kBindingObjectSpheres || numbers[i] == kBindingObjectMeshIds)
        bindings[i].stageFlags |= VK_SHADER_STAGE_VERTEX_BIT;
    }
    VkDescriptorSetLayoutCreateInfo setInfo = {VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    setInfo.bindingCount = kBindingCount;
    setInfo.pBindings = bindings.data();
    VK_CHECK(vkCreateDescriptorSetLayout(ctx.device, &setInfo, nullptr, &setLayout_));

    VkDescriptorPoolSize size = {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, kBindingCount};
    VkDescriptorPoolCreateInfo poolInfo = {VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    poolInfo.maxSets = 1;
    poolInfo.poolSizeCount = 1;
    poolInfo.pPoolSizes = &size;
    VK_CHECK(vkCreateDescriptorPool(ctx.device, &poolInfo, nullptr, &pool_));
    VkDescriptorSetAllocateInfo allocInfo = {VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    allocInfo.descriptorPool = pool_;
    allocInfo.descriptorSetCount = 1;
    allocInfo.pSetLayouts = &setLayout_;
    VK_CHECK(vkAllocateDescriptorSets(ctx.device, &allocInfo, &set_));

    VkPushConstantRange cullPush = {VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(ObjectCullParams)};
    VkPipelineLayoutCreateInfo layoutInfo = {VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    layoutInfo.setLayoutCount = 1;
    layoutInfo.pSetLayouts = &setLayout_;
    layoutInfo.pushConstantRangeCount = 1;
    layoutInfo.pPushConstantRanges = &cullPush;
    VK_CHECK(vkCreatePipelineLayout(ctx.device, &layoutInfo, nullptr, &cullLayout_));
    VkPushConstantRange drawPush = {VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(MeshDrawParams)};
    layoutInfo.pPushConstantRanges = &drawPush;
    VK_CHECK(vkCreatePipelineLayout(ctx.device, &layoutInfo, nullptr, &drawLayout_));

    cullPipeline_ = createComputePipeline(ctx, cullLayout_);
    drawPipeline_ =
        createMeshPipeline(ctx, drawLayout_, depthFormat_, spirv::meshVert(), spirv::meshFrag());

    // The observer draw: set 0 as above (it reads the spheres), set 1 the main camera's
    // ObjectCullParams (a uniform: with the view-projection it would not fit 128 bytes of push
    // constants).
    observerCull_ = Buffer(ctx, sizeof(ObjectCullParams), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                           MemoryUse::Upload);
    VkDescriptorSetLayoutBinding cullBinding = {};
    cullBinding.binding = kBindingObserverObjectCull;
    cullBinding.descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
    cullBinding.descriptorCount = 1;
    cullBinding.stageFlags = VK_SHADER_STAGE_VERTEX_BIT;
    VkDescriptorSetLayoutCreateInfo observerSetInfo = {
        VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    observerSetInfo.bindingCount = 1;
    observerSetInfo.pBindings = &cullBinding;
    VK_CHECK(
        vkCreateDescriptorSetLayout(ctx.device, &observerSetInfo, nullptr, &observerSetLayout_));
    VkDescriptorPoolSize uniformSize = {VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1};
    poolInfo.pPoolSizes = &uniformSize;
    VK_CHECK(vkCreateDescriptorPool(ctx.device, &poolInfo, nullptr, &observerPool_));
    allocInfo.descriptorPool = observerPool_;
    allocInfo.pSetLayouts = &observerSetLayout_;
    VK_CHECK(vkAllocateDescriptorSets(ctx.device, &allocInfo, &observerSet_));
    VkDescriptorBufferInfo cullInfo = {observerCull_.handle, 0, sizeof(ObjectCullParams)};
    VkWriteDescriptorSet cullWrite = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    cullWrite.dstSet = observerSet_;
    cullWrite.dstBinding = kBindingObserverObjectCull;
    cullWrite.descriptorCount = 1;
    cullWrite.descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
    cullWrite.pBufferInfo = &cullInfo;
    vkUpdateDescriptorSets(ctx.device, 1, &cullWrite, 0, nullptr);
    const VkDescriptorSetLayout observerSets[2] = {setLayout_, observerSetLayout_};
    VkPushConstantRange observerPush = {VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(ObserverMeshParams)};
    layoutInfo.setLayoutCount = 2;
    layoutInfo.pSetLayouts = observerSets;
    layoutInfo.pPushConstantRanges = &observerPush;
    VK_CHECK(vkCreatePipelineLayout(ctx.device, &layoutInfo, nullptr, &observerLayout_));
    observerPipeline_ = createMeshPipeline(ctx, observerLayout_, depthFormat_,
                                           spirv::observerMeshVert(), spirv::observerMeshFrag());

    if (ctx.timestampValidBits > 0) {
      VkQueryPoolCreateInfo info = {VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
      info.queryType = VK_QUERY_TYPE_TIMESTAMP;
      info.queryCount = kFrameTimestamps;
      VK_CHECK(vkCreateQueryPool(ctx.device, &info, nullptr, &timestamps_));
    }
    setObjects({}, {});
  } catch (...) {
    release();
    throw;
  }
}

ObjectRenderer::~ObjectRenderer() {
  release();
}

void ObjectRenderer::release() {
  VkDevice d = ctx_.device;
  if (timestamps_) vkDestroyQueryPool(d, timestamps_, nullptr);
  if (observerPipeline_) vkDestroyPipeline(d, observerPipeline_, nullptr);
  if (observerLayout_) vkDestroyPipelineLayout(d, observerLayout_, nullptr);
  if (observerPool_) vkDestroyDescriptorPool(d, observerPool_, nullptr);  // frees observerSet_
  if (observerSetLayout_) vkDestroyDescriptorSetLayout(d, observerSetLayout_, nullptr);
  observerPipeline_ = VK_NULL_HANDLE;
  observerLayout_ = VK_NULL_HANDLE;
  observerPool_ = VK_NULL_HANDLE;
  observerSet_ = VK_NULL_HANDLE;
  observerSetLayout_ = VK_NULL_HANDLE;
  if (drawPipeline_) vkDestroyPipeline(d, drawPipeline_, nullptr);
  if (cullPipeline_) vkDestroyPipeline(d, cullPipeline_, nullptr);
  if (drawLayout_) vkDestroyPipelineLayout(d, drawLayout_, nullptr);
  if (cullLayout_) vkDestroyPipelineLayout(d, cullLayout_, nullptr);
  if (pool_) vkDestroyDescriptorPool(d, pool_, nullptr);  // frees set_
  if (setLayout_) vkDestroyDescriptorSetLayout(d, setLayout_, nullptr);
  timestamps_ = VK_NULL_HANDLE;
  drawPipeline_ = cullPipeline_ = VK_NULL_HANDLE;
  drawLayout_ = cullLayout_ = VK_NULL_HANDLE;
  pool_ = VK_NULL_HANDLE;
  set_ = VK_NULL_HANDLE;
  setLayout_ = VK_NULL_HANDLE;
}

bool ObjectRenderer::supports(DrawPath path) const {
  if (path == DrawPath::IndirectCount) return drawIndirectCount_ && firstInstance_;
  return true;
}

uint32_t ObjectRenderer::callCount() const {
  return count_ / drawsPerCall_ + (count_ % drawsPerCall_ != 0 ? 1 : 0);
}

void ObjectRenderer::setObjects(std::span<const glm::vec4> spheres,
                                std::span<const uint32_t> meshIds) {
  if (spheres.size() != meshIds.size())
    throw std::invalid_argument("setObjects: " + std::to_string(spheres.size()) + " spheres but " +
                                std::to_string(meshIds.size()) + " mesh ids");
  for (size_t i = 0; i < spheres.size(); ++i) {
    if (meshIds[i] >= meshCount_)
      throw std::invalid_argument("setObjects: object " + std::to_string(i) + " has mesh id " +
                                  std::to_string(meshIds[i]) + "; the library has " +
                                  std::to_string(meshCount_) + " meshes");
    // A negative radius would draw the mesh point-reflected and inside out. NaN and Inf pass:
    // the cull removes and counts them.
    if (std::isfinite(spheres[i].w) && spheres[i].w < 0.0f)
      throw std::invalid_argument("setObjects: object " + std::to_string(i) +
                                  " has a negative radius " + std::to_string(spheres[i].w));
  }
  const VkDeviceSize range = ctx_.properties.limits.maxStorageBufferRange;
  const uint64_t n = spheres.size();
  // The largest binding per object is its command (20 bytes); the counts need 4 per call.
  const uint64_t calls = std::max<uint64_t>(1, n / drawsPerCall_ + (n % drawsPerCall_ != 0));
  if (n > UINT32_MAX || n * kCmdSize > range || calls * sizeof(uint32_t) > range)
    throw std::runtime_error(std::to_string(n) + " objects need " + std::to_string(n * kCmdSize) +
                             " bytes of commands, more than one storage binding holds on this " +
                             "device (" + std::to_string(range) + " bytes, " +
                             std::to_string(range / kCmdSize) + " objects)");
  const uint32_t count = uint32_t(n);
  const uint64_t tiles = (n + kObjectTileSize - 1) / kObjectTileSize;
  count_ = 0;  // until the new objects are all in place: a throw below leaves an empty renderer
  runs_.clear();
  // cmds_ is made last, so a throw part-way through leaves it small and the next call remakes all.
  if (cmds_.size < std::max<VkDeviceSize>(n * kCmdSize, kCmdSize)) {
    spheres_ = storage(ctx_, n * sizeof(glm::vec4), VK_BUFFER_USAGE_TRANSFER_DST_BIT);
    meshIds_ = storage(ctx_, n * sizeof(uint32_t), VK_BUFFER_USAGE_TRANSFER_DST_BIT);
    tiles_ = storage(ctx_, tiles * sizeof(ObjectTile), 0);
    cmds_ =
        storage(ctx_, n * kCmdSize,
                VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT, kCmdSize);
    cmdsReadback_ = Buffer();
  }
  const VkDeviceSize countBytes = calls * sizeof(uint32_t);
  if (drawCounts_.size < countBytes) {
    drawCounts_ = storage(ctx_, countBytes,
                          VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT);
    countsReadback_ =
        Buffer(ctx_, drawCounts_.size, VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUse::Readback);
  }
  upload(ctx_, submitter_, spheres_, std::as_bytes(spheres));
  upload(ctx_, submitter_, meshIds_, std::as_bytes(meshIds));
  bindDescriptors();
  std::vector<MeshRun> runs;
  for (uint32_t i = 0; i < count; ++i) {
    if (runs.empty() || runs.back().mesh != meshIds[i])
      runs.push_back({i, 1, meshIds[i]});
    else
      ++runs.back().count;
  }
  runs_ = std::move(runs);
  count_ = count;
}

void ObjectRenderer::bindDescriptors() {
  const Buffer* buffers[kBindingCount] = {&spheres_, &meshIds_,    &meshRanges_, &tiles_,
                                          &cmds_,    &drawCounts_, &stats_};
  const uint32_t numbers[kBindingCount] = {
      kBindingObjectSpheres, kBindingObjectMeshIds,    kBindingMeshRanges, kBindingObjectTiles,
      kBindingObjectCmds,    kBindingObjectDrawCounts, kBindingObjectStats};
  std::array<VkDescriptorBufferInfo, kBindingCount> infos{};
  std::array<VkWriteDescriptorSet, kBindingCount> writes{};
  for (uint32_t i = 0; i < kBindingCount; ++i) {
    infos[i] = {buffers[i]->handle, 0, VK_WHOLE_SIZE};
    writes[i] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    writes[i].dstSet = set_;
    writes[i].dstBinding = numbers[i];
    writes[i].descriptorCount = 1;
    writes[i].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    writes[i].pBufferInfo = &infos[i];
  }
  vkUpdateDescriptorSets(ctx_.device, kBindingCount, writes.data(), 0, nullptr);
}

void ObjectRenderer::recordCull(VkCommandBuffer cmd, const ObjectFrameParams& params,
                                DrawPath path) const {
  // The previous frame's reads (indirect commands, copies) and writes (cull, copies into the
  // readback buffers) -> this frame's cull and copy writes: write-after-read needs the execution
  // dependency, write-after-write the memory one.
  memoryBarrier(cmd,
                VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT |
                    VK_PIPELINE_STAGE_2_COPY_BIT,
                VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT | VK_ACCESS_2_TRANSFER_WRITE_BIT,
                VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_2_COPY_BIT,
                VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT |
                    VK_ACCESS_2_TRANSFER_WRITE_BIT);

  ObjectCullParams p = objectCullParams(params);
  p.count = count_;
  p.drawPath = path == DrawPath::IndirectCount ? kObjectModeCompact : kObjectModePerObject;
  p.drawsPerCall = drawsPerCall_;
  p.firstInstanceIsIndex = firstInstance_ ? 1u : 0u;
  p.meshCount = meshCount_;
  // Round up so the last partial tile runs (the shader bounds-checks); cap at the device's limit
  // and let the shader's grid-stride loop cover the rest.
  const uint64_t tiles = (uint64_t(count_) + kObjectTileSize - 1) / kObjectTileSize;
  const uint32_t groups = uint32_t(std::min<uint64_t>(tiles, maxWorkGroups_));

  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, cullPipeline_);
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, cullLayout_, 0, 1, &set_, 0,
                          nullptr);
  p.pass = kObjectPassCount;
  vkCmdPushConstants(cmd, cullLayout_, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(p), &p);
  if (groups > 0) vkCmdDispatch(cmd, groups, 1, 1);
  // Count's per-tile counts (shader write) -> Scan's reads of them and its writes of the offsets.
  memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
  // Always runs, also for 0 objects: it writes the stats and the draw counts.
  p.pass = kObjectPassScan;
  vkCmdPushConstants(cmd, cullLayout_, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(p), &p);
  vkCmdDispatch(cmd, 1, 1, 1);
  if (groups > 0) {
    // Scan's tile offsets (shader write) -> Write's reads of them.
    memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_READ_BIT);
    p.pass = kObjectPassWrite;
    vkCmdPushConstants(cmd, cullLayout_, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(p), &p);
    vkCmdDispatch(cmd, groups, 1, 1);
  }
  // The cull's writes of the commands, draw counts and stats -> the indirect draw's reads of the
  // commands and counts, and the copies of all three back to the host.
  memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT | VK_PIPELINE_STAGE_2_COPY_BIT,
                VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT | VK_ACCESS_2_TRANSFER_READ_BIT);
}

uint32_t ObjectRenderer::recordDraw(VkCommandBuffer cmd, const RenderTarget& target,
                                    const ObjectFrameParams& params, const ViewSettings& view,
                                    DrawPath path) const {
  checkPath(path);
  // The pipeline was made for RenderTarget's formats (the same choice: sRGB colour, the first
  // depth format the device has of D32, X8_D24, D16).
  if (target.colorFormat() != kTargetColorFormat || target.depthFormat() != depthFormat_)
    throw std::runtime_error(
        "ObjectRenderer: the render target's formats differ from the mesh "
        "pipeline's");
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, drawPipeline_);
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, drawLayout_, 0, 1, &set_, 0,
                          nullptr);
  VkDeviceSize zero = 0;
  vkCmdBindVertexBuffers(cmd, 0, 1, &vertices_.handle, &zero);
  vkCmdBindIndexBuffer(cmd, indices_.handle, 0, VK_INDEX_TYPE_UINT32);
  MeshDrawParams d{};
  d.projection = projection(view);
  d.TrRight = glm::row(params.Tr, 0);
  d.TrUp = glm::row(params.Tr, 1);
  d.TrOut = glm::row(params.Tr, 2);
  d.depthNear = view.depthNear;
  d.depthFar = view.depthFar > view.depthNear ? view.depthFar : view.depthNear + 1.0f;
  d.objectBase = 0;
  // Far meshes fade to the background; the default one is sent as 0 so its exact value is kept.
  if (view.background != ViewSettings{}.background) {
    const glm::vec4 c = glm::clamp(view.background, 0.0f, 1.0f);
    d.fogColor = glm::packUnorm4x8(glm::vec4(glm::vec3(c), 1.0f));
  }
  vkCmdPushConstants(cmd, drawLayout_, VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(d), &d);

  uint32_t calls = 0;
  const uint32_t L = drawsPerCall_;
  const uint32_t stride = uint32_t(kCmdSize);
  if (path == DrawPath::IndirectCount) {
    // Call k draws commands [k L, k L + L) and reads its count from drawCounts[k]: the GPU
    // decides how many of the maxDrawCount slots are real.
    for (uint32_t k = 0; k < callCount(); ++k, ++calls) {
      const uint32_t first = k * L;
      vkCmdDrawIndexedIndirectCount(cmd, cmds_.handle, first * kCmdSize, drawCounts_.handle,
                                    k * sizeof(uint32_t), std::min(L, count_ - first), stride);
    }
  } else if (multiDraw_ && firstInstance_) {
    // One command per object; the culled ones have instanceCount 0 and draw nothing.
    for (uint32_t k = 0; k < callCount(); ++k, ++calls) {
      const uint32_t first = k * L;
      vkCmdDrawIndexedIndirect(cmd, cmds_.handle, first * kCmdSize, std::min(L, count_ - first),
                               stride);
    }
  } else {
    // No multi-draw (drawCount must be 0 or 1, VUID-vkCmdDrawIndexedIndirect-drawCount-02718),
    // or no firstInstance: one call per object. Without firstInstance the object's index is
    // pushed instead (objectBase), and firstInstance in the commands is 0.
    for (uint32_t i = 0; i < count_; ++i, ++calls) {
      if (!firstInstance_) {
        d.objectBase = i;
        vkCmdPushConstants(cmd, drawLayout_, VK_SHADER_STAGE_VERTEX_BIT,
                           offsetof(MeshDrawParams, objectBase), sizeof(uint32_t), &d.objectBase);
      }
      vkCmdDrawIndexedIndirect(cmd, cmds_.handle, i * kCmdSize, 1, stride);
    }
  }
  return calls;
}

uint32_t ObjectRenderer::recordObserverDraw(VkCommandBuffer cmd, const RenderTarget& target,
                                            const glm::mat4& viewProjection,
                                            const glm::vec3& observerEye,
                                            const ObjectFrameParams& mainParams) {
  if (target.colorFormat() != kTargetColorFormat || target.depthFormat() != depthFormat_)
    throw std::runtime_error(
        "ObjectRenderer: the render target's formats differ from the observer mesh pipeline's");
  // Host write before the submission: vkQueueSubmit makes it visible to the device.
  ObjectCullParams cull = objectCullParams(mainParams);
  cull.count = count_;
  cull.meshCount = meshCount_;
  std::memcpy(observerCull_.mapped, &cull, sizeof(cull));
  if (runs_.empty()) return 0;

  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, observerPipeline_);
  const VkDescriptorSet sets[2] = {set_, observerSet_};
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, observerLayout_, 0, 2, sets, 0,
                          nullptr);
  VkDeviceSize zero = 0;
  vkCmdBindVertexBuffers(cmd, 0, 1, &vertices_.handle, &zero);
  vkCmdBindIndexBuffer(cmd, indices_.handle, 0, VK_INDEX_TYPE_UINT32);
  ObserverMeshParams p{};
  p.viewProjection = viewProjection;
  p.observerEye = glm::vec4(observerEye, 1.0f);
  vkCmdPushConstants(cmd, observerLayout_, VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(p), &p);
  for (const MeshRun& run : runs_) {
    const MeshRange& m = hostRanges_[run.mesh];
    vkCmdDrawIndexed(cmd, m.indexCount, run.count, m.firstIndex, m.vertexOffset, run.first);
  }
  return uint32_t(runs_.size());
}

void ObjectRenderer::checkPath(DrawPath path) const {
  if (!supports(path))
    throw std::runtime_error(
        std::string("DrawPath::IndirectCount needs the drawIndirectCount (Vulkan 1.2) and "
                    "drawIndirectFirstInstance features; ") +
        (drawIndirectCount_ ? "drawIndirectFirstInstance" : "drawIndirectCount") +
        " is not available on '" + ctx_.info().name +
        "' (or was turned off): use DrawPath::PerObjectFallback");
}

void ObjectRenderer::recordReadback(VkCommandBuffer cmd, bool commands) const {
  const uint32_t calls = std::max(1u, callCount());
  copyBuffer(cmd, stats_, statsReadback_, sizeof(ObjectStats));
  copyBuffer(cmd, drawCounts_, countsReadback_, VkDeviceSize(calls) * sizeof(uint32_t));
  // The whole command range: how many are packed is known on the host only afterwards.
  if (commands) copyBuffer(cmd, cmds_, cmdsReadback_, VkDeviceSize(count_) * kCmdSize);
}

ObjectFrame ObjectRenderer::readback(DrawPath path, std::vector<DrawIndexedCmd>* commands) const {
  ObjectFrame frame;
  std::memcpy(&frame.stats, statsReadback_.mapped, sizeof(ObjectStats));
  const uint32_t calls = std::max(1u, callCount());
  const auto* counts = static_cast<const uint32_t*>(countsReadback_.mapped);
  uint64_t total = 0;
  for (uint32_t k = 0; k < calls; ++k) total += counts[k];
  if (total != frame.stats.kept || frame.stats.kept > count_)
    throw std::runtime_error("the objects cull reported " + std::to_string(frame.stats.kept) +
                             " kept of " + std::to_string(count_) + " but draw counts adding to " +
                             std::to_string(total));
  frame.drawCount = uint32_t(total);
  if (commands) {
    const auto* data = static_cast<const DrawIndexedCmd*>(cmdsReadback_.mapped);
    commands->assign(data, data + (path == DrawPath::IndirectCount ? frame.drawCount : count_));
  }
  return frame;
}

void ObjectRenderer::prepareCommandsReadback() {
  if (cmdsReadback_.size < cmds_.size)
    cmdsReadback_ = Buffer(ctx_, cmds_.size, VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUse::Readback);
}

ObjectFrame ObjectRenderer::run(const ObjectFrameParams& params, const ViewSettings* view,
                                DrawPath path, std::vector<DrawIndexedCmd>* commands) {
  checkPath(path);
  if (view && (!target_ || target_->width() != view->width || target_->height() != view->height))
    target_ = std::make_unique<RenderTarget>(ctx_, view->width, view->height);
  if (commands) prepareCommandsReadback();

  VkCommandBuffer cmd = submitter_.begin();
  if (timestamps_) {
    vkCmdResetQueryPool(cmd, timestamps_, 0, kFrameTimestamps);
    vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_TOP_OF_PIPE_BIT, timestamps_, 0);
  }
  recordCull(cmd, params, path);
  if (timestamps_)
    vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, timestamps_, 1);
  uint32_t drawCalls = 0;
  if (view) {
    target_->begin(cmd, view->background);
    drawCalls = recordDraw(cmd, *target_, params, *view, path);
    target_->end(cmd);
  }
  if (timestamps_) vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_ALL_GRAPHICS_BIT, timestamps_, 2);
  recordReadback(cmd, commands != nullptr);
  // The copies' writes (buffers and image) -> the host's reads after the fence.
  memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
  if (timestamps_) vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, timestamps_, 3);

  const auto start = std::chrono::steady_clock::now();
  submitter_.submitAndWait();
  const double submitMs =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();

  ObjectFrame frame = readback(path, commands);
  frame.drawCalls = drawCalls;
  frame.submitToFenceMs = submitMs;
  if (timestamps_) {
    frame.gpu = readFrameTimes(ctx_, timestamps_);
  }
  return frame;
}

ObjectFrame ObjectRenderer::cull(const ObjectFrameParams& params, DrawPath path,
                                 std::vector<DrawIndexedCmd>* commands) {
  return run(params, nullptr, path, commands);
}

ObjectFrame ObjectRenderer::render(const ObjectFrameParams& params, const ViewSettings& view,
                                   DrawPath path, std::vector<DrawIndexedCmd>* commands) {
  return run(params, &view, path, commands);
}

std::span<const uint8_t> ObjectRenderer::pixels() const {
  if (!target_) return {};
  return target_->pixels();
}

uint32_t ObjectRenderer::width() const {
  return target_ ? target_->width() : 0;
}

uint32_t ObjectRenderer::height() const {
  return target_ ? target_->height() : 0;
}

}  // namespace lookout::gpu

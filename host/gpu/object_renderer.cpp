#include "gpu/object_renderer.h"

#include "vk/check.h"
#include "vk/embedded_shaders.h"
#include "vk/graphics_pipeline.h"
#include "vk/vk_objects.h"

#include <glm/gtc/matrix_access.hpp>
#include <glm/gtc/packing.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <stdexcept>
#include <string>

namespace lookout::gpu {

namespace {

constexpr VkDeviceSize kCmdSize = sizeof(DrawIndexedCmd);

// A zero-size buffer is invalid (VUID-VkBufferCreateInfo-size-00912): at least `minimum` bytes.
Buffer storage(const Context& ctx, VkDeviceSize bytes, VkBufferUsageFlags extra,
               VkDeviceSize minimum = 16) {
  return Buffer(ctx, std::max(bytes, minimum), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | extra,
                MemoryUse::DeviceLocal);
}

}  // namespace

constexpr VkDescriptorType kStorage = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;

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
    : ctx_(ctx),
      submitter_(ctx),
      clock_(ctx),
      cullBindings_(ctx, VK_PIPELINE_BIND_POINT_COMPUTE, VK_SHADER_STAGE_COMPUTE_BIT,
                    {{kBindingObjectSpheres, kStorage},
                     {kBindingObjectMeshIds, kStorage},
                     {kBindingMeshRanges, kStorage},
                     {kBindingObjectTiles, kStorage},
                     {kBindingObjectCmds, kStorage},
                     {kBindingObjectDrawCounts, kStorage},
                     {kBindingObjectStats, kStorage}},
                    sizeof(ObjectCullParams)),
      drawBindings_(ctx, VK_PIPELINE_BIND_POINT_GRAPHICS, VK_SHADER_STAGE_VERTEX_BIT,
                    {{kBindingObjectSpheres, kStorage}, {kBindingObjectMeshIds, kStorage}},
                    sizeof(MeshDrawParams)),
      observerBindings_(ctx, VK_PIPELINE_BIND_POINT_GRAPHICS, VK_SHADER_STAGE_VERTEX_BIT,
                        {{kBindingObjectSpheres, kStorage},
                         {kBindingObserverObjectCull, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER}},
                        sizeof(ObserverMeshParams)) {
  cull_.r = this;
  draw_.r = this;
  readback_.r = this;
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

  cullPipeline_ = makeComputePipeline(ctx, cullBindings_.layout(), spirv::cullObjectsComp());
  drawPipeline_ = createMeshPipeline(ctx, drawBindings_.layout(), depthFormat_, spirv::meshVert(),
                                     spirv::meshFrag());
  makeObserverPipeline();
  setObjects({}, {});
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

void ObjectRenderer::setFrame(const ObjectFrameParams& params, DrawPath path,
                              const ViewSettings& view, bool commands) {
  checkPath(path);
  params_ = params;
  path_ = path;
  view_ = view;
  wantCommands_ = commands;
  drawCalls_ = 0;
  if (commands && cmdsReadback_.size < cmds_.size)
    cmdsReadback_ = Buffer(ctx_, cmds_.size, VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUse::Readback);
}

void ObjectRenderer::recordCull(
    VkCommandBuffer cmd) const {  // The previous frame's reads (indirect commands, copies) and
                                  // writes (cull, copies into the
  // readback buffers) -> this frame's cull and copy writes: write-after-read needs the execution
  // dependency, write-after-write the memory one.
  memoryBarrier(cmd,
                VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT |
                    VK_PIPELINE_STAGE_2_COPY_BIT,
                VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT | VK_ACCESS_2_TRANSFER_WRITE_BIT,
                VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_2_COPY_BIT,
                VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT |
                    VK_ACCESS_2_TRANSFER_WRITE_BIT);

  ObjectCullParams p = objectCullParams(params_);
  p.count = count_;
  p.compaction =
      path_ == DrawPath::IndirectCount ? kObjectCompactionPacked : kObjectCompactionPerObject;
  p.drawsPerCall = drawsPerCall_;
  p.firstInstanceIsIndex = firstInstance_ ? 1u : 0u;
  p.meshCount = meshCount_;
  // Round up so the last partial tile runs (the shader bounds-checks); cap at the device's limit
  // and let the shader's grid-stride loop cover the rest.
  const uint64_t tiles = (uint64_t(count_) + kObjectTileSize - 1) / kObjectTileSize;
  const uint32_t groups = uint32_t(std::min<uint64_t>(tiles, maxWorkGroups_));

  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, cullPipeline_);
  cullBindings_.bind(cmd, {bufferRange(spheres_), bufferRange(meshIds_), bufferRange(meshRanges_),
                           bufferRange(tiles_), bufferRange(cmds_), bufferRange(drawCounts_),
                           bufferRange(stats_)});
  p.pass = kObjectPassCount;
  cullBindings_.pushConstants(cmd, &p, sizeof(p));
  if (groups > 0) vkCmdDispatch(cmd, groups, 1, 1);
  // Count's per-tile counts (shader write) -> Scan's reads of them and its writes of the offsets.
  memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
  // Always runs, also for 0 objects: it writes the stats and the draw counts.
  p.pass = kObjectPassScan;
  cullBindings_.pushConstants(cmd, &p, sizeof(p));
  vkCmdDispatch(cmd, 1, 1, 1);
  if (groups > 0) {
    // Scan's tile offsets (shader write) -> Write's reads of them.
    memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_READ_BIT);
    p.pass = kObjectPassWrite;
    cullBindings_.pushConstants(cmd, &p, sizeof(p));
    vkCmdDispatch(cmd, groups, 1, 1);
  }
  // The cull's writes of the commands, draw counts and stats -> the indirect draw's reads of the
  // commands and counts, and the copies of all three back to the host.
  memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT | VK_PIPELINE_STAGE_2_COPY_BIT,
                VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT | VK_ACCESS_2_TRANSFER_READ_BIT);
}

void ObjectRenderer::recordDraw(VkCommandBuffer cmd, const RenderTarget& target) {
  // The pipeline was made for RenderTarget's formats (the same choice: sRGB colour, the first
  // depth format the device has of D32, X8_D24, D16).
  if (target.colorFormat() != kTargetColorFormat || target.depthFormat() != depthFormat_)
    throw std::runtime_error(
        "ObjectRenderer: the render target's formats differ from the mesh pipeline's");
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, drawPipeline_);
  drawBindings_.bind(cmd, {bufferRange(spheres_), bufferRange(meshIds_)});
  VkDeviceSize zero = 0;
  vkCmdBindVertexBuffers(cmd, 0, 1, vertices_.handle.ptr(), &zero);
  vkCmdBindIndexBuffer(cmd, indices_.handle, 0, VK_INDEX_TYPE_UINT32);
  MeshDrawParams d{};
  d.projection = projection(view_);
  d.TrRight = glm::row(params_.Tr, 0);
  d.TrUp = glm::row(params_.Tr, 1);
  d.TrOut = glm::row(params_.Tr, 2);
  d.depthNear = view_.depthNear;
  d.depthFar = view_.depthFar > view_.depthNear ? view_.depthFar : view_.depthNear + 1.0f;
  d.objectBase = 0;
  // Far meshes fade to the background; the default one (whatever its alpha: --background
  // transparent) is sent as 0 so its exact value is kept.
  if (glm::vec3(view_.background) != glm::vec3(ViewSettings{}.background)) {
    const glm::vec4 c = glm::clamp(view_.background, 0.0f, 1.0f);
    d.fogColor = glm::packUnorm4x8(glm::vec4(glm::vec3(c), 1.0f));
  }
  drawBindings_.pushConstants(cmd, &d, sizeof(d));

  uint32_t calls = 0;
  const uint32_t L = drawsPerCall_;
  const uint32_t stride = uint32_t(kCmdSize);
  if (path_ == DrawPath::IndirectCount) {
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
        vkCmdPushConstants(cmd, drawBindings_.layout(), VK_SHADER_STAGE_VERTEX_BIT,
                           offsetof(MeshDrawParams, objectBase), sizeof(uint32_t), &d.objectBase);
      }
      vkCmdDrawIndexedIndirect(cmd, cmds_.handle, i * kCmdSize, 1, stride);
    }
  }
  drawCalls_ = calls;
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

void ObjectRenderer::recordReadback(VkCommandBuffer cmd) const {
  const uint32_t calls = std::max(1u, callCount());
  copyBuffer(cmd, stats_, statsReadback_, 0, sizeof(ObjectStats));
  copyBuffer(cmd, drawCounts_, countsReadback_, 0, VkDeviceSize(calls) * sizeof(uint32_t));
  // The whole command range: how many are packed is known on the host only afterwards.
  if (wantCommands_) copyBuffer(cmd, cmds_, cmdsReadback_, 0, VkDeviceSize(count_) * kCmdSize);
  // The copies' writes -> the host's reads after the fence.
  memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
}

void ObjectRenderer::collect() {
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
  frame.drawCalls = drawCalls_;
  if (wantCommands_) {
    const auto* data = static_cast<const DrawIndexedCmd*>(cmdsReadback_.mapped);
    commands_.assign(data, data + (path_ == DrawPath::IndirectCount ? frame.drawCount : count_));
  }
  frame_ = frame;
}

ObjectFrame ObjectRenderer::run(const ObjectFrameParams& params, const ViewSettings* view,
                                DrawPath path, std::vector<DrawIndexedCmd>* commands) {
  setFrame(params, path, view ? *view : ViewSettings{}, commands != nullptr);
  if (view && (!image_ || image_->width() != view->width || image_->height() != view->height))
    image_ = std::make_unique<CameraView>(ctx_, view->width, view->height);
  if (view) image_->set(view->background, {&draw_});
  const Frame frame = {
      clock_.start(),     &cull_,     clock_.afterCull(),  view ? image_.get() : nullptr,
      clock_.afterDraw(), &readback_, clock_.afterCopies()};
  const double ms = frame.run(submitter_);
  frame_.submitToFenceMs = ms;
  frame_.gpu = clock_.times();
  if (commands) *commands = commands_;
  return frame_;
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
  if (!image_) return {};
  return image_->pixels();
}

uint32_t ObjectRenderer::width() const {
  return image_ ? image_->width() : 0;
}

uint32_t ObjectRenderer::height() const {
  return image_ ? image_->height() : 0;
}

}  // namespace lookout::gpu

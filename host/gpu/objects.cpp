#include "gpu/objects.h"

#include "vk/check.h"
#include "vk/vk_objects.h"

#include <algorithm>
#include <array>
#include <cmath>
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

const char* drawPathName(DrawPath path) {
  return path == DrawPath::IndirectCount ? "IndirectCount" : "PerObjectFallback";
}

std::vector<MeshRange> meshRanges(const scene::MeshLibrary& meshes) {
  std::vector<MeshRange> ranges;
  for (const scene::Mesh& m : meshes.meshes)
    ranges.push_back({m.indexCount, m.firstIndex, m.vertexOffset, 0});
  return ranges;
}

Objects::Objects(const Context& ctx, const scene::MeshLibrary& meshes, const ObjectOptions& options)
    : ctx_(ctx), uploads_(ctx) {
  if (meshes.meshes.empty() || meshes.vertices.empty() || meshes.indices.empty())
    throw std::runtime_error("Objects: the mesh library is empty");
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
  for (const scene::Mesh& m : meshes.meshes)
    if (uint64_t(m.firstIndex) + m.indexCount > meshes.indices.size() || m.vertexOffset < 0)
      throw std::runtime_error("Objects: mesh '" + m.name + "' is outside the buffers");
  const std::vector<MeshRange> ranges = gpu::meshRanges(meshes);
  hostRanges_ = ranges;
  vertices_ = Buffer(ctx, meshes.vertices.size() * sizeof(glm::vec4),
                     VK_BUFFER_USAGE_VERTEX_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                     MemoryUse::DeviceLocal);
  indices_ = Buffer(ctx, meshes.indices.size() * sizeof(uint32_t),
                    VK_BUFFER_USAGE_INDEX_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                    MemoryUse::DeviceLocal);
  meshRanges_ = storage(ctx, ranges.size() * sizeof(MeshRange), VK_BUFFER_USAGE_TRANSFER_DST_BIT);
  upload(ctx, uploads_, vertices_, std::as_bytes(std::span(meshes.vertices)));
  upload(ctx, uploads_, indices_, std::as_bytes(std::span(meshes.indices)));
  upload(ctx, uploads_, meshRanges_, std::as_bytes(std::span(ranges)));
  stats_ = storage(ctx, sizeof(ObjectStats), VK_BUFFER_USAGE_TRANSFER_SRC_BIT);

  set({}, {});
}

bool Objects::supports(DrawPath path) const {
  if (path == DrawPath::IndirectCount) return drawIndirectCount_ && firstInstance_;
  return true;
}

uint32_t Objects::callCount() const {
  return count_ / drawsPerCall_ + (count_ % drawsPerCall_ != 0 ? 1 : 0);
}

void Objects::set(std::span<const glm::vec4> spheres, std::span<const uint32_t> meshIds) {
  if (spheres.size() != meshIds.size())
    throw std::invalid_argument("Objects::set: " + std::to_string(spheres.size()) +
                                " spheres but " + std::to_string(meshIds.size()) + " mesh ids");
  for (size_t i = 0; i < spheres.size(); ++i) {
    if (meshIds[i] >= meshCount_)
      throw std::invalid_argument("Objects::set: object " + std::to_string(i) + " has mesh id " +
                                  std::to_string(meshIds[i]) + "; the library has " +
                                  std::to_string(meshCount_) + " meshes");
    // A negative radius would draw the mesh point-reflected and inside out. NaN and Inf pass:
    // the cull removes and counts them.
    if (std::isfinite(spheres[i].w) && spheres[i].w < 0.0f)
      throw std::invalid_argument("Objects::set: object " + std::to_string(i) +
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
  }
  const VkDeviceSize countBytes = calls * sizeof(uint32_t);
  if (drawCounts_.size < countBytes) {
    drawCounts_ = storage(ctx_, countBytes,
                          VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT);
  }
  upload(ctx_, uploads_, spheres_, std::as_bytes(spheres));
  upload(ctx_, uploads_, meshIds_, std::as_bytes(meshIds));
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

void Objects::checkPath(DrawPath path) const {
  if (!supports(path))
    throw std::runtime_error(
        std::string("DrawPath::IndirectCount needs the drawIndirectCount (Vulkan 1.2) and "
                    "drawIndirectFirstInstance features; ") +
        (drawIndirectCount_ ? "drawIndirectFirstInstance" : "drawIndirectCount") +
        " is not available on '" + ctx_.info().name +
        "' (or was turned off): use DrawPath::PerObjectFallback");
}

}  // namespace lookout::gpu

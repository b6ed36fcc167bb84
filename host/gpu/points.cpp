#include "gpu/points.h"

#include <algorithm>
#include <atomic>
#include <stdexcept>
#include <string>

namespace lookout::gpu {

namespace {

std::string mib(uint64_t bytes) {
  return std::to_string((bytes + (1 << 20) - 1) >> 20) + " MiB";
}

uint64_t nextVersion() {
  static std::atomic<uint64_t> last{0};
  return ++last;
}

}  // namespace

Points::Points(const Context& ctx) : ctx_(ctx), uploads_(ctx), limits_(cullLimitsOf(ctx)) {
  set({});
}

void Points::changed() {
  chunks_ = planChunks(count_, limits_);
  version_ = nextVersion();
}

void Points::setLimits(const CullLimits& limits) {
  limits_ = limits;
  changed();
}

uint32_t Points::segmentCount() const {
  return uint32_t((uint64_t(count_) + kPointsPerSegment - 1) / kPointsPerSegment);
}

CullBindings Points::cullBindings(const Buffer& params) const {
  return {&params, &points_, &survivors_, &drawCmds_, &segmentStats_, &survivorIndex_};
}

RasterBindings Points::rasterBindings() const {
  return {&survivors_, &drawCmds_,       &survivorIndex_, hasColors_ ? &colors_ : nullptr,
          chunks_,     limits_.maxGroups};
}

void Points::setColors(std::span<const uint32_t> colors) {
  if (!colors.empty() && colors.size() != count_)
    throw std::invalid_argument(std::to_string(colors.size()) + " colours for " +
                                std::to_string(count_) + " points");
  if (colors.empty()) {
    hasColors_ = false;
    changed();
    return;
  }
  setColors([&](uint64_t first, std::span<uint32_t> out) {
    std::copy_n(colors.begin() + ptrdiff_t(first), out.size(), out.begin());
  });
}

void Points::setColors(const ColorFill& fill) {
  const uint64_t bytes = uint64_t(count_) * sizeof(uint32_t);
  hasColors_ = count_ > 0;
  if (hasColors_) {
    if (colors_.size < bytes)
      colors_ =
          Buffer(ctx_, bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                 MemoryUse::DeviceLocal);
    uploadFilled(ctx_, uploads_, colors_, bytes, sizeof(uint32_t),
                 [&](uint64_t offset, std::span<std::byte> piece) {
                   fill(offset / sizeof(uint32_t), {reinterpret_cast<uint32_t*>(piece.data()),
                                                    piece.size() / sizeof(uint32_t)});
                 });
  }
  changed();
}

void Points::set(std::span<const glm::vec4> points) {
  set(points.size(), [&](uint64_t first, std::span<glm::vec4> out) {
    std::copy_n(points.begin() + ptrdiff_t(first), out.size(), out.begin());
  });
}

void Points::set(uint64_t count, const PointFill& fill) {
  // Check everything before Vulkan sees a request it cannot meet; a file larger than this is
  // streamed through here chunk by chunk (app/render/render_stream.h).
  const uint64_t n = count;
  if (n > UINT32_MAX) throw std::runtime_error(std::to_string(n) + " points exceed 2^32");
  const uint64_t segments = (n + kPointsPerSegment - 1) / kPointsPerSegment;
  const uint64_t pointBytes = std::max<uint64_t>(n * sizeof(vec4), sizeof(vec4));
  const uint64_t total = 2 * pointBytes + n * sizeof(uint32_t) +
                         segments * (sizeof(DrawCmd) + sizeof(SegmentStats)) * 2;
  if (ctx_.largestDeviceLocalHeap && total > ctx_.largestDeviceLocalHeap)
    throw std::runtime_error(std::to_string(n) + " points need " + mib(total) +
                             " of device memory; the largest heap of '" + ctx_.info().name +
                             "' has " + mib(ctx_.largestDeviceLocalHeap));
  const uint64_t oneBuffer =
      std::min(ctx_.maxMemoryAllocationSize ? ctx_.maxMemoryAllocationSize : UINT64_MAX,
               ctx_.maxBufferSize ? ctx_.maxBufferSize : UINT64_MAX);
  if (pointBytes > oneBuffer)
    throw std::runtime_error(std::to_string(n) + " points need a " + mib(pointBytes) +
                             " buffer; '" + ctx_.info().name + "' allows at most " +
                             mib(oneBuffer));

  if (points_.size < pointBytes) {
    const VkBufferUsageFlags storage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
    // Also a vertex buffer: the observer view draws every input point.
    points_ = Buffer(ctx_, pointBytes,
                     storage | VK_BUFFER_USAGE_TRANSFER_DST_BIT | VK_BUFFER_USAGE_VERTEX_BUFFER_BIT,
                     MemoryUse::DeviceLocal);
    survivors_ =
        Buffer(ctx_, pointBytes,
               storage | VK_BUFFER_USAGE_VERTEX_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
               MemoryUse::DeviceLocal);
    survivorIndex_ = Buffer(ctx_, pointBytes / 4, storage | VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                            MemoryUse::DeviceLocal);
  }
  const VkDeviceSize cmdBytes = std::max<uint64_t>(segments, 1) * sizeof(DrawCmd);
  if (drawCmds_.size < cmdBytes) {
    drawCmds_ = Buffer(ctx_, cmdBytes,
                       VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT |
                           VK_BUFFER_USAGE_TRANSFER_SRC_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                       MemoryUse::DeviceLocal);
    segmentStats_ = Buffer(ctx_, cmdBytes,
                           VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                           MemoryUse::DeviceLocal);
  }
  uploadFilled(ctx_, uploads_, points_, n * sizeof(vec4), sizeof(vec4),
               [&](uint64_t offset, std::span<std::byte> piece) {
                 fill(offset / sizeof(vec4),
                      {reinterpret_cast<glm::vec4*>(piece.data()), piece.size() / sizeof(vec4)});
               });
  count_ = uint32_t(n);
  hasColors_ = false;  // new points: their colours, if any, come with setColors
  changed();
}

}  // namespace lookout::gpu

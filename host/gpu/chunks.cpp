#include "gpu/chunks.h"

#include "shared.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace lookout::gpu {

CullLimits cullLimitsOf(const Context& ctx) {
  const VkPhysicalDeviceLimits& l = ctx.properties.limits;
  return {l.maxStorageBufferRange, l.maxComputeWorkGroupCount[0],
          l.minStorageBufferOffsetAlignment};
}

uint64_t chunkQuantum(const CullLimits& limits) {
  // The tightest offset is the DrawCmds binding: 16 bytes per segment.
  const uint64_t a = std::max<uint64_t>(limits.offsetAlignment, 16);
  return uint64_t(kPointsPerSegment) * (a / 16 + (a % 16 ? 1 : 0));
}

std::vector<Chunk> planChunks(uint64_t count, const CullLimits& limits) {
  const uint64_t quantum = chunkQuantum(limits);
  const uint64_t perChunk = (limits.maxBindingBytes / sizeof(vec4)) / quantum * quantum;
  if (perChunk == 0 || limits.maxGroups == 0)
    throw std::runtime_error("device limits too small for one chunk of " + std::to_string(quantum) +
                             " points (maxStorageBufferRange " +
                             std::to_string(limits.maxBindingBytes) + ")");
  if (count > UINT32_MAX)
    throw std::runtime_error(std::to_string(count) + " points exceed the 2^32 a frame indexes");
  std::vector<Chunk> chunks;
  for (uint64_t first = 0; first < count; first += perChunk) {
    Chunk c;
    c.firstPoint = uint32_t(first);
    c.count = uint32_t(std::min(perChunk, count - first));
    c.firstSegment = uint32_t(first / kPointsPerSegment);
    c.segments = (c.count + kPointsPerSegment - 1) / kPointsPerSegment;
    chunks.push_back(c);
  }
  return chunks;
}

}  // namespace lookout::gpu

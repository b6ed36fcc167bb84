// Splitting a point cull into dispatches that fit the device: each chunk's buffers are bound at
// an offset (so no binding exceeds maxStorageBufferRange) and each dispatch has at most
// maxComputeWorkGroupCount[0] groups (the shaders stride over the rest). Limits are read off the
// device, or lowered by tests to put a seam every few segments.
#pragma once

#include "vk/context.h"

#include <cstdint>
#include <vector>

namespace lookout::gpu {

struct CullLimits {
  uint64_t maxBindingBytes = 0;  // maxStorageBufferRange
  uint32_t maxGroups = 0;        // maxComputeWorkGroupCount[0]
  uint64_t offsetAlignment = 0;  // minStorageBufferOffsetAlignment
};
CullLimits cullLimitsOf(const Context& ctx);

struct Chunk {
  uint32_t firstPoint = 0;    // global index of the first point
  uint32_t count = 0;         // points in the chunk
  uint32_t firstSegment = 0;  // firstPoint / kPointsPerSegment
  uint32_t segments = 0;      // segments in the chunk (the last may be partial)
};

// Points per chunk are a multiple of this, so every chunk starts on a segment and every
// per-chunk binding offset (vec4 points, uint indices, 16-byte DrawCmds) is aligned.
uint64_t chunkQuantum(const CullLimits& limits);

// Chunks covering [0, count) in order; none for count == 0. Throws if the limits are too small
// for one quantum.
std::vector<Chunk> planChunks(uint64_t count, const CullLimits& limits);

}  // namespace lookout::gpu

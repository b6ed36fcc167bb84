// An octree index's nodes on the GPU: every node's bounding sphere (c, r) and point spacing, as
// index::nodeSpheres and index::nodeSpacings give them, and what the node cull writes (one
// gpu::NodeTest per node). Uploaded once, with its own one-shot copies, as gpu::Points and
// gpu::Objects are; the node cull and its readback of a frame read them (gpu/renderer.h).
#pragma once

#include "shared.h"
#include "vk/resources.h"

#include <cstdint>
#include <span>

namespace lookout::gpu {

class Nodes {
 public:
  // Uploads the nodes (any count, 0 too). NaN or Inf in a sphere is allowed (culled as
  // non-finite, as an object's). Throws std::invalid_argument for a size mismatch,
  // std::runtime_error when the tests would exceed one storage binding (maxStorageBufferRange).
  Nodes(const Context& ctx, std::span<const glm::vec4> spheres, std::span<const float> spacings);

  uint32_t count() const { return count_; }
  uint32_t maxWorkGroups() const { return maxWorkGroups_; }

  // What the passes bind.
  const Buffer& spheres() const { return spheres_; }
  const Buffer& spacings() const { return spacings_; }
  const Buffer& tests() const { return tests_; }

 private:
  uint32_t count_ = 0;
  uint32_t maxWorkGroups_ = 1;
  Buffer spheres_, spacings_, tests_;
};

}  // namespace lookout::gpu

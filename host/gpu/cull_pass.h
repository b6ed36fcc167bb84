// The compute pass of the point cull: one descriptor set per chunk (gpu/chunks.h), one dispatch
// per chunk. Three kernels share the interface (shaders/cull_common.glsl): the stable cull
// lookout uses, and two bench baselines.
#pragma once

#include "gpu/chunks.h"
#include "gpu/resources.h"
#include "shared.h"

#include <array>
#include <vector>

namespace lookout::gpu {

enum class CullKernel {
  Stable,         // cull_points.comp: per-segment compaction, input order, no global atomics
  Atomic,         // cull_points_atomic.comp: one atomicAdd per survivor (bench baseline)
  TransformOnly,  // transform_points.comp: no compaction at all (bench ceiling)
};
const char* kernelName(CullKernel k);

struct CullBindings {
  const Buffer* params = nullptr;         // CullParams (uniform)
  const Buffer* points = nullptr;         // vec4 per point
  const Buffer* survivors = nullptr;      // vec4 per point
  const Buffer* drawCmds = nullptr;       // DrawCmd per segment
  const Buffer* segmentStats = nullptr;   // SegmentStats per segment
  const Buffer* survivorIndex = nullptr;  // uint per point
};

class CullPass {
 public:
  explicit CullPass(const Context& ctx);
  ~CullPass();
  CullPass(const CullPass&) = delete;
  CullPass& operator=(const CullPass&) = delete;

  // Makes one descriptor set per chunk, each buffer bound at the chunk's range.
  void bind(const CullBindings& buffers, const std::vector<Chunk>& chunks);
  // Records one dispatch per chunk. Chunks write disjoint ranges, so no barrier between them.
  void record(VkCommandBuffer cmd, CullKernel kernel, bool writeIndex) const;

 private:
  VkPipeline pipeline(CullKernel kernel) const;  // made on first use (JIT is not free)
  void release();

  const Context& ctx_;
  VkDescriptorSetLayout setLayout_ = VK_NULL_HANDLE;
  VkPipelineLayout layout_ = VK_NULL_HANDLE;
  mutable std::array<VkPipeline, 3> pipelines_{};
  VkDescriptorPool pool_ = VK_NULL_HANDLE;
  std::vector<VkDescriptorSet> sets_;
  std::vector<Chunk> chunks_;
};

}  // namespace lookout::gpu

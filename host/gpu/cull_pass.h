// The compute pass of the point cull: one descriptor set per chunk (gpu/chunks.h), one dispatch
// per chunk. Four kernels share the interface (shaders/cull_common.glsl): the stable cull in two
// work splits (the device picks one), and two bench baselines.
#pragma once

#include "gpu/chunks.h"
#include "gpu/resources.h"
#include "shared.h"

#include <array>
#include <vector>

namespace lookout::gpu {

enum class CullKernel {
  Stable,           // the device's stable kernel: stableKernelFor(ctx); the one lookout uses
  StableLanes,      // cull_points.comp: a segment per invocation (CPU devices)
  StableSubgroups,  // cull_points_subgroup.comp: a segment per subgroup, ballots (GPUs)
  Atomic,           // cull_points_atomic.comp: one atomicAdd per survivor (bench baseline)
  TransformOnly,    // transform_points.comp: no compaction, the device's split (bench ceiling)
};
const char* kernelName(CullKernel k);
// Stable, StableLanes and StableSubgroups: same survivors, DrawCmds and stats, byte for byte.
bool isStable(CullKernel k);
// StableLanes on a CPU device, StableSubgroups on any other (see shaders/cull_points.comp).
CullKernel stableKernelFor(const Context& ctx);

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

  // Makes one descriptor set per chunk, each buffer bound at the chunk's range. No dispatch has
  // more than maxGroups workgroups (the shaders stride over the rest).
  void bind(const CullBindings& buffers, const std::vector<Chunk>& chunks, uint32_t maxGroups);
  // Records one dispatch per chunk. Chunks write disjoint ranges, so no barrier between them.
  void record(VkCommandBuffer cmd, CullKernel kernel, bool writeIndex) const;

 private:
  CullKernel resolve(CullKernel kernel) const;   // Stable -> the device's
  VkPipeline pipeline(CullKernel kernel) const;  // made on first use (JIT is not free)
  uint64_t groupsFor(CullKernel kernel, const Chunk& chunk) const;
  void release();

  const Context& ctx_;
  VkDescriptorSetLayout setLayout_ = VK_NULL_HANDLE;
  VkPipelineLayout layout_ = VK_NULL_HANDLE;
  mutable std::array<VkPipeline, 5> pipelines_{};
  VkDescriptorPool pool_ = VK_NULL_HANDLE;
  std::vector<VkDescriptorSet> sets_;
  std::vector<Chunk> chunks_;
  uint32_t maxGroups_ = 0;
  CullKernel stable_;
};

}  // namespace lookout::gpu

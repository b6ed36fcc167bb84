// The point cull as a pass of the frame: one dispatch per chunk (gpu/chunks.h), each with the
// chunk's ranges of the buffers bound (vk/descriptors.h), of a kernel of the cull interface
// (shaders/cull_common.glsl). lookout's kernel is the stable cull, in the work split the device
// suits (stableKernelFor); the bench builds its baselines on the same interface
// (host/app/bench/bench_kernels.h).
#pragma once

#include "gpu/chunks.h"
#include "gpu/frame.h"
#include "gpu/pass.h"
#include "shared.h"
#include "vk/descriptors.h"
#include "vk/owned.h"
#include "vk/resources.h"

#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace lookout::gpu {

// How a kernel maps its invocations onto the points: it decides the dispatch's size.
enum class WorkSplit { SegmentPerInvocation, SegmentPerSubgroup, PointPerInvocation };

// A kernel of the cull interface: its SPIR-V, its split, and the value of its specialization
// constant 0 (a bool) when it takes one.
struct CullKernelCode {
  std::string name;
  std::span<const uint32_t> spirv;
  WorkSplit split = WorkSplit::PointPerInvocation;
  std::optional<bool> constant0;
};

// The stable cull's two work splits: the same survivors, DrawCmds and stats, byte for byte.
enum class CullKernel {
  Stable,           // the device's: stableKernelFor(ctx)
  StableLanes,      // cull_points.comp: a segment per invocation (CPU devices)
  StableSubgroups,  // cull_points_subgroup.comp: a segment per subgroup, ballots (GPUs)
};
const char* kernelName(CullKernel k);
// StableLanes on a CPU device, StableSubgroups on any other (see shaders/cull_points.comp).
CullKernel stableKernelFor(const Context& ctx);
CullKernelCode kernelCode(const Context& ctx, CullKernel kernel);

struct CullBindings {
  const Buffer* params = nullptr;         // CullParams (uniform)
  const Buffer* points = nullptr;         // vec4 per point
  const Buffer* survivors = nullptr;      // vec4 per point
  const Buffer* drawCmds = nullptr;       // DrawCmd per segment
  const Buffer* segmentStats = nullptr;   // SegmentStats per segment
  const Buffer* survivorIndex = nullptr;  // uint per point
};

class CullPass : public Pass {
 public:
  explicit CullPass(const Context& ctx);

  // The buffers, bound at each chunk's ranges when recorded. No dispatch has more than maxGroups
  // workgroups (the shaders stride over the rest).
  void bind(const CullBindings& buffers, const std::vector<Chunk>& chunks, uint32_t maxGroups);
  // The kernel the next frames run, its pipeline made for `cullMode` (kCullModeBehind or
  // kCullModeFrustum, the CullParams' mode) on first use: llvmpipe compiles a pipeline at its
  // first dispatch, so a run compiles only the mode it uses. And whether they write each
  // survivor's input index.
  void setKernel(const CullKernelCode& kernel, uint32_t cullMode, bool writeIndex);

  // The previous frame's reads of the outputs -> these writes; one dispatch per chunk (chunks
  // write disjoint ranges, so no barrier between them); the writes -> the indirect draw's, the
  // vertex fetch's and the copies' reads.
  void record(VkCommandBuffer cmd) override;
  const char* label() const override { return "point cull"; }
  uint64_t invocations() const { return invocations_.count(); }  // after the fence

 private:
  VkPipeline pipeline(const CullKernelCode& kernel, uint32_t cullMode);
  uint64_t groupsFor(const CullKernelCode& kernel, const Chunk& chunk) const;

  const Context& ctx_;
  PipelineBindings bindings_;
  std::map<std::string, vk::Pipeline> pipelines_;
  CullBindings buffers_;
  std::vector<Chunk> chunks_;
  uint32_t maxGroups_ = 0;
  CullKernelCode kernel_;
  uint32_t cullMode_ = kCullModeBehind;
  VkPipeline current_ = VK_NULL_HANDLE;  // pipelines_'s entry for kernel_ and cullMode_
  bool writeIndex_ = false;
  InvocationCounter invocations_;
};

}  // namespace lookout::gpu

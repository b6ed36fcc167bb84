// The GPU point cull against the CPU reference: the check every GPU cull test makes.
#pragma once

#include "gpu/renderer.h"

#include <vector>

namespace lookout::test {

// Runs `kernel` and the CPU reference on the same points and parameters and checks that they
// keep exactly the same points in the same (input) order, count them the same, write a DrawCmd
// per segment, and transform the survivors alike. Returns the GPU's output for further checks.
// `uploaded` holds `points`.
gpu::CullOutput expectGpuMatchesCpu(gpu::Renderer& renderer, const gpu::Points& uploaded,
                                    const std::vector<glm::vec4>& points,
                                    const gpu::CullParams& params,
                                    gpu::CullKernel kernel = gpu::CullKernel::Stable);
// The same on a fresh renderer.
gpu::CullOutput expectGpuMatchesCpu(gpu::Context& ctx, const std::vector<glm::vec4>& points,
                                    const gpu::CullParams& params,
                                    gpu::CullKernel kernel = gpu::CullKernel::Stable);

// Culls `points` on a renderer with the device's limits, then on a fresh one with `limits` (so
// no segment the chunked run missed can show the whole run's bytes): the chunked output must
// match the CPU and be byte-identical to the whole one. Returns the chunked run's chunks.
std::vector<gpu::Chunk> expectChunkedMatchesWhole(gpu::Context& ctx,
                                                  const std::vector<glm::vec4>& points,
                                                  const gpu::CullParams& params,
                                                  const gpu::CullLimits& limits,
                                                  gpu::CullKernel kernel = gpu::CullKernel::Stable);

}  // namespace lookout::test

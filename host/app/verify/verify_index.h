// `lookout verify --scene DIR`: an index's node decisions on the GPU (gpu::gpuNodeTests, the
// node cull pass) against the CPU reference (index::testNode), node by node and bit for bit
// (verdict, refine, the pixels' float bits), then the tree walk (index::selectNodes) on each
// side's tests: the same nodes drawn, in the same order. From the camera `render --scene DIR`
// would use (the one given, or fitted to the index) and from random cameras around the index,
// in both cull modes, with and without a point budget.
#pragma once

#include "app/cli/camera_options.h"
#include "app/cli/cull_options.h"
#include "app/cli/gpu_session.h"

#include <cstdint>
#include <string>

namespace lookout::app {

// |GPU - CPU| allowed per survivor coordinate, x (1 + |v|): the GPU may fuse Tr*p's multiply-adds,
// which moves the result by a few ulps of the largest term.
inline constexpr double kSurvivorTolerance = 1e-5;

// Exit 0 when every decision matched, 1 naming the first node that did not.
int verifyIndex(const std::string& scene, uint32_t seed, const CameraSetup& cam,
                const CullSettings& cull, const DeviceArgs& device);

}  // namespace lookout::app

// The cull on its own: which points a camera keeps, by the article's test ("An Optimization":
// keep iff (p - eye).Out > t) or by the whole view frustum, with each survivor's view-space
// position. The GPU's (Renderer::cull) and the CPU reference's (cpu::cull) keep exactly the same
// points in the same order, so a user's test can compare them; the positions agree to a few
// float ulps (the GPU may fuse Tr p's multiply-adds).
#pragma once

#include "lookout/camera.h"
#include "lookout/export.h"
#include "lookout/scene.h"

#include <cstdint>
#include <vector>

namespace lookout {
// v1: the API's version in every mangled name (and apart from lookout's internal types).
inline namespace v1 {

enum class CullMode {
  Behind,   // the article's test: keep iff (p - eye).Out > tolerance
  Frustum,  // and nearer than farPlane, and inside the four side planes of the camera's view
};

struct CullOptions {
  CullMode mode = CullMode::Behind;
  float tolerance = 0;         // t
  float farPlane = 500;        // Frustum
  double aspect = 16.0 / 9.0;  // Frustum: width / height (the camera gives fovY, orthoWidth)
};

struct CullStats {
  uint64_t pointsIn = 0, kept = 0, culled = 0;
  uint64_t nonFinite = 0, behind = 0, beyondFar = 0, outsideSides = 0;  // why, summing to culled
};

struct CullResult {
  std::vector<uint32_t> indices;  // input index of each kept point, in input order
  std::vector<float> positions;   // its view-space position Tr p: x, y, z per kept point
  CullStats stats;
};

namespace cpu {
// The CPU reference of the GPU's cull: the same float arithmetic in the same order.
LOOKOUT_API CullResult cull(const Scene& scene, const Camera& camera,
                            const CullOptions& options = {});
}  // namespace cpu

}  // namespace v1
}  // namespace lookout

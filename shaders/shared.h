// GPU data shared by C++ (host/) and GLSL (shaders/): one definition, so the two cannot drift.
// std430 rules; only vec4, mat4 and 4-byte scalars (no bare vec3). Sizes and offsets are
// static_assert-ed in host/gpu/layout_asserts.cpp.
#ifndef LOOKOUT_SHARED_H
#define LOOKOUT_SHARED_H

#ifdef __cplusplus
#include <glm/glm.hpp>

#include <cstdint>
namespace lookout::gpu {
using vec4 = glm::vec4;
using mat4 = glm::mat4;
using uint = std::uint32_t;
#define LOOKOUT_CONST inline constexpr
#else
#define LOOKOUT_CONST const
#endif

// Threads per workgroup of the cull shaders.
LOOKOUT_CONST uint kCullWorkgroupSize = 64;

// Descriptor bindings of the point-cull pipeline (set 0).
LOOKOUT_CONST uint kBindingPointsIn = 0;       // vec4[]: world-space points, w = 1
LOOKOUT_CONST uint kBindingSurvivors = 1;      // vec4[]: kept points in view space, w = 1
LOOKOUT_CONST uint kBindingDrawCmd = 2;        // DrawCmd: vertexCount = number kept
LOOKOUT_CONST uint kBindingCullStats = 3;      // CullStats
LOOKOUT_CONST uint kBindingSurvivorIndex = 4;  // uint[]: input index of each survivor

// Push constants of the point cull: everything a frame's camera decides.
struct CullParams {
  mat4 Tr;     // p_view = Tr * p (the article's transform matrix, R * T)
  vec4 eye;    // xyz: the camera position (T translates by -eye); w unused
  vec4 Out;    // xyz: Out, row 3 of R; w: the tolerance t (keep iff (p - eye).Out > t)
  uint count;  // points in this dispatch
  uint pad0;
  uint pad1;
  uint pad2;
};

// VkDrawIndirectCommand, written by the cull shader.
struct DrawCmd {
  uint vertexCount;
  uint instanceCount;
  uint firstVertex;
  uint firstInstance;
};

// VkDrawIndexedIndirectCommand, for the objects cull.
struct DrawIndexedCmd {
  uint indexCount;
  uint instanceCount;
  uint firstIndex;
  int vertexOffset;
  uint firstInstance;
};

// Per-frame counters read back after the frame. `kept` mirrors DrawCmd.vertexCount.
struct CullStats {
  uint pointsIn;
  uint kept;
  uint culled;
  uint nonFinite;  // culled points with a NaN or Inf coordinate
};

// Push constants of the point draw.
struct DrawParams {
  mat4 projection;  // perspective, left-handed, depth 0..1 (view space -> clip space)
  vec4 depthRange;  // x: nearest view z of the scene, y: farthest; for the depth colour ramp
  float pointSize;
  float pad0;
  float pad1;
  float pad2;
};

#ifdef __cplusplus
}  // namespace lookout::gpu
#endif
#undef LOOKOUT_CONST
#endif  // LOOKOUT_SHARED_H

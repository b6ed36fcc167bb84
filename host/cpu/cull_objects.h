// The CPU reference of shaders/cull_objects.comp: the same decision, computed the same way (this
// file is built with -ffp-contract=off and the shader's d and t - r are `precise`), and the same
// commands in the same order, so the GPU's output can be compared with it byte for byte.
#pragma once

#include "cpu/verdict.h"
#include "shared.h"

#include <cstdint>
#include <span>
#include <vector>

namespace lookout::cpu {

// d = (c - eye).Out for a sphere (c, r), term by term in float, in the shader's order:
// (c.x - eye.x) * Out.x + (c.y - eye.y) * Out.y + (c.z - eye.z) * Out.z.
float objectDistance(const glm::vec4& sphere, const glm::vec4& eye, const glm::vec4& out);
// True when the centre and the radius are all finite.
bool finiteSphere(const glm::vec4& sphere);
// The article's objects test with tolerance t = out.w: keep iff finite and d > t - r, written
// exactly so (never !(d <= t - r)). A non-finite centre or radius is culled: NaN fails d > t - r
// by itself, but an infinite centre or radius can pass it.
bool keepObject(const glm::vec4& sphere, const glm::vec4& eye, const glm::vec4& out);
// The shader's classifySphere(): why an object is culled, or that it is kept (the points'
// Verdict, with the radius as the tolerance). In frustum mode (cullMode == kCullModeFrustum) it
// is also culled when d >= far + r (far = eye.w) or a side distance < -r (unit normals in sides).
Verdict classifyObject(const glm::vec4& sphere, const gpu::ObjectCullParams& params);
// classifyObject(...) == Kept.
bool keepObject(const glm::vec4& sphere, const gpu::ObjectCullParams& params);

struct ObjectCullResult {
  std::vector<uint32_t> keptIndices;  // input indices of the kept objects, in input order
  gpu::ObjectStats stats{};           // objectsIn, kept, culled and each reason
};
ObjectCullResult cullObjects(std::span<const glm::vec4> spheres,
                             const gpu::ObjectCullParams& params);
ObjectCullResult cullObjects(std::span<const glm::vec4> spheres, const glm::vec4& eye,
                             const glm::vec4& out);

// The commands cull_objects.comp writes for `result`. compact: one per kept object, in input
// order, instanceCount 1; else one per object, instanceCount 1 if kept and 0 if not. firstInstance
// is the object's index when firstInstanceIsIndex, else 0. Precondition: meshIds has
// result.stats.objectsIn entries, each < meshes.size().
std::vector<gpu::DrawIndexedCmd> objectCommands(const ObjectCullResult& result,
                                                std::span<const uint32_t> meshIds,
                                                std::span<const gpu::MeshRange> meshes,
                                                bool compact, bool firstInstanceIsIndex = true);

}  // namespace lookout::cpu

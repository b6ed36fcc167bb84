#include "cpu/cull_objects.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace lookout::cpu {

float objectDistance(const glm::vec4& s, const glm::vec4& eye, const glm::vec4& out) {
  return (s.x - eye.x) * out.x + (s.y - eye.y) * out.y + (s.z - eye.z) * out.z;
}

bool finiteSphere(const glm::vec4& s) {
  return std::isfinite(s.x) && std::isfinite(s.y) && std::isfinite(s.z) && std::isfinite(s.w);
}

Verdict classifyObject(const glm::vec4& s, const gpu::ObjectCullParams& p) {
  if (!finiteSphere(s)) return Verdict::NonFinite;
  const float d = objectDistance(s, p.eye, p.Out);
  const float limit = p.Out.w - s.w;  // t - r, rounded to float as the shader does
  if (d > limit) {
    if (p.cullMode == gpu::kCullModeFrustum) {
      const float farLimit = p.eye.w + s.w;
      if (d >= farLimit) return Verdict::BeyondFar;
      for (const glm::vec4& n : p.sides) {
        const float sideLimit = -s.w - n.w;  // -r - c, rounded to float as the shader does
        if (objectDistance(s, p.eye, n) < sideLimit) return Verdict::OutsideSides;
      }
    }
    return Verdict::Kept;
  }
  return Verdict::Behind;
}

bool keepObject(const glm::vec4& s, const gpu::ObjectCullParams& p) {
  return classifyObject(s, p) == Verdict::Kept;
}

bool keepObject(const glm::vec4& s, const glm::vec4& eye, const glm::vec4& out) {
  gpu::ObjectCullParams p{};
  p.eye = eye;
  p.Out = out;
  p.cullMode = gpu::kCullModeBehind;
  return keepObject(s, p);
}

ObjectCullResult cullObjects(std::span<const glm::vec4> spheres, const gpu::ObjectCullParams& p) {
  ObjectCullResult r;
  r.stats.objectsIn = uint32_t(spheres.size());
  for (uint32_t i = 0; i < spheres.size(); ++i) {
    switch (classifyObject(spheres[i], p)) {
      case Verdict::Kept:
        r.keptIndices.push_back(i);
        break;
      case Verdict::NonFinite:
        ++r.stats.nonFinite;
        break;
      case Verdict::Behind:
        ++r.stats.behind;
        break;
      case Verdict::BeyondFar:
        ++r.stats.beyondFar;
        break;
      case Verdict::OutsideSides:
        ++r.stats.outsideSides;
        break;
    }
  }
  r.stats.kept = uint32_t(r.keptIndices.size());
  r.stats.culled = r.stats.objectsIn - r.stats.kept;
  return r;
}

ObjectCullResult cullObjects(std::span<const glm::vec4> spheres, const glm::vec4& eye,
                             const glm::vec4& out) {
  gpu::ObjectCullParams p{};
  p.eye = eye;
  p.Out = out;
  p.cullMode = gpu::kCullModeBehind;
  return cullObjects(spheres, p);
}

std::vector<gpu::DrawIndexedCmd> objectCommands(const ObjectCullResult& result,
                                                std::span<const uint32_t> meshIds,
                                                std::span<const gpu::MeshRange> meshes,
                                                bool compact, bool firstInstanceIsIndex) {
  if (meshIds.size() != result.stats.objectsIn)
    throw std::invalid_argument("objectCommands: " + std::to_string(meshIds.size()) +
                                " mesh ids for " + std::to_string(result.stats.objectsIn) +
                                " objects");
  auto command = [&](uint32_t i, uint32_t instances) {
    const uint32_t id = meshIds[i];
    if (id >= meshes.size())
      throw std::invalid_argument("objectCommands: object " + std::to_string(i) + " has mesh id " +
                                  std::to_string(id) + " of " + std::to_string(meshes.size()));
    const gpu::MeshRange& m = meshes[id];
    return gpu::DrawIndexedCmd{m.indexCount, instances, m.firstIndex, m.vertexOffset,
                               firstInstanceIsIndex ? i : 0u};
  };
  std::vector<gpu::DrawIndexedCmd> cmds;
  if (compact) {
    for (uint32_t i : result.keptIndices) cmds.push_back(command(i, 1));
    return cmds;
  }
  size_t next = 0;  // keptIndices is ascending
  for (uint32_t i = 0; i < result.stats.objectsIn; ++i) {
    const bool kept = next < result.keptIndices.size() && result.keptIndices[next] == i;
    if (kept) ++next;
    cmds.push_back(command(i, kept ? 1u : 0u));
  }
  return cmds;
}

}  // namespace lookout::cpu

#include "scene/mesh_color.h"

#include <algorithm>
#include <stdexcept>
#include <vector>

namespace lookout::scene {

namespace {

// The vertices [first, end) of a mesh: its indices are local, so the highest one bounds it.
size_t vertexEnd(const MeshLibrary& meshes, const Mesh& m) {
  uint32_t top = 0;
  for (uint32_t i = 0; i < m.indexCount; ++i) top = std::max(top, meshes.indices[m.firstIndex + i]);
  return size_t(m.vertexOffset) + (m.indexCount ? size_t(top) + 1 : 0);
}

}  // namespace

ColorKind applyMeshColorMode(MeshLibrary& meshes, const ObjectField& objects, uint32_t firstMesh,
                             bool fileColors, const ColorMode& mode, const glm::dvec3& worldUp,
                             const std::string& name) {
  ColorKind kind = mode.kind;
  if (kind == ColorKind::Auto) return fileColors ? ColorKind::File : ColorKind::Depth;
  const std::string modeName = colorModeName(mode);
  if (kind == ColorKind::File) {
    if (!fileColors)
      throw std::invalid_argument("--color file: " + name +
                                  " has no vertex or material colours (try --color height or "
                                  "solid:r,g,b)");
    return kind;
  }
  if (kind == ColorKind::Depth)
    throw std::invalid_argument(
        "--color depth: a mesh is shaded and faded with distance already; "
        "for " +
        name + " use file, height or solid:r,g,b");
  if (kind == ColorKind::Intensity || kind == ColorKind::Class)
    throw std::invalid_argument("--color " + modeName + ": " + name + " is a mesh, with no " +
                                (kind == ColorKind::Class ? "classification" : "intensity") +
                                "; use file, height or solid:r,g,b");
  // Height and Solid: every vertex of the file's objects.
  const glm::vec3 up(glm::normalize(worldUp));
  struct Range {
    size_t begin, end;
    glm::vec4 sphere;
  };
  std::vector<Range> ranges;
  for (size_t i = 0; i < objects.meshIds.size(); ++i) {
    const uint32_t id = objects.meshIds[i];
    if (id < firstMesh || id >= meshes.meshes.size()) continue;
    const Mesh& m = meshes.meshes[id];
    ranges.push_back({size_t(m.vertexOffset), vertexEnd(meshes, m), objects.spheres[i]});
  }
  const auto height = [&](const Range& r, size_t v) {
    return glm::dot(glm::vec3(r.sphere) + r.sphere.w * glm::vec3(meshes.vertices[v]), up);
  };
  double lo = 0, hi = 0;
  if (kind == ColorKind::Height) {
    std::vector<float> heights;
    for (const Range& r : ranges)
      for (size_t v = r.begin; v < r.end; ++v) heights.push_back(height(r, v));
    lo = percentile(heights, 0.01);
    hi = percentile(heights, 0.99);
  }
  for (const Range& r : ranges)
    for (size_t v = r.begin; v < r.end; ++v) {
      uint32_t c = mode.solid;
      if (kind == ColorKind::Height)
        c = heightRamp(hi > lo ? float((double(height(r, v)) - lo) / (hi - lo)) : 0.5f);
      meshes.vertices[v].w = meshVertexColor(c);
    }
  return kind;
}

}  // namespace lookout::scene

#include "scene/meshes.h"

#include <array>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>

namespace lookout::scene {

namespace {

using Triangle = std::array<uint32_t, 3>;

// Appends one mesh: its vertices normalized onto the unit sphere, its triangles turned where
// needed so that cross(b - a, c - a) points away from the centre (every mesh here is convex and
// centred on the origin, so "outward" is "away from the origin").
void addMesh(MeshLibrary& lib, std::string name, const std::vector<glm::vec3>& positions,
             const std::vector<Triangle>& triangles) {
  Mesh mesh;
  mesh.name = std::move(name);
  mesh.firstIndex = uint32_t(lib.indices.size());
  mesh.indexCount = uint32_t(triangles.size() * 3);
  mesh.vertexOffset = int32_t(lib.vertices.size());
  std::vector<glm::vec3> unitPositions;
  for (const glm::vec3& p : positions) unitPositions.push_back(glm::normalize(p));
  for (const glm::vec3& p : unitPositions) lib.vertices.emplace_back(p, kMeshPalette);
  for (Triangle t : triangles) {
    const glm::vec3 a = unitPositions[t[0]], b = unitPositions[t[1]], c = unitPositions[t[2]];
    if (glm::dot(glm::cross(b - a, c - a), a + b + c) < 0.0f) std::swap(t[1], t[2]);
    lib.indices.insert(lib.indices.end(), t.begin(), t.end());
  }
  lib.meshes.push_back(std::move(mesh));
}

void addCube(MeshLibrary& lib) {
  std::vector<glm::vec3> p;
  for (int i = 0; i < 8; ++i) p.emplace_back(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1);
  // Two triangles per face; vertex i has x from bit 0, y from bit 1, z from bit 2.
  const std::vector<Triangle> t = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6},   // z = -1, +1
                                   {0, 1, 5}, {0, 5, 4}, {2, 6, 7}, {2, 7, 3},   // y = -1, +1
                                   {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};  // x = -1, +1
  addMesh(lib, "cube", p, t);
}

void addOctahedron(MeshLibrary& lib) {
  const std::vector<glm::vec3> p = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},
                                    {0, -1, 0}, {0, 0, 1},  {0, 0, -1}};
  std::vector<Triangle> t;
  for (uint32_t x : {0u, 1u})
    for (uint32_t y : {2u, 3u})
      for (uint32_t z : {4u, 5u}) t.push_back({x, y, z});
  addMesh(lib, "octahedron", p, t);
}

void addIcosahedron(MeshLibrary& lib) {
  const float g = 1.6180339887498949f;  // the golden ratio: vertices (0, +-1, +-g) and cycles
  const std::vector<glm::vec3> p = {{-1, g, 0}, {1, g, 0}, {-1, -g, 0}, {1, -g, 0},
                                    {0, -1, g}, {0, 1, g}, {0, -1, -g}, {0, 1, -g},
                                    {g, 0, -1}, {g, 0, 1}, {-g, 0, -1}, {-g, 0, 1}};
  const std::vector<Triangle> t = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                   {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                   {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                   {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  addMesh(lib, "icosahedron", p, t);
}

// [0, 1) from the top 24 bits: exact in float, the same on every platform.
float unit(std::mt19937& rng) {
  return float(rng() >> 8) * (1.0f / 16777216.0f);
}

}  // namespace

MeshLibrary makeMeshLibrary() {
  MeshLibrary lib;
  addCube(lib);
  addOctahedron(lib);
  addIcosahedron(lib);
  return lib;
}

ObjectField makeObjectField(const ObjectFieldOptions& o) {
  if (o.meshCount == 0) throw std::invalid_argument("object field: meshCount is 0");
  if (!(std::isfinite(o.minRadius) && std::isfinite(o.maxRadius) && o.minRadius >= 0.0f &&
        o.minRadius <= o.maxRadius))
    throw std::invalid_argument("object field: radii [" + std::to_string(o.minRadius) + ", " +
                                std::to_string(o.maxRadius) +
                                ") must be finite, non-negative and in order");
  ObjectField f;
  f.spheres.reserve(o.count);
  f.meshIds.reserve(o.count);
  std::mt19937 rng(o.seed);
  for (size_t i = 0; i < o.count; ++i) {
    // One statement per draw: the order of evaluation of function arguments is unspecified.
    const float x = o.centre.x + o.extent * (2.0f * unit(rng) - 1.0f);
    const float y = o.centre.y + o.extent * (2.0f * unit(rng) - 1.0f);
    const float z = o.centre.z + o.extent * (2.0f * unit(rng) - 1.0f);
    const float r = o.minRadius + (o.maxRadius - o.minRadius) * unit(rng);
    f.spheres.emplace_back(x, y, z, r);
    f.meshIds.push_back(rng() % o.meshCount);
  }
  return f;
}

}  // namespace lookout::scene

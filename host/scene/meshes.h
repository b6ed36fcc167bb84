// Small procedural meshes for the objects mode, all in one shared vertex + index buffer, and a
// deterministic "object field" (bounding spheres + mesh ids) to cull and draw.
//
// Every mesh's vertices lie on the unit sphere, so the sphere (c, r) bounds the mesh scaled by r
// and moved to c: the bounding sphere the article's objects test ("a point in the centre and a
// tolerance equal to the radius") needs. Triangles are wound so that cross(b - a, c - a) points
// out of the mesh.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace lookout::scene {

// Mesh ids of makeMeshLibrary(), in its order.
enum MeshId : uint32_t { kMeshCube = 0, kMeshOctahedron = 1, kMeshIcosahedron = 2, kMeshCount = 3 };

struct Mesh {
  std::string name;
  uint32_t firstIndex = 0;   // into MeshLibrary::indices
  uint32_t indexCount = 0;   // a multiple of 3 (triangle list)
  int32_t vertexOffset = 0;  // added to each index (indices are local to the mesh)
};

// A mesh vertex's w: kMeshPalette for mesh.vert's colour per mesh and object, else 1 + the sRGB
// colour r | g << 8 | b << 16 (at most 2^24: exact in float).
inline constexpr float kMeshPalette = 0.0f;
inline float meshVertexColor(uint32_t rgba) {
  return float((rgba & 0xFFFFFFu) + 1u);
}

struct MeshLibrary {
  // Positions on the unit sphere (a file's: in the unit ball), w the colour (kMeshPalette or
  // meshVertexColor()).
  std::vector<glm::vec4> vertices;
  std::vector<uint32_t> indices;  // triangle lists, local to each mesh
  std::vector<Mesh> meshes;       // indexed by MeshId
};

// Cube, octahedron, icosahedron (kMeshCount meshes), in MeshId order.
MeshLibrary makeMeshLibrary();

struct ObjectField {
  std::vector<glm::vec4> spheres;  // (centre, radius)
  std::vector<uint32_t> meshIds;   // one per sphere, < meshCount
};

struct ObjectFieldOptions {
  size_t count = 10000;
  uint32_t seed = 1;
  glm::vec3 centre{0.0f};  // centres uniform in centre +- extent on each axis
  float extent = 20.0f;
  float minRadius = 0.1f, maxRadius = 0.6f;  // radii uniform in [min, max)
  uint32_t meshCount = kMeshCount;           // mesh ids uniform in [0, meshCount)
};

// Deterministic: the same options give the same field, bit for bit, with any standard library
// (std::mt19937's sequence is fixed by the standard; the mapping to float is done by hand, not
// with std:: distributions, whose output is implementation-defined). Throws std::invalid_argument
// for meshCount == 0, a negative or non-finite radius bound, or minRadius > maxRadius.
ObjectField makeObjectField(const ObjectFieldOptions& options = {});

}  // namespace lookout::scene

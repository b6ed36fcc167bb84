// Triangle meshes from Wavefront OBJ files (tinyobjloader), added to a MeshLibrary so the objects
// mode draws them like the procedural meshes.
#pragma once

#include "scene/meshes.h"

#include <glm/glm.hpp>

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace lookout::scene {

struct ObjMesh {
  uint32_t meshId = 0;     // the new mesh's index in MeshLibrary::meshes
  size_t triangles = 0;    // after triangulating the file's polygons
  glm::vec3 centre{0.0f};  // the bounding sphere in the file's coordinates
  float radius = 0.0f;
};

// Loads `path` (positions only; polygons are triangulated, materials ignored) and appends it to
// `library` as one mesh named after the file. Its vertices are moved and scaled into the unit
// ball (centre -> origin, radius -> 1), as scene/meshes.h asks of every mesh, so the sphere
// (c, r) of an object using it bounds the mesh scaled by r at c. The file's faces are taken as
// OBJ winds them (counter-clockwise seen from outside, so cross(b - a, c - a) points out).
// Throws std::runtime_error "PATH: reason" for an unreadable or malformed file (io/read_input.h's
// and checkObjVertices' reasons, tinyobjloader's message), a face index outside the file's
// vertices, non-finite positions, no triangles, or all vertices in one point.
ObjMesh addObjMesh(MeshLibrary& library, const std::string& path);
// The same from the file's text; `path` names it in the errors.
ObjMesh addObjMeshText(MeshLibrary& library, const std::string& text, const std::string& path);

// lookout's own check of the 'v' lines, which tinyobjloader would read leniently: each holds 3, 4
// or 6-7 finite numbers. Throws std::runtime_error "PATH:LINE: vertex '...': reason".
void checkObjVertices(std::string_view text, const std::string& path);

// True when the name ends in ".obj" (any case): `--scene FILE.obj` is a mesh, not a point file.
bool isObjFile(const std::string& path);

}  // namespace lookout::scene

// Meshes from the files modellers write, read by Assimp: OBJ (with its MTL), PLY with faces, STL
// (ascii and binary), glTF 2.0 (.gltf, .glb), OFF, and the other formats of meshFileExtensions().
// Polygons are triangulated by Assimp (ear clipping: concave faces come out right), a scene's
// node transforms are applied to its vertices, and each of the file's meshes becomes one mesh of
// a MeshLibrary and one object with its own bounding sphere, culled and drawn like the
// procedural ones. Coordinates are returned exactly as the file has them (no axis swap).
//
// Colours (docs/conventions.md, "Mesh colours"): per-vertex colours where the file has them, else
// the material's base colour (glTF baseColorFactor) or diffuse colour (MTL Kd), else the
// palette. glTF's colours are linear (its spec) and are encoded to sRGB; every other format's
// are taken as sRGB, as they are stored.
#pragma once

#include "scene/meshes.h"

#include <glm/glm.hpp>

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace lookout::scene {

enum class MeshFormat { Obj, Ply, Stl, Gltf, Off, Other };

// One of the file's meshes, triangles only, in the file's coordinates (its node transforms
// applied).
struct MeshPart {
  std::string name;
  std::vector<glm::vec3> positions;
  std::vector<uint32_t> indices;  // triangle list into positions
  std::vector<uint32_t> colors;   // RGBA8 sRGB per vertex, or empty: the palette
  bool fileColors = false;        // the colours came from the file (vertex or material)
};

struct MeshFileData {
  MeshFormat format = MeshFormat::Other;
  std::string formatName;       // "OBJ", "PLY", "STL", "glTF 2.0", "OFF", "COLLADA", ...
  std::vector<MeshPart> parts;  // the meshes with triangles
  // A file with no triangles (OBJ 'v'/'p' lines, lines only): its vertices, drawn as points.
  std::vector<glm::vec3> points;
  std::vector<uint32_t> pointColors;  // RGBA8 sRGB per point, or empty
  std::vector<std::string> warnings;  // what was left out (lines, points beside triangles)
  size_t triangles() const;
};

// Reads `path` with Assimp. Throws std::runtime_error "PATH: reason" (the importer's reason, or
// "no vertices", or a non-finite vertex) for an empty or unreadable file.
MeshFileData readMeshFile(const std::string& path);
// The same on bytes in memory; `hint` is the extension without the dot ("obj"), `name` what the
// errors name. For the fuzz harness and tests.
MeshFileData readMeshMemory(std::span<const std::byte> bytes, const std::string& hint,
                            const std::string& name);

// The objects of a mesh file: one per part, each with its own bounding sphere.
struct MeshObjects {
  std::vector<uint32_t> meshIds;   // into MeshLibrary::meshes
  std::vector<glm::vec4> spheres;  // (centre, radius) in the file's coordinates
};

// Appends each part to `library` as one mesh, its vertices moved and scaled into the unit ball
// (scene/meshes.h); `merge` makes all the parts one mesh (for --mesh on an object field). Throws
// std::runtime_error "PATH: every vertex is at one point" for a mesh with no extent.
MeshObjects addMeshParts(MeshLibrary& library, const MeshFileData& data, const std::string& path,
                         bool merge);

// The bounding sphere of every part's vertices: the centre of their box, the farthest vertex's
// distance from it. What the fit frames a mesh file by.
glm::vec4 meshBoundingSphere(const MeshFileData& data);

// True when `path` names a mesh file by its extension (any case): the extensions below, and
// .ply when its header declares a face element with at least one face (a PLY of vertices only is
// a point file, read by lookout's own PLY reader).
bool isMeshFile(const std::string& path);
// ".obj .ply .stl .gltf .glb .off .dae .fbx .3ds .3mf" (.ply: with faces), for help and errors.
const char* meshFileExtensions();

}  // namespace lookout::scene

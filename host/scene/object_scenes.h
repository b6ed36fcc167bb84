// The embedded scenes with objects (`lookout render --scene default|objects|objects:N|mix`) and the
// mesh file scene (`--scene FILE.obj|.stl|.gltf...`): an object field of instanced meshes, alone or
// standing on the ground grid of points, so that points and meshes share one image and one depth
// buffer.
#pragma once

#include "scene/default_scene.h"
#include "scene/meshes.h"

#include <optional>
#include <string>

namespace lookout::scene {

struct ObjectScene {
  std::string name;
  PointScene points;  // empty for the objects-only scenes; bounds span points and objects
  MeshLibrary meshes;
  ObjectField objects;
};

// "default" (the lattice of default_scene.h with meshes at its empty corners), "objects" (10000
// objects in a cube of side 40 around the origin: around the article's camera, so about half are
// behind it), "objects:N" (N of them) or "mix" (the ground grid, 1500 objects standing on it and
// floating above it up to y = 12, and a point cloud of 200000 points around (0, 6, 12)); nullopt
// for any other name. Throws std::invalid_argument for a malformed N.
std::optional<ObjectScene> makeNamedObjectScene(const std::string& name);
const char* objectSceneNames();  // for --help and errors

// A mesh file drawn once where the file puts it: the library's meshes plus the file's, one object
// per mesh of the file, each with its own bounding sphere.
struct MeshFileData;
ObjectScene makeMeshFileScene(const std::string& path, const MeshFileData& data);

// Every object of `scene` uses mesh `meshId` (--mesh FILE on an object field).
void useMesh(ObjectScene& scene, uint32_t meshId);

// The bounds of the spheres (centre -+ radius) joined with the points' bounds.
void updateBounds(ObjectScene& scene);

}  // namespace lookout::scene

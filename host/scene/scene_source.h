// What `lookout render --scene NAME|FILE [--mesh FILE.obj]` draws, loaded once: the points, the
// objects and their meshes, and where they came from (for the depth ramp and the mesh note).
#pragma once

#include "math/camera.h"
#include "scene/file_axes.h"
#include "scene/meshes.h"
#include "scene/obj_mesh.h"
#include "scene/object_scenes.h"

#include <optional>
#include <string>
#include <vector>

namespace lookout::scene {

struct SceneSource {
  PointScene scene;  // the points (none for objects, FILE.obj); bounds include objects
  bool fromFile = false;
  bool hasObjects = false;
  MeshLibrary meshes;
  ObjectField objects;
  std::optional<ObjMesh> objMesh;  // the mesh loaded from --mesh or --scene FILE.obj
  std::string objPath;
  std::string fileFormat;             // a point file's format, "LAS 1.2, point format 3", ...
  std::vector<std::string> warnings;  // what reading the file tolerated, one line each
  FileAxes axes;                      // a file's, mapped into the world on load (the world's
                                      // for an embedded scene)
};

// A name loadScene takes as an embedded scene (default, lattice, grid, cloud[:N], objects[:N],
// mix) rather than a file.
bool isEmbeddedSceneName(const std::string& name);

// An embedded scene by name (scene/procedural.h, scene/object_scenes.h), else an OBJ mesh
// (.obj), else a point file (the loaders `lookout cull` uses). A name wins over a file of the
// same name. `mesh` (--mesh, "" for none) replaces the meshes of an object scene. Throws
// std::invalid_argument naming --scene or --mesh for a name that is neither, or a --mesh that
// does not fit the scene; the loaders' errors otherwise. A file's points and mesh are mapped into
// the world by `axes` (scene/file_axes.h), once, here; an embedded scene ignores it.
SceneSource loadScene(const std::string& name, const std::string& mesh,
                      const FileAxes& axes = worldAxes());

// The view-space depths the colour ramp spans from this camera (the renderer's
// ViewSettings::depthNear/depthFar).
struct DepthRamp {
  float depthNear = 0, depthFar = 0;
};
DepthRamp depthRamp(const SceneSource& s, const Camera& camera);

}  // namespace lookout::scene

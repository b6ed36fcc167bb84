// What `lookout render --scene NAME|FILE [--mesh FILE]` draws, loaded once: the points, the
// objects and their meshes, and where they came from (for the depth ramp and the mesh note).
#pragma once

#include "math/camera.h"
#include "scene/file_axes.h"
#include "scene/mesh_file.h"
#include "scene/meshes.h"
#include "scene/object_scenes.h"

#include <optional>
#include <string>
#include <vector>

namespace lookout::scene {

// A mesh file as loaded, for the report and the fit.
struct MeshNote {
  std::string path;
  MeshFormat format = MeshFormat::Other;
  std::string formatName;  // "OBJ", "glTF 2.0", ...
  size_t triangles = 0, meshes = 0;
  glm::vec4 sphere{0.0f};   // of all its vertices, in the file's coordinates
  bool fileColors = false;  // some vertex or material colour came from the file
};

struct SceneSource {
  PointScene scene;  // the points (none for objects, FILE.obj); bounds include objects
  bool fromFile = false;
  bool hasObjects = false;
  MeshLibrary meshes;
  ObjectField objects;
  std::optional<MeshNote> mesh;       // the mesh file of --mesh or --scene FILE (a mesh format)
  std::string fileFormat;             // a point file's format, "LAS 1.2, point format 3", ...
  std::vector<std::string> warnings;  // what reading the file tolerated, one line each
  FileAxes axes;                      // a file's, mapped into the world on load (the world's
                                      // for an embedded scene)
  bool axesFixed = false;             // an index's: its own, --up / --handedness refused
};

// A name loadScene takes as an embedded scene (default, lattice, grid, cloud[:N], objects[:N],
// mix) rather than a file.
bool isEmbeddedSceneName(const std::string& name);

// An embedded scene by name (scene/procedural.h, scene/object_scenes.h), else a mesh file
// (scene/mesh_file.h; one with no faces is drawn as its vertices' points), else a point file (the
// loaders `lookout cull` uses). A name wins over a file of the
// same name. `mesh` (--mesh, "" for none) replaces the meshes of an object scene. Throws
// std::invalid_argument naming --scene or --mesh for a name that is neither, or a --mesh that
// does not fit the scene; the loaders' errors otherwise. A file's points and mesh are mapped into
// the world by `axes` (scene/file_axes.h), once, here; an embedded scene ignores it.
SceneSource loadScene(const std::string& name, const std::string& mesh,
                      const FileAxes& axes = worldAxes());

// Why a --scene that is not a scene name cannot be read, thrown, or nothing: a directory; a
// format lookout knows but does not read (LAZ, E57, ...: which, and what to do); "--scene: no such
// file: PATH" (std::invalid_argument); an extension that is neither a point nor a mesh format (the
// known ones listed; std::invalid_argument). A file without an extension passes (read by its
// magic, else as text).
void checkSceneFile(const std::string& name);
const char* pointFileExtensions();  // ".ply .las .pcd .xyz .csv .txt .f32"

// The view-space depths the colour ramp spans from this camera (the renderer's
// ViewSettings::depthNear/depthFar).
struct DepthRamp {
  float depthNear = 0, depthFar = 0;
};
DepthRamp depthRamp(const SceneSource& s, const Camera& camera);

}  // namespace lookout::scene

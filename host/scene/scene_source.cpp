#include "scene/scene_source.h"

#include "scene/point_cloud.h"
#include "scene/procedural.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

namespace lookout::scene {

namespace {

SceneSource fromObjectScene(ObjectScene&& o) {
  SceneSource s;
  s.scene = std::move(o.points);
  s.scene.name = o.name;
  s.hasObjects = true;
  s.meshes = std::move(o.meshes);
  s.objects = std::move(o.objects);
  return s;
}

std::invalid_argument noObjects(const std::string& name) {
  return std::invalid_argument("--mesh: scene '" + name + "' has no objects; use it with " +
                               objectSceneNames());
}

MeshNote noteOf(const std::string& path, const MeshFileData& data, size_t meshes) {
  MeshNote n;
  n.path = path;
  n.format = data.format;
  n.formatName = data.formatName;
  n.triangles = data.triangles();
  n.meshes = meshes;
  n.sphere = meshBoundingSphere(data);
  for (const MeshPart& p : data.parts) n.fileColors = n.fileColors || p.fileColors;
  return n;
}

SceneSource objectScene(ObjectScene&& objects, const std::string& mesh) {
  if (mesh.empty()) return fromObjectScene(std::move(objects));
  const MeshFileData data = readMeshFile(mesh);
  if (data.parts.empty())
    throw std::runtime_error(mesh + ": no faces (" + std::to_string(data.points.size()) +
                             " vertices only): --mesh needs a mesh with triangles");
  const MeshObjects m = addMeshParts(objects.meshes, data, mesh, true);
  useMesh(objects, m.meshIds.front());
  SceneSource s = fromObjectScene(std::move(objects));
  s.mesh = noteOf(mesh, data, 1);
  s.warnings = data.warnings;
  return s;
}

// A file of vertices only (OBJ 'v' lines, STL is never one): its points.
SceneSource meshVertices(const std::string& name, MeshFileData&& data, const FileAxes& axes) {
  SceneSource s;
  s.fromFile = true;
  s.scene.name = name;
  s.scene.points.reserve(data.points.size());
  glm::vec3 lo(INFINITY), hi(-INFINITY);
  for (const glm::vec3& p : data.points) {
    s.scene.points.emplace_back(p, 1.0f);
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  s.scene.boundsMin = lo;
  s.scene.boundsMax = hi;
  s.scene.fileColors = std::move(data.pointColors);
  s.fileFormat = data.formatName + ", vertices only (no faces): drawn as points";
  s.warnings = std::move(data.warnings);
  toWorld(axes, s.scene);
  s.axes = axes;
  return s;
}

// --scene FILE (a mesh format): each of the file's meshes drawn once where the file puts it.
SceneSource meshFile(const std::string& name, const std::string& mesh, const FileAxes& axes) {
  if (!mesh.empty())
    throw std::invalid_argument("--mesh: --scene " + name +
                                " is a mesh already; --mesh is for object scenes (" +
                                objectSceneNames() + ")");
  MeshFileData data = readMeshFile(name);
  if (data.parts.empty()) return meshVertices(name, std::move(data), axes);
  ObjectScene o = makeMeshFileScene(name, data);
  // Each of the file's meshes and its sphere's centre into the world, once (the note's sphere
  // too: the printed mesh line maps it back to the file's coordinates).
  for (size_t i = 0; i < o.objects.meshIds.size(); ++i) {
    const uint32_t id = o.objects.meshIds[i];
    if (id < kMeshCount) continue;
    meshToWorld(axes, o.meshes, id);
    glm::vec4& sphere = o.objects.spheres[i];
    sphere = glm::vec4(glm::vec3(toWorld(axes, glm::vec4(glm::vec3(sphere), 1.0f))), sphere.w);
  }
  updateBounds(o);
  SceneSource s = fromObjectScene(std::move(o));
  s.fromFile = true;
  s.mesh = noteOf(name, data, s.objects.spheres.size());
  s.mesh->sphere = glm::vec4(glm::vec3(toWorld(axes, glm::vec4(glm::vec3(s.mesh->sphere), 1.0f))),
                             s.mesh->sphere.w);
  s.fileFormat = data.formatName;
  s.warnings = std::move(data.warnings);
  s.axes = axes;
  return s;
}

SceneSource pointFile(const std::string& name, const FileAxes& axes) {
  LoadedPoints loaded = loadPointScene(name);
  toWorld(axes, loaded.scene);
  SceneSource s;
  s.axes = axes;
  s.fromFile = true;
  s.scene = std::move(loaded.scene);
  s.fileFormat = loaded.info.description;
  s.warnings = std::move(loaded.warnings);
  return s;
}

std::string lowerExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext)
    if (c >= 'A' && c <= 'Z') c = char(c - 'A' + 'a');
  return ext;
}

// Formats a user may hold that lookout does not read, and what to do instead.
struct Unsupported {
  const char* extension;
  const char* what;
};
constexpr Unsupported kUnsupported[] = {
    {".laz",
     "LAZ is compressed LAS, which lookout cannot read; decompress it to .las first (e.g. "
     "pdal translate in.laz out.las)"},
    {".e57",
     "E57 (ASTM scans), which lookout cannot read; convert it to .las or .ply first (e.g. "
     "pdal translate in.e57 out.las, or CloudCompare)"},
    {".rcp",
     "an Autodesk ReCap project, which lookout cannot read; export the scan as E57 or LAS "
     "from ReCap, then to .las"},
    {".rcs",
     "an Autodesk ReCap scan, which lookout cannot read; export it as E57 or LAS from "
     "ReCap, then to .las"},
    {".ptx",
     "Leica PTX, which lookout cannot read; convert it to .las or .ply first (e.g. "
     "CloudCompare)"},
    {".blend", "a Blender scene, which lookout cannot read; export it from Blender as glTF (.glb)"},
    {".usd", "USD, which lookout cannot read; export it as glTF (.glb)"},
    {".usdz", "USDZ, which lookout cannot read; export it as glTF (.glb)"},
    {".skp", "a SketchUp model, which lookout cannot read; export it as .obj or .dae"},
    {".gz", "gzip-compressed; decompress it first (gunzip)"},
    {".zip", "a zip archive; unpack it first"},
};

}  // namespace

bool isEmbeddedSceneName(const std::string& name) {
  for (const char* n : {"default", "lattice", "grid", "cloud", "objects", "mix"})
    if (name == n || name.rfind(std::string(n) + ":", 0) == 0) return true;
  return false;
}

const char* pointFileExtensions() {
  return ".ply .las .pcd .xyz .csv .txt .f32";
}

void checkSceneFile(const std::string& name) {
  std::error_code ec;
  if (std::filesystem::is_directory(name, ec))
    throw std::runtime_error("--scene: '" + name + "' is a directory, not a scene or a file");
  const std::string ext = lowerExtension(name);
  for (const Unsupported& u : kUnsupported)
    if (ext == u.extension) throw std::runtime_error(name + ": " + u.what);
  if (!std::filesystem::exists(name, ec))
    throw std::invalid_argument("--scene: no such file: " + name + " (nor a scene name: " +
                                sceneNames() + ", " + objectSceneNames() + ")");
  if (ext.empty()) return;  // read by its magic ("ply", "LASF"), else as text
  const std::string known =
      std::string(" ") + pointFileExtensions() + " " + meshFileExtensions() + " ";
  if (known.find(" " + ext + " ") == std::string::npos)
    throw std::invalid_argument(name + ": '" + ext + "' is not a format lookout reads; it reads " +
                                "points (" + pointFileExtensions() + ") and meshes (" +
                                meshFileExtensions() + ")");
}

SceneSource loadScene(const std::string& name, const std::string& mesh, const FileAxes& axes) {
  if (std::optional<PointScene> named = makeNamedScene(name)) {
    if (!mesh.empty()) throw noObjects(name);
    SceneSource s;
    s.scene = std::move(*named);
    return s;
  }
  if (std::optional<ObjectScene> objects = makeNamedObjectScene(name))
    return objectScene(std::move(*objects), mesh);
  checkSceneFile(name);
  if (isMeshFile(name)) return meshFile(name, mesh, axes);
  if (!mesh.empty()) throw noObjects(name);
  return pointFile(name, axes);
}

// The default scene surrounds the camera and most of what is visible lies well inside the
// farthest corner of its bounds; a file is usually an object seen from outside, so its ramp runs
// from the nearest to the farthest corner of its bounds along Out.
DepthRamp depthRamp(const SceneSource& s, const Camera& camera) {
  const glm::vec3 eye(camera.eye), lo = s.scene.boundsMin, hi = s.scene.boundsMax;
  if (!s.fromFile)
    return {0.0f, 0.6f * glm::length(glm::max(glm::abs(lo - eye), glm::abs(hi - eye)))};
  const glm::vec3 o(out(camera.R));
  float zMin = INFINITY, zMax = -INFINITY;
  for (int i = 0; i < 8; ++i) {
    const glm::vec3 corner(i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z);
    const float z = glm::dot(corner - eye, o);
    zMin = std::min(zMin, z);
    zMax = std::max(zMax, z);
  }
  const float depthNear = std::max(zMin, 0.0f);
  return {depthNear, std::max(zMax, depthNear + 1e-3f)};  // never a zero-width ramp
}

}  // namespace lookout::scene

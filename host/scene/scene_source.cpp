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

SceneSource objectScene(ObjectScene&& objects, const std::string& mesh) {
  if (mesh.empty()) return fromObjectScene(std::move(objects));
  const ObjMesh m = addObjMesh(objects.meshes, mesh);
  useMesh(objects, m.meshId);
  SceneSource s = fromObjectScene(std::move(objects));
  s.objMesh = m;
  s.objPath = mesh;
  return s;
}

// --scene FILE.obj: the mesh drawn once where the file puts it.
SceneSource meshFile(const std::string& name, const std::string& mesh, const FileAxes& axes) {
  if (!mesh.empty())
    throw std::invalid_argument("--mesh: --scene " + name +
                                " is a mesh already; --mesh is for object scenes (" +
                                objectSceneNames() + ")");
  ObjectScene o = makeMeshFileScene(name);
  const uint32_t id = o.objects.meshIds.front();
  meshToWorld(axes, o.meshes, id);
  glm::vec4& sphere = o.objects.spheres[0];
  sphere = glm::vec4(glm::vec3(toWorld(axes, glm::vec4(glm::vec3(sphere), 1.0f))), sphere.w);
  updateBounds(o);
  const size_t triangles = o.meshes.meshes[id].indexCount / 3;
  SceneSource s = fromObjectScene(std::move(o));
  s.fromFile = true;
  s.objMesh = ObjMesh{id, triangles, glm::vec3(s.objects.spheres[0]), s.objects.spheres[0].w};
  s.objPath = name;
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

}  // namespace

bool isEmbeddedSceneName(const std::string& name) {
  for (const char* n : {"default", "lattice", "grid", "cloud", "objects", "mix"})
    if (name == n || name.rfind(std::string(n) + ":", 0) == 0) return true;
  return false;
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
  std::error_code ec;
  if (std::filesystem::is_directory(name, ec))
    throw std::runtime_error("--scene: '" + name + "' is a directory, not a scene or a file");
  if (!std::filesystem::exists(name, ec))
    throw std::invalid_argument(
        "--scene: '" + name + "' is neither a scene name (" + sceneNames() + ", " +
        objectSceneNames() + ") nor a point file (.ply .las .xyz .csv .txt .f32) or mesh (.obj)");
  if (isObjFile(name)) return meshFile(name, mesh, axes);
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

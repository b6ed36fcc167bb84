#include "scene/object_scenes.h"

#include "scene/mesh_file.h"
#include "scene/procedural.h"

#include <charconv>
#include <cmath>
#include <stdexcept>

namespace lookout::scene {

namespace {

constexpr size_t kDefaultObjects = 10000;
constexpr size_t kMaxObjects = size_t(1) << 24;

ObjectScene objectField(size_t count) {
  ObjectScene s;
  s.name = "objects";
  s.meshes = makeMeshLibrary();
  ObjectFieldOptions o;
  o.count = count;
  o.seed = 11;
  s.objects = makeObjectField(o);
  return s;
}

// The default: the lattice of point spheres around the article's camera (default_scene.h) with
// flat-shaded meshes at the lattice's empty corners, so one image shows points and meshes, near
// and far, and the half behind the camera culled. Corners near the eye, and near the article's
// line of sight (pitched up 45 degrees), stay empty, so the marker still sits alone at the image
// centre.
ObjectScene defaultMixed() {
  ObjectScene s;
  s.name = "default";
  s.meshes = makeMeshLibrary();
  s.points = makeLatticeScene();
  const glm::vec3 eye(-1.0f, 0.0f, 1.0f);
  const glm::vec3 lineOfSight = glm::normalize(glm::vec3(-0.5f, std::sqrt(0.5f), 0.5f));
  uint32_t i = 0;
  for (int x = -5; x <= 5; ++x)
    for (int y = -5; y <= 5; ++y)
      for (int z = -5; z <= 5; ++z) {
        // Every third corner, in a pattern that does not line up with the axes.
        if ((x * 7 + y * 3 + z * 5 + 50) % 3 != 0) continue;
        const glm::vec3 c = 4.0f * glm::vec3(x, y, z);
        const glm::vec3 v = c - eye;
        const float along = glm::dot(v, lineOfSight);
        if (glm::length(v) < 3.0f || (along > 0.0f && glm::length(v - along * lineOfSight) < 3.0f))
          continue;
        s.objects.spheres.emplace_back(c, 0.45f + 0.1f * float(i % 3));
        s.objects.meshIds.push_back(i % kMeshCount);
        ++i;
      }
  return s;
}

ObjectScene mixed() {
  ObjectScene s;
  s.name = "mix";
  s.meshes = makeMeshLibrary();
  const GroundGridOptions grid;
  s.points = makeGroundGrid(grid);
  // Objects over the grid: x, z in -+ 24, y from resting on the grid (the lowest third) up to
  // y = 12, so from the article's camera (looking up) they float ahead and from a level camera
  // they stand on the floor in front of the points behind them.
  ObjectFieldOptions o;
  o.count = 1500;
  o.seed = 5;
  o.extent = 24.0f;
  o.minRadius = 0.2f;
  o.maxRadius = 0.7f;
  s.objects = makeObjectField(o);
  const float top = 12.0f;
  for (glm::vec4& c : s.objects.spheres) {
    const float u = (c.y + o.extent) / (2.0f * o.extent);  // 0..1
    const float floor = grid.height + c.w;
    c.y = u < 1.0f / 3.0f ? floor : floor + (u - 1.0f / 3.0f) * 1.5f * (top - floor);
  }
  // And a cloud of points ahead, above the grid, that the meshes pass in front of and behind.
  PointCloudOptions cloud;
  cloud.count = 200000;
  cloud.radius = 6.0f;
  PointScene ball = makePointCloud(cloud);
  const glm::vec3 offset(0.0f, 6.0f, 12.0f);
  for (glm::vec4& p : ball.points) p += glm::vec4(offset, 0.0f);
  s.points.points.insert(s.points.points.end(), ball.points.begin(), ball.points.end());
  s.points.boundsMin = glm::min(s.points.boundsMin, ball.boundsMin + offset);
  s.points.boundsMax = glm::max(s.points.boundsMax, ball.boundsMax + offset);
  return s;
}

}  // namespace

std::optional<ObjectScene> makeNamedObjectScene(const std::string& name) {
  std::optional<ObjectScene> s;
  if (name == "default") s = defaultMixed();
  if (name == "objects") s = objectField(kDefaultObjects);
  if (name == "mix") s = mixed();
  if (name.rfind("objects:", 0) == 0) {
    const std::string n = name.substr(8);
    size_t count = 0;
    const auto [end, ec] = std::from_chars(n.data(), n.data() + n.size(), count);
    if (ec != std::errc() || end != n.data() + n.size() || count == 0 || count > kMaxObjects)
      throw std::invalid_argument("--scene: objects:N needs N in 1.." +
                                  std::to_string(kMaxObjects) + ", got '" + n + "'");
    s = objectField(count);
    s->name = name;
  }
  if (s) updateBounds(*s);
  return s;
}

const char* objectSceneNames() {
  return "default, objects, objects:N, mix";
}

ObjectScene makeMeshFileScene(const std::string& path, const MeshFileData& data) {
  ObjectScene s;
  s.name = path;
  s.meshes = makeMeshLibrary();
  MeshObjects objects = addMeshParts(s.meshes, data, path, false);
  s.objects.spheres = std::move(objects.spheres);
  s.objects.meshIds = std::move(objects.meshIds);
  updateBounds(s);
  return s;
}

void useMesh(ObjectScene& scene, uint32_t meshId) {
  for (uint32_t& id : scene.objects.meshIds) id = meshId;
}

void updateBounds(ObjectScene& scene) {
  bool any = !scene.points.points.empty();
  glm::vec3 lo = scene.points.boundsMin, hi = scene.points.boundsMax;
  for (const glm::vec4& s : scene.objects.spheres) {
    const glm::vec3 c(s), r(s.w);
    if (!(std::isfinite(s.x) && std::isfinite(s.y) && std::isfinite(s.z) && std::isfinite(s.w)))
      continue;
    lo = any ? glm::min(lo, c - r) : c - r;
    hi = any ? glm::max(hi, c + r) : c + r;
    any = true;
  }
  scene.points.boundsMin = lo;
  scene.points.boundsMax = hi;
}

}  // namespace lookout::scene

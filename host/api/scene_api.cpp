// lookout::Scene: points from the caller's memory converted once to the GPU's layout (vec4, w = 1),
// or a file through the command line's loader (scene/scene_source.h), its axes and colours as the
// command line's defaults give them.
#include "api/scene_impl.h"

#include "api/guard.h"

#include <cmath>
#include <cstdio>
#include <string>

namespace lookout::v1 {

namespace {

std::string pointText(size_t i, double x, double y, double z) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "points: point %zu is not finite (%g, %g, %g)", i, x, y, z);
  return buf;
}

template <class T>
Scene::Impl pointsScene(std::span<const T> xyz, std::span<const uint8_t> colors, int channels) {
  if (xyz.empty()) api::usage("points: no points (an empty array)");
  if (xyz.size() % 3 != 0)
    api::usage("points: expected 3 coordinates per point, got " + std::to_string(xyz.size()) +
               " numbers");
  const size_t n = xyz.size() / 3;
  if (n > UINT32_MAX) api::usage("points: more than 2^32 points: " + std::to_string(n));
  if (!colors.empty() && channels != 3 && channels != 4)
    api::usage("colors: expected 3 (RGB) or 4 (RGBA) channels, got " + std::to_string(channels));
  if (!colors.empty() && colors.size() != n * size_t(channels))
    api::usage("colors: expected " + std::to_string(channels) + " bytes for each of the " +
               std::to_string(n) + " points, got " + std::to_string(colors.size()));
  Scene::Impl impl;
  impl.format = "memory";
  scene::SceneSource& s = impl.source;
  s.fromFile = true;  // the user's data: its depth ramp spans its bounds along Out, as a file's
  s.scene.name = "memory";
  s.scene.points.resize(n);
  glm::vec3 lo(INFINITY), hi(-INFINITY);
  for (size_t i = 0; i < n; ++i) {
    const T x = xyz[3 * i], y = xyz[3 * i + 1], z = xyz[3 * i + 2];
    if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
      api::usage(pointText(i, double(x), double(y), double(z)));
    const glm::vec4 p(float(x), float(y), float(z), 1.0f);
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      api::usage(pointText(i, double(x), double(y), double(z)) + ": beyond float's range");
    s.scene.points[i] = p;
    lo = glm::min(lo, glm::vec3(p));
    hi = glm::max(hi, glm::vec3(p));
  }
  s.scene.boundsMin = lo;
  s.scene.boundsMax = hi;
  if (!colors.empty()) {
    s.scene.fileColors.resize(n);
    for (size_t i = 0; i < n; ++i) {
      const uint8_t* c = colors.data() + i * size_t(channels);
      const uint32_t a = channels == 4 ? c[3] : 255u;
      s.scene.fileColors[i] = uint32_t(c[0]) | uint32_t(c[1]) << 8 | uint32_t(c[2]) << 16 | a << 24;
    }
    s.scene.colors = s.scene.fileColors;
  }
  return impl;
}

}  // namespace

Scene::Scene(std::shared_ptr<const Impl> impl) : impl_(std::move(impl)) {}

Scene Scene::fromPoints(std::span<const float> xyz, std::span<const uint8_t> colors, int channels) {
  return Scene(std::make_shared<const Impl>(
      api::guarded([&] { return pointsScene(xyz, colors, channels); })));
}

Scene Scene::fromPoints(std::span<const double> xyz, std::span<const uint8_t> colors,
                        int channels) {
  return Scene(std::make_shared<const Impl>(
      api::guarded([&] { return pointsScene(xyz, colors, channels); })));
}

Scene Scene::read(const std::string& path) {
  return Scene(std::make_shared<const Impl>(api::guarded([&] {
    scene::checkSceneFile(path);
    Impl impl;
    // A file named like an embedded scene ("default", "lattice") is still the file.
    const std::string name = scene::isEmbeddedSceneName(path) ? "./" + path : path;
    scene::SceneSource& s = impl.source;
    s = scene::loadScene(name, "", scene::defaultAxes(path));
    const glm::dvec3 worldUp(0, 1, 0);  // unused by the default colour mode
    if (!s.scene.points.empty()) scene::applyColorMode(s.scene, scene::ColorMode{}, worldUp);
    if (s.mesh)
      scene::applyMeshColorMode(s.meshes, s.objects, scene::kMeshCount, s.mesh->fileColors,
                                scene::ColorMode{}, worldUp, s.mesh->path);
    impl.format = s.mesh ? s.mesh->formatName : s.fileFormat;
    return impl;
  })));
}

size_t Scene::pointCount() const {
  return impl_->source.scene.points.size();
}

size_t Scene::objectCount() const {
  return impl_->source.objects.spheres.size();
}

std::vector<float> Scene::positions() const {
  const auto& points = impl_->source.scene.points;
  std::vector<float> xyz(3 * points.size());
  for (size_t i = 0; i < points.size(); ++i)
    for (int k = 0; k < 3; ++k) xyz[3 * i + k] = points[i][k];
  return xyz;
}

Vec3 Scene::origin() const {
  const glm::dvec3 o = impl_->source.scene.origin;
  return {o.x, o.y, o.z};
}

std::vector<uint8_t> Scene::colors() const {
  const auto& colors = impl_->source.scene.colors;
  std::vector<uint8_t> rgba(4 * colors.size());
  for (size_t i = 0; i < colors.size(); ++i)
    for (int k = 0; k < 4; ++k) rgba[4 * i + k] = uint8_t(colors[i] >> (8 * k));
  return rgba;
}

std::vector<float> Scene::intensity() const {
  return impl_->source.scene.intensity;
}

std::vector<uint8_t> Scene::classification() const {
  return impl_->source.scene.classification;
}

std::string Scene::format() const {
  return impl_->format;
}

}  // namespace lookout::v1

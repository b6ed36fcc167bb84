// lookout::Scene: points from the caller's memory, checked here and converted by each upload
// straight into the GPU's layout (vec4, w = 1); or a file through the command line's loader
// (scene/scene_source.h), its axes and colours as the command line's defaults give them.
#include "api/scene_impl.h"

#include "api/guard.h"

#include <cmath>
#include <cstdio>
#include <string>
#include <type_traits>
#include <vector>

namespace lookout::v1 {

namespace {

std::string pointText(size_t i, double x, double y, double z) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "points: point %zu is not finite (%g, %g, %g)", i, x, y, z);
  return buf;
}

template <class T>
void fillFrom(const T* xyz, uint64_t first, std::span<glm::vec4> out) {
  const T* p = xyz + 3 * first;
  for (glm::vec4& v : out) {
    v = glm::vec4(float(p[0]), float(p[1]), float(p[2]), 1.0f);
    p += 3;
  }
}

void checkCount(const char* what, size_t got, size_t n, size_t per = 1) {
  if (got != 0 && got != n * per)
    api::usage(std::string(what) + ": expected " + std::to_string(per) + " for each of the " +
               std::to_string(n) + " points, got " + std::to_string(got));
}

// The one pass over the caller's points before any upload: each one finite in float (so the
// GPU's copy is what was checked), and their bounds (the depth ramp's).
template <class T>
void checkPoints(std::span<const T> xyz, scene::PointScene& s) {
  glm::vec3 lo(INFINITY), hi(-INFINITY);
  const size_t n = xyz.size() / 3;
  for (size_t i = 0; i < n; ++i) {
    const T x = xyz[3 * i], y = xyz[3 * i + 1], z = xyz[3 * i + 2];
    const glm::vec3 p{float(x), float(y), float(z)};
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) [[unlikely]] {
      if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
        api::usage(pointText(i, double(x), double(y), double(z)));
      api::usage(pointText(i, double(x), double(y), double(z)) + ": beyond float's range");
    }
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  s.boundsMin = lo;
  s.boundsMax = hi;
}

template <class T>
Scene::Impl pointsScene(std::span<const T> xyz, const PointAttributes& a,
                        std::shared_ptr<const void> keepAlive) {
  if (xyz.empty()) api::usage("points: no points (an empty array)");
  if (xyz.size() % 3 != 0)
    api::usage("points: expected 3 coordinates per point, got " + std::to_string(xyz.size()) +
               " numbers");
  const size_t n = xyz.size() / 3;
  if (n > UINT32_MAX) api::usage("points: more than 2^32 points: " + std::to_string(n));
  if (!a.colors.empty() && a.channels != 3 && a.channels != 4)
    api::usage("colors: expected 3 (RGB) or 4 (RGBA) channels, got " + std::to_string(a.channels));
  if (!a.colors.empty() && a.colors.size() != n * size_t(a.channels))
    api::usage("colors: expected " + std::to_string(a.channels) + " bytes for each of the " +
               std::to_string(n) + " points, got " + std::to_string(a.colors.size()));
  checkCount("intensity", a.intensity.size(), n);
  checkCount("classification", a.classification.size(), n);
  Scene::Impl impl;
  impl.format = "memory";
  scene::SceneSource& s = impl.source;
  s.fromFile = true;  // the user's data: its depth ramp spans its bounds along Out, as a file's
  s.scene.name = "memory";
  checkPoints(xyz, s.scene);
  MemoryPoints& m = impl.memory.emplace();
  if constexpr (std::is_same_v<T, float>)
    m.f32 = xyz.data();
  else
    m.f64 = xyz.data();
  m.count = n;
  m.colors = a.colors;
  m.channels = a.channels;
  m.intensity = a.intensity;
  m.classification = a.classification;
  m.keepAlive = std::move(keepAlive);
  const auto missing = [](const char* mode, const char* what) {
    api::usage(std::string("colorBy ") + mode + ": the points have no " + what);
  };
  switch (a.colorBy) {
    case ColorBy::Auto:
      m.colorsDrawn = !a.colors.empty();
      break;
    case ColorBy::Colors:
      if (a.colors.empty()) missing("Colors", "colours");
      m.colorsDrawn = true;
      break;
    case ColorBy::Depth:
      break;
    case ColorBy::Intensity:  // the command line's --color intensity (scene/color_mode.h)
      if (a.intensity.empty()) missing("Intensity", "intensity");
      s.scene.colors = scene::intensityColors(a.intensity);
      break;
    case ColorBy::Class:
      if (a.classification.empty()) missing("Class", "classification");
      s.scene.colors.resize(n);
      for (size_t i = 0; i < n; ++i) s.scene.colors[i] = scene::classColor(a.classification[i]);
      break;
  }
  return impl;
}

// fromPoints' copy: the caller's arrays as they are, owned by the Scene.
template <class T>
struct OwnedArrays {
  std::vector<T> xyz;
  std::vector<uint8_t> colors, classification;
  std::vector<float> intensity;
};

template <class T>
Scene::Impl copiedScene(std::span<const T> xyz, const PointAttributes& a) {
  auto owned = std::make_shared<OwnedArrays<T>>();
  owned->xyz.assign(xyz.begin(), xyz.end());
  owned->colors.assign(a.colors.begin(), a.colors.end());
  owned->intensity.assign(a.intensity.begin(), a.intensity.end());
  owned->classification.assign(a.classification.begin(), a.classification.end());
  PointAttributes mine = a;
  mine.colors = owned->colors;
  mine.intensity = owned->intensity;
  mine.classification = owned->classification;
  return pointsScene(std::span<const T>(owned->xyz), mine, owned);
}

}  // namespace

void MemoryPoints::fillPoints(uint64_t first, std::span<glm::vec4> out) const {
  if (f32)
    fillFrom(f32, first, out);
  else
    fillFrom(f64, first, out);
}

void MemoryPoints::fillColors(uint64_t first, std::span<uint32_t> out) const {
  const uint8_t* c = colors.data() + first * size_t(channels);
  for (uint32_t& v : out) {
    const uint32_t a = channels == 4 ? c[3] : 255u;
    v = uint32_t(c[0]) | uint32_t(c[1]) << 8 | uint32_t(c[2]) << 16 | a << 24;
    c += channels;
  }
}

Scene::Scene(std::shared_ptr<const Impl> impl) : impl_(std::move(impl)) {}

Scene Scene::fromPoints(std::span<const float> xyz, const PointAttributes& attributes) {
  return Scene(
      std::make_shared<const Impl>(api::guarded([&] { return copiedScene(xyz, attributes); })));
}

Scene Scene::fromPoints(std::span<const double> xyz, const PointAttributes& attributes) {
  return Scene(
      std::make_shared<const Impl>(api::guarded([&] { return copiedScene(xyz, attributes); })));
}

Scene Scene::viewPoints(std::span<const float> xyz, const PointAttributes& attributes,
                        std::shared_ptr<const void> keepAlive) {
  return Scene(std::make_shared<const Impl>(
      api::guarded([&] { return pointsScene(xyz, attributes, std::move(keepAlive)); })));
}

Scene Scene::viewPoints(std::span<const double> xyz, const PointAttributes& attributes,
                        std::shared_ptr<const void> keepAlive) {
  return Scene(std::make_shared<const Impl>(
      api::guarded([&] { return pointsScene(xyz, attributes, std::move(keepAlive)); })));
}

Scene Scene::read(const std::string& path, const ReadOptions& options) {
  return Scene(std::make_shared<const Impl>(api::guarded([&] {
    scene::checkSceneFile(path);
    scene::FileAxes axes = scene::defaultAxes(path);  // as app/cli/axes_options.cpp resolves them
    if (!options.up.empty()) scene::parseUp(options.up, axes);
    if (!options.handedness.empty()) scene::parseHandedness(options.handedness, axes);
    Impl impl;
    // A file named like an embedded scene ("default", "lattice") is still the file.
    const std::string name = scene::isEmbeddedSceneName(path) ? "./" + path : path;
    scene::SceneSource& s = impl.source;
    s = scene::loadScene(name, "", axes);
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
  return impl_->pointCount();
}

size_t Scene::objectCount() const {
  return impl_->source.objects.spheres.size();
}

std::vector<float> Scene::positions() const {
  if (const auto& m = impl_->memory) {
    std::vector<float> xyz(3 * m->count);
    if (m->f32) std::copy_n(m->f32, xyz.size(), xyz.begin());
    if (m->f64)
      for (size_t i = 0; i < xyz.size(); ++i) xyz[i] = float(m->f64[i]);
    return xyz;
  }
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
  std::vector<uint32_t> drawn;
  const auto& m = impl_->memory;
  if (m && m->colorsDrawn) {
    drawn.resize(m->count);
    m->fillColors(0, drawn);
  }
  const auto& colors = m && m->colorsDrawn ? drawn : impl_->source.scene.colors;
  std::vector<uint8_t> rgba(4 * colors.size());
  for (size_t i = 0; i < colors.size(); ++i)
    for (int k = 0; k < 4; ++k) rgba[4 * i + k] = uint8_t(colors[i] >> (8 * k));
  return rgba;
}

std::vector<float> Scene::intensity() const {
  if (const auto& m = impl_->memory) return {m->intensity.begin(), m->intensity.end()};
  return impl_->source.scene.intensity;
}

std::vector<uint8_t> Scene::classification() const {
  if (const auto& m = impl_->memory) return {m->classification.begin(), m->classification.end()};
  return impl_->source.scene.classification;
}

std::string Scene::format() const {
  return impl_->format;
}

}  // namespace lookout::v1

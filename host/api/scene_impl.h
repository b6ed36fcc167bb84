// What a lookout::Scene holds: the scene as the command line loads it (scene/scene_source.h),
// its colours applied, immutable once made; for points from memory, a view of the caller's
// arrays instead of the points themselves (Scene::viewPoints).
#pragma once

#include "api/internal.h"
#include "lookout/scene.h"

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>

namespace lookout::v1 {

// The caller's arrays, where they are: read by the checks, by each upload and by the accessors.
struct MemoryPoints {
  const float* f32 = nullptr;  // one of f32, f64: 3 per point
  const double* f64 = nullptr;
  size_t count = 0;
  std::span<const uint8_t> colors;  // drawn as they are when colorsDrawn
  int channels = 3;
  bool colorsDrawn = false;
  std::span<const float> intensity;
  std::span<const uint8_t> classification;
  std::shared_ptr<const void> keepAlive;

  // Points first .. first + out.size() as the GPU reads them (w = 1); colours as RGBA8.
  void fillPoints(uint64_t first, std::span<glm::vec4> out) const;
  void fillColors(uint64_t first, std::span<uint32_t> out) const;
};

struct Scene::Impl {
  scene::SceneSource source;  // for memory: no points; bounds, name, and Intensity/Class colours
  std::string format;
  std::optional<MemoryPoints> memory;
  size_t pointCount() const { return memory ? memory->count : source.scene.points.size(); }
};

}  // namespace lookout::v1

// The cull's settings and statistics as the API gives them, and the CPU reference (host/cpu).
#include "api/convert.h"
#include "api/guard.h"
#include "api/scene_impl.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace lookout::api {

InCullSettings cullSettings(const v1::Camera& camera, const v1::CullOptions& o) {
  if (!std::isfinite(o.tolerance))
    usage("tolerance: expected a finite number, got " + std::to_string(o.tolerance));
  InCullSettings s;
  s.tolerance = o.tolerance;
  if (o.mode == v1::CullMode::Frustum) {
    if (!(o.farPlane > o.tolerance) || !std::isfinite(o.farPlane))
      usage("farPlane: expected a finite number beyond the tolerance, got " +
            std::to_string(o.farPlane));
    if (!(o.aspect > 0) || !std::isfinite(o.aspect))
      usage("aspect: expected a finite number > 0, got " + std::to_string(o.aspect));
    if (!(camera.fovY > 0 && camera.fovY < std::acos(-1.0)) && !(camera.orthoWidth > 0))
      usage("fovY: expected radians in (0, pi), got " + std::to_string(camera.fovY));
    s.mode = InCullMode::Frustum;
    s.far = o.farPlane;
    s.fovY = camera.fovY;
    s.aspect = o.aspect;
    s.orthoWidth = camera.orthoWidth;
  }
  return s;
}

v1::CullStats publicStats(const InCullStats& s) {
  return {s.pointsIn, s.kept, s.culled, s.nonFinite, s.behind, s.beyondFar, s.outsideSides};
}

}  // namespace lookout::api

namespace lookout::v1::cpu {

namespace {

// Points from memory are culled a slice at a time, converted as an upload converts them, so the
// reference needs no copy of the whole scene either.
api::incpu::CullResult cpuCull(const Scene::Impl& scene, const gpu::CullParams& params) {
  if (!scene.memory) return api::incpu::cullPoints(scene.source.scene.points, params);
  const MemoryPoints& m = *scene.memory;
  constexpr size_t kSlice = size_t(1) << 16;
  std::vector<glm::vec4> slice;
  api::incpu::CullResult all;
  for (size_t first = 0; first < m.count; first += kSlice) {
    slice.resize(std::min(kSlice, m.count - first));
    m.fillPoints(first, slice);
    api::incpu::CullResult r = api::incpu::cullPoints(slice, params, uint32_t(first));
    all.keptIndices.insert(all.keptIndices.end(), r.keptIndices.begin(), r.keptIndices.end());
    all.survivors.insert(all.survivors.end(), r.survivors.begin(), r.survivors.end());
    all.stats += r.stats;
  }
  return all;
}

}  // namespace

CullResult cull(const Scene& scene, const Camera& camera, const CullOptions& options) {
  return api::guarded([&] {
    const gpu::CullParams params =
        gpu::makeCullParams(api::internalCamera(camera), api::cullSettings(camera, options));
    const api::incpu::CullResult r = cpuCull(*scene.impl(), params);
    CullResult out;
    out.indices = r.keptIndices;
    out.positions.resize(3 * r.survivors.size());
    for (size_t i = 0; i < r.survivors.size(); ++i)
      for (int k = 0; k < 3; ++k) out.positions[3 * i + k] = r.survivors[i][k];
    out.stats = api::publicStats(r.stats);
    return out;
  });
}

}  // namespace lookout::v1::cpu

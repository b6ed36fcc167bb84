// The public types (include/lookout/) to the internal ones and back, in one place.
#pragma once

#include "api/internal.h"
#include "lookout/camera.h"
#include "lookout/cull.h"

namespace lookout::api {

inline glm::dvec3 vec(const v1::Vec3& v) {
  return {v.x, v.y, v.z};
}
inline v1::Vec3 vec(const glm::dvec3& v) {
  return {v.x, v.y, v.z};
}

InCamera internalCamera(const v1::Camera& c);
// The public camera of an internal one, with `lens`'s fovY and orthoWidth.
v1::Camera publicCamera(const InCamera& c, const v1::Camera& lens);

// The settings both culls (GPU and CPU) take. Throws Error (Usage) for a non-finite tolerance
// or far plane, an aspect that is not > 0.
InCullSettings cullSettings(const v1::Camera& camera, const v1::CullOptions& options);
v1::CullStats publicStats(const InCullStats& s);

}  // namespace lookout::api

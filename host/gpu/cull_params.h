// The camera's cull for a frame as the GPU reads it (float): CullParams for the points
// (cull_points.comp), ObjectCameraParams for the objects (cull_objects.comp). Both are made from
// one CullSettings, so the points and the objects of a frame share mode, planes and tolerance.
#pragma once

#include "cull/cull_settings.h"
#include "math/camera.h"
#include "shared.h"

namespace lookout::gpu {

// Points. Behind mode: the article's test with tolerance t. Frustum mode: also nearer than
// `far` and inside the side planes (frustumSidePlanes, not normalised).
CullParams makeCullParams(const Camera& camera, const CullSettings& settings);
inline CullParams makeCullParams(const Camera& camera, float tolerance) {
  return makeCullParams(camera, CullSettings{CullMode::Behind, tolerance});
}

// Objects: keep iff (c - eye).Out > t - r; in frustum mode also culled when the whole sphere is
// beyond `far` or outside one side plane (unit normals, so the radius compares with a distance).
struct ObjectCameraParams {
  glm::mat4 Tr{1.0f};    // world -> view (the article's transform matrix, R * T)
  glm::vec4 eye{0.0f};   // xyz: the camera position; w: frustum mode's far distance
  glm::vec4 Out{0.0f};   // xyz: Out (row 3 of R); w: the tolerance t
  glm::vec4 sides[4]{};  // frustum mode: unit inward side-plane normals
  uint32_t cullMode = kCullModeBehind;
};
ObjectCameraParams makeObjectCameraParams(const Camera& camera, const CullSettings& settings);
inline ObjectCameraParams makeObjectCameraParams(const Camera& camera, float tolerance = 0.0f) {
  return makeObjectCameraParams(camera, CullSettings{CullMode::Behind, tolerance});
}
// The block cull_objects.comp reads, for the CPU reference (cpu::cullObjects) to read the same.
ObjectCullParams objectCullParams(const ObjectCameraParams& params);

}  // namespace lookout::gpu

#include "gpu/cull_params.h"

namespace lookout::gpu {

CullParams makeCullParams(const Camera& camera, const CullSettings& settings) {
  CullParams p{};
  p.Tr = glm::mat4(transformOf(camera));
  p.eye = glm::vec4(glm::vec3(camera.eye), 1.0f);
  p.Out = glm::vec4(glm::vec3(out(camera.R)), settings.tolerance);
  p.cullMode = kCullModeBehind;
  if (settings.mode == CullMode::Frustum) {
    p.cullMode = kCullModeFrustum;
    p.farPlane = glm::vec4(settings.far, 0, 0, 0);
    const auto n = frustumSides(camera, settings, false);
    for (int k = 0; k < 4; ++k) p.sides[k] = glm::vec4(n[k]);
  }
  return p;
}

ObjectCameraParams makeObjectCameraParams(const Camera& camera, const CullSettings& settings) {
  ObjectCameraParams p;
  p.Tr = glm::mat4(transformOf(camera));
  p.eye = glm::vec4(glm::vec3(camera.eye), 1.0f);
  p.Out = glm::vec4(glm::vec3(out(camera.R)), settings.tolerance);
  if (settings.mode == CullMode::Frustum) {
    p.cullMode = kCullModeFrustum;
    p.eye.w = settings.far;
    const auto n = frustumSides(camera, settings, true);
    for (int k = 0; k < 4; ++k) p.sides[k] = glm::vec4(n[k]);
  }
  return p;
}

ObjectCullParams objectCullParams(const ObjectCameraParams& params) {
  ObjectCullParams p{};
  p.eye = params.eye;
  p.Out = params.Out;
  for (int k = 0; k < 4; ++k) p.sides[k] = params.sides[k];
  p.cullMode = params.cullMode;
  return p;
}

}  // namespace lookout::gpu

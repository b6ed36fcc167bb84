// How the camera's image is made: its size, the perspective projection (docs/conventions.md),
// the depth colour ramp, the point size and the background.
#pragma once

#include "math/angles.h"
#include "shared.h"

#include <cstdint>

namespace lookout::gpu {

struct ViewSettings {
  uint32_t width = 1280, height = 720;
  double fovYRadians = kPi / 3;  // 60 degrees
  double orthoWidth = 0.0;       // > 0: orthographic, this many world units wide (fov unused)
  float nearPlane = 0.05f, farPlane = 500.0f;
  float pointSize = 2.0f;
  float depthNear = 0.0f, depthFar = 50.0f;  // view z mapped to the colour ramp's ends
  // The clear colour, linear RGBA (the sRGB image stores it encoded); default near-black.
  glm::vec4 background{0.004f, 0.004f, 0.012f, 1.0f};
};
// Perspective (or, with orthoWidth, orthographic: view x in [-W/2, W/2], y in [-H/2, H/2] with
// H = W height / width, w = 1), left-handed, depth 0..1, with y flipped so +Up appears up in the
// image (Vulkan's framebuffer y points down).
glm::mat4 projection(const ViewSettings& view);
// The half extents of the view at distance z along Out: z tan(fov/2) (times the aspect for x),
// or W/2 and H/2 at every z for an orthographic view.
glm::dvec2 halfExtent(const ViewSettings& view, double z);
DrawParams makeDrawParams(const ViewSettings& view);

}  // namespace lookout::gpu

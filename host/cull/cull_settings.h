// What a cull decides, in the camera's terms, before either path (the GPU's CullParams or the
// CPU reference) sees it: the mode, the article's tolerance t and, for frustum mode, the view
// whose far and side planes also cull. docs/conventions.md states the semantics.
#pragma once

#include "math/angles.h"
#include "math/camera.h"

#include <array>
#include <string_view>

namespace lookout {

enum class CullMode {
  Behind,   // the article's test: keep iff (p - eye).Out > t
  Frustum,  // and nearer than far, and inside the four side planes of the view
};
const char* cullModeName(CullMode mode);  // "behind", "frustum"

struct CullSettings {
  CullMode mode = CullMode::Behind;
  float tolerance = 0.0f;      // t
  float far = 500.0f;          // frustum mode: keep iff (p - eye).Out < far
  double fovY = kPi / 3;       // frustum mode: vertical field of view, radians
  double aspect = 16.0 / 9.0;  // frustum mode: width / height
  double orthoWidth = 0.0;     // frustum mode: > 0 for an orthographic view this wide (no fovY)
};

// The four side planes through the eye of a vertical field of view fovY at this aspect ratio,
// as inward normals n (inside iff (p - eye).n >= 0), from R's rows: right, left, top, bottom
// edge = tanX Out - Right, tanX Out + Right, tanY Out - Up, tanY Out + Up. Not unit length: a
// view-space point (x, y, z) is inside when |x| <= z tanX and |y| <= z tanY.
std::array<glm::dvec3, 4> frustumSidePlanes(const Camera& camera, double fovY, double aspect);

// The side planes of the settings' view as (n, c): inside iff (p - eye).n >= -c. Perspective:
// frustumSidePlanes (normalized when `unit`) with c = 0. Orthographic (orthoWidth W > 0): the
// parallel planes n = -Right, Right, -Up, Up with c = W/2, W/2, H/2, H/2, H = W / aspect: a
// view-space point is inside when |x| <= W/2 and |y| <= H/2.
std::array<glm::dvec4, 4> frustumSides(const Camera& camera, const CullSettings& settings,
                                       bool unit);

}  // namespace lookout

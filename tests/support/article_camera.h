// The article's camera, the one its worked example ends with: standing at (-1, 0, 1), facing
// (-2, 0, 2), then looking up 45 degrees ("An Example").
#pragma once

#include "math/camera.h"

#include <glm/glm.hpp>

namespace lookout::test {

Camera articleCamera();

// The world point whose view-space position is (x, y, z) for `cam`: eye + x Right + y Up + z Out.
glm::dvec3 worldFromView(const Camera& cam, glm::dvec3 v);

}  // namespace lookout::test

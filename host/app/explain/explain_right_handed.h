// `lookout explain --right-handed`: the same look-at and moves with the right-handed matrices, so
// the handedness is shown in numbers. The article: "If you get [the cross product] wrong, you will
// get a right-handed system where you wanted a left-handed system", and "Change the signs of all
// the sine terms to change the handedness". Right-handed here is OpenGL's camera: Right = Out x Up,
// and R's rows are Right, Up and Back = -Out, so R stays a rotation (det +1) and a point ahead of
// the camera has a negative view z. docs/conventions.md has the rule.
#pragma once

#include "app/cli/camera_options.h"

#include <optional>

namespace lookout::app {

void explainRightHanded(const CameraSetup& s, const std::optional<glm::dvec3>& point);

}  // namespace lookout::app

// `lookout explain --sphere x,y,z,r [--tolerance t]`: the article's object test worked by hand
// ("eliminate ... objects based on a point in the center and a tolerance equal to the radius"),
// with the point test on the centre beside it.
#pragma once

#include "math/camera.h"

namespace lookout::app {

// The section after the point: d = (c - eye).Out, t - r, the verdict, and the centre's own
// verdict as a point (d > t). Throws std::runtime_error if d overflows.
void explainSphere(const Camera& c, const glm::dvec4& sphere, double tolerance, int step);

}  // namespace lookout::app

// A camera given as its world-to-view matrix Tr (`render --view-matrix`, a camera file's "Tr"):
// R and the eye recovered from it as the article recovers T from Tr ("Properties of the Transform
// Matrix": R^-1 Tr = T, R^-1 = R^T), after checking that Tr is a rotation plus a translation.
#pragma once

#include "math/rotation.h"

#include <glm/gtc/matrix_access.hpp>

#include <array>
#include <string>

namespace lookout {

struct Pose {
  glm::dmat4 R{1.0};  // rows Right, Up, Out
  glm::dvec3 eye{0.0};
};

// Row-major: m[4 * i + j] is row i, column j (the article's T_ij with i, j from 0).
glm::dmat4 matrixFromRows(const std::array<double, 16>& m);

// R = Tr's upper 3x3 (its rows Right, Up, Out), T = R^T Tr, eye = -(T's last column). Throws
// MathError with the reason for a non-finite entry, a last row other than (0, 0, 0, 1) (within
// `tolerance`), or an upper 3x3 that checkRotation refuses at `tolerance` (the worst row norm,
// dot or determinant named: a det of -1 is a mirror, e.g. a right-handed camera's rows).
Pose poseFromTr(const glm::dmat4& Tr, double tolerance);

// "(a, b, c)" at %.9g, for messages.
std::string vecText(const glm::dvec3& v);

}  // namespace lookout

#include "math/view_matrix.h"

#include <cmath>
#include <cstdio>

namespace lookout {

glm::dmat4 matrixFromRows(const std::array<double, 16>& m) {
  glm::dmat4 M(0.0);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) M[j][i] = m[4 * i + j];  // GLM is column-major: M[column][row]
  return M;
}

std::string vecText(const glm::dvec3& v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.9g, %.9g, %.9g)", v.x, v.y, v.z);
  return buf;
}

namespace {

std::string rotationProblem(const RotationCheck& c, double tolerance) {
  char buf[200];
  if (!std::isfinite(c.det)) return "its upper 3x3 is not finite";
  if (std::abs(c.det + 1.0) <= 100 * tolerance)
    std::snprintf(buf, sizeof buf,
                  "its upper 3x3 has det %.9g: a mirror, not a rotation (a right-handed camera's "
                  "rows? docs/conventions.md converts them)",
                  c.det);
  else
    std::snprintf(buf, sizeof buf,
                  "its upper 3x3 is not a rotation: max | |row|^2 - 1 | %.3g, max |row.row| %.3g, "
                  "det %.9g (tolerance %.3g)",
                  c.maxNormError, c.maxDot, c.det, tolerance);
  return buf;
}

}  // namespace

Pose poseFromTr(const glm::dmat4& Tr, double tolerance) {
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      if (!std::isfinite(Tr[j][i])) {
        char buf[96];
        std::snprintf(buf, sizeof buf, "Tr: entry (%d, %d) is %g, not finite", i, j, Tr[j][i]);
        throw MathError(buf);
      }
  const glm::dvec4 last = glm::row(Tr, 3);
  if (std::abs(last.x) > tolerance || std::abs(last.y) > tolerance ||
      std::abs(last.z) > tolerance || std::abs(last.w - 1.0) > tolerance) {
    char buf[160];
    std::snprintf(buf, sizeof buf,
                  "Tr: its last row is (%.9g, %.9g, %.9g, %.9g), not (0, 0, 0, 1): not a rotation "
                  "plus a translation",
                  last.x, last.y, last.z, last.w);
    throw MathError(buf);
  }
  Pose p;
  p.R = fromRows(glm::dvec3(glm::row(Tr, 0)), glm::dvec3(glm::row(Tr, 1)),
                 glm::dvec3(glm::row(Tr, 2)));
  const RotationCheck check = checkRotation(p.R, tolerance);
  if (!check.ok) throw MathError("Tr: " + rotationProblem(check, tolerance));
  // Tr's last column is -R eye, so T = R^T Tr has -eye there.
  const glm::dmat4 T = translationFrom(p.R, Tr);
  p.eye = -glm::dvec3(T[3]) + glm::dvec3(0.0);  // + 0: no -0 in a printed eye
  return p;
}

}  // namespace lookout

#include "app/explain/explain_print.h"

#include "math/rotation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace lookout::app {

glm::dvec4 rowOf(const glm::dmat4& M, int i) {
  glm::dvec4 e(0.0);
  e[i] = 1.0;
  return e * M;
}

double norm(const glm::dvec3& v) {
  const double m = std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
  return m == 0 ? 0.0 : m * glm::length(v / m);
}

std::string fixed(double v) {
  char buf[64];
  if (std::abs(v) < 1e9)
    std::snprintf(buf, sizeof buf, "%.6f", v);
  else
    std::snprintf(buf, sizeof buf, "%.9g", v);
  std::string s = buf;
  if (s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
  return s;
}

std::string vec(const glm::dvec3& v) {
  // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on "(" + std::string&&.
  std::string s = "(";
  s += fixed(v.x);
  s += ", ";
  s += fixed(v.y);
  s += ", ";
  s += fixed(v.z);
  return s += ")";
}

std::string brief(const glm::dvec3& v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.9g, %.9g, %.9g)", v.x, v.y, v.z);
  return buf;
}

std::string small(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

void printMatrix(const std::string& name, const glm::dmat4& M, int indent) {
  std::printf("%*s%s =\n", indent, "", name.c_str());
  for (int i = 0; i < 4; ++i) {
    const glm::dvec4 r = rowOf(M, i);
    std::printf("%*s[ %10s %10s %10s %10s ]\n", indent + 2, "", fixed(r.x).c_str(),
                fixed(r.y).c_str(), fixed(r.z).c_str(), fixed(r.w).c_str());
  }
}

void printCameraState(const glm::dmat4& R, const glm::dvec3& eye, int indent) {
  std::printf("%*seye = %s\n", indent, "", vec(eye).c_str());
  printMatrix("T (translates by -eye)", translation(-eye), indent);
  printMatrix("Tr = R' T", transform(R, eye), indent);
  const RotationCheck c = checkRotation(R, kCheckTolerance);
  std::printf("%*scheck: max norm error %s, max dot %s, det %s => %s\n", indent, "",
              small(c.maxNormError).c_str(), small(c.maxDot).c_str(), fixed(c.det).c_str(),
              c.ok ? "a rotation matrix" : "NOT a rotation matrix");
}

}  // namespace lookout::app

// The article's rotation-matrix math on GLM (see rotation.h for the conventions).
#include "math/rotation.h"

#include <glm/gtc/matrix_access.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace lookout {
namespace {

std::string format(const glm::dvec3& v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.9g, %.9g, %.9g)", v.x, v.y, v.z);
  return buf;
}

bool isFinite(const glm::dvec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

void requireFinite(const char* what, const char* name, const glm::dvec3& v) {
  if (!isFinite(v))
    throw MathError(std::string(what) + ": " + name + " " + format(v) + " is not finite");
}

void requireFiniteAngle(const char* what, double angle) {
  if (!std::isfinite(angle)) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.9g", angle);
    throw MathError(std::string(what) + ": angle " + buf + " is not finite");
  }
}

// Normalizes after scaling by the largest component, so a very short or very long (but finite,
// nonzero) vector does not underflow or overflow in the sum of squares. Precondition: v finite
// and nonzero.
glm::dvec3 unit(const glm::dvec3& v) {
  const double m = std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
  const glm::dvec3 s = v / m;
  return s / glm::length(s);
}

glm::dmat4 axisMatrix(double c, double s, int axis) {
  // The article's "Other Ways to Build a Rotation Matrix", rows as printed (left-handed).
  switch (axis) {
    case 0:
      return fromRows({1, 0, 0}, {0, c, -s}, {0, s, c});
    case 1:
      return fromRows({c, 0, s}, {0, 1, 0}, {-s, 0, c});
    default:
      return fromRows({c, -s, 0}, {s, c, 0}, {0, 0, 1});
  }
}

glm::dmat4 axisRotation(const char* what, double angle, Handedness h, int axis) {
  requireFiniteAngle(what, angle);
  // "Change the signs of all the sine terms to change the handedness."
  const double s = h == Handedness::Left ? std::sin(angle) : -std::sin(angle);
  return axisMatrix(std::cos(angle), s, axis);
}

}  // namespace

glm::dvec3 right(const glm::dmat4& R) {
  return glm::dvec3(glm::row(R, 0));
}
glm::dvec3 up(const glm::dmat4& R) {
  return glm::dvec3(glm::row(R, 1));
}
glm::dvec3 out(const glm::dmat4& R) {
  return glm::dvec3(glm::row(R, 2));
}

glm::dmat4 fromRows(const glm::dvec3& right, const glm::dvec3& up, const glm::dvec3& out) {
  glm::dmat4 R(1.0);
  R = glm::row(R, 0, glm::dvec4(right, 0.0));
  R = glm::row(R, 1, glm::dvec4(up, 0.0));
  R = glm::row(R, 2, glm::dvec4(out, 0.0));
  return R;
}

LookAt lookAt(const glm::dvec3& eye, const glm::dvec3& target, const glm::dvec3& worldUp) {
  requireFinite("look-at", "eye", eye);
  requireFinite("look-at", "target", target);
  requireFinite("look-at", "world up", worldUp);
  if (eye == target)
    throw MathError("look-at: eye " + format(eye) + " equals target; no line of sight");
  const glm::dvec3 los = target - eye;
  if (!isFinite(los))
    throw MathError("look-at: line of sight from eye " + format(eye) + " to target " +
                    format(target) + " overflows");
  if (worldUp == glm::dvec3(0.0))
    throw MathError("look-at: world up " + format(worldUp) + " has zero length");

  // "Building a Rotation Matrix: Row 3": Out is the unit line of sight.
  const glm::dvec3 outDir = unit(los);

  // "Row 2": Up = Up_w - (Up_w.Out) Out. "If the magnitude of Up is 0 or close to 0 ... use a
  // different vector for Up_w, such as a unit vector on another axis": (0,0,1), then (1,0,0).
  // These two are perpendicular, so at most one of them is parallel to Out.
  const glm::dvec3 candidates[] = {unit(worldUp), {0, 0, 1}, {1, 0, 0}};
  for (int i = 0; i < 3; ++i) {
    const glm::dvec3& upW = candidates[i];
    glm::dvec3 upDir = upW - glm::dot(upW, outDir) * outDir;
    const double len = glm::length(upDir);
    if (len < kDegenerateUpEpsilon) continue;
    upDir /= len;
    // A second Gram-Schmidt pass: when Up_w is nearly parallel to Out the subtraction above
    // cancels, leaving Up off-perpendicular by ~eps/len. Once more restores it to ~eps.
    upDir = glm::normalize(upDir - glm::dot(upDir, outDir) * outDir);
    // "Row 1": Right = Up x Out (Fastgraph's left-handed order).
    LookAt result{fromRows(glm::cross(upDir, outDir), upDir, outDir), std::nullopt};
    if (i > 0) result.fallbackAxis = upW;
    return result;
  }
  throw std::logic_error("look-at: no world axis is off the line of sight");  // unreachable
}

glm::dmat4 rotX(double phi, Handedness h) {
  return axisRotation("rotX", phi, h, 0);
}
glm::dmat4 rotY(double theta, Handedness h) {
  return axisRotation("rotY", theta, h, 1);
}
glm::dmat4 rotZ(double psi, Handedness h) {
  return axisRotation("rotZ", psi, h, 2);
}

glm::dmat4 rotAxis(const glm::dvec3& axis, double theta) {
  requireFinite("rotAxis", "axis", axis);
  requireFiniteAngle("rotAxis", theta);
  if (std::abs(glm::length(axis) - 1.0) > 1e-9)
    throw MathError("rotAxis: axis " + format(axis) + " is not a unit vector");
  // The Graphics Gems matrix, rows as printed in "Other Ways to Build a Rotation Matrix".
  const double c = std::cos(theta), s = std::sin(theta), t = 1.0 - c;
  const double x = axis.x, y = axis.y, z = axis.z;
  return fromRows({t * x * x + c, t * x * y - s * z, t * x * z + s * y},
                  {t * x * y + s * z, t * y * y + c, t * y * z - s * x},
                  {t * x * z - s * y, t * y * z + s * x, t * z * z + c});
}

glm::dmat4 translation(const glm::dvec3& offset) {
  return glm::translate(glm::dmat4(1.0), offset);
}

glm::dmat4 transform(const glm::dmat4& R, const glm::dvec3& eye) {
  // "the transform is not going to be applied to the point of view. It is going to be applied to
  // everything else": T translates by -eye.
  return R * translation(-eye);
}

glm::dmat4 translationFrom(const glm::dmat4& R, const glm::dmat4& Tr) {
  // "Properties of the Transform Matrix": R^-1 Tr = T and R^-1 = R^T.
  return glm::transpose(R) * Tr;
}

RotationCheck checkRotation(const glm::dmat4& R, double tolerance) {
  // Rows of R and rows of R^T (the columns of R), Graphics Gems properties 1 and 2.
  const glm::dmat4 Rt = glm::transpose(R);
  const glm::dvec3 lines[2][3] = {{right(R), up(R), out(R)}, {right(Rt), up(Rt), out(Rt)}};
  RotationCheck check{0.0, 0.0, glm::determinant(glm::dmat3(R)), false};
  bool finite = std::isfinite(check.det);
  for (const auto& set : lines) {
    for (int i = 0; i < 3; ++i) {
      finite = finite && isFinite(set[i]);
      check.maxNormError = std::max(check.maxNormError, std::abs(glm::dot(set[i], set[i]) - 1.0));
      for (int j = i + 1; j < 3; ++j)
        check.maxDot = std::max(check.maxDot, std::abs(glm::dot(set[i], set[j])));
    }
  }
  check.ok = finite && check.maxNormError <= tolerance && check.maxDot <= tolerance &&
             std::abs(check.det - 1.0) <= tolerance;
  return check;
}

glm::dmat4 reorthonormalize(const glm::dmat4& R) {
  // "as long as you occasionally correct for round-off error": keep Out's direction (it is where
  // the camera looks), make Up perpendicular to it, and rebuild Right = Up x Out.
  requireFinite("reorthonormalize", "Out", out(R));
  requireFinite("reorthonormalize", "Up", up(R));
  requireFinite("reorthonormalize", "Right", right(R));
  if (out(R) == glm::dvec3(0.0)) throw MathError("reorthonormalize: Out is zero");
  const glm::dvec3 o = unit(out(R));
  glm::dvec3 u = up(R) - glm::dot(up(R), o) * o;
  if (glm::length(u) < kDegenerateUpEpsilon) {
    // Up has collapsed onto Out: recover it from Right instead (Up = Out x Right when
    // Right = Up x Out).
    u = glm::cross(o, right(R));
    if (glm::length(u) < kDegenerateUpEpsilon)
      throw MathError("reorthonormalize: rows " + format(right(R)) + ", " + format(up(R)) + ", " +
                      format(out(R)) + " are too far from a rotation to repair");
  }
  u = glm::normalize(u);
  return fromRows(glm::cross(u, o), u, o);
}

double signedDistance(const glm::dvec3& p, const glm::dvec3& eye, const glm::dvec3& out) {
  // "An Optimization": (x - T14) R31 + (y - T24) R32 + (z - T34) R33 with T14..T34 the eye.
  return glm::dot(p - eye, out);
}

bool pointInFront(const glm::dvec3& p, const glm::dvec3& eye, const glm::dvec3& out, double t) {
  // Written as d > t (never !(d <= t)) so a NaN point is culled.
  return signedDistance(p, eye, out) > t;
}

bool sphereInFront(const glm::dvec3& c, double r, const glm::dvec3& eye, const glm::dvec3& out,
                   double t) {
  // "a tolerance equal to the radius of the object".
  return signedDistance(c, eye, out) > t - r;
}

}  // namespace lookout

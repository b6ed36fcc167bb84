// The article's camera: R and eye kept apart ("It will probably be easier to just keep a copy of
// the translation matrix"), relative rotation and relative motion applied to them.
#include "math/camera.h"

#include <climits>
#include <cmath>
#include <cstdio>

namespace lookout {
namespace {

void requireFinite(const char* what, double value) {
  if (!std::isfinite(value)) {
    char buf[80];
    std::snprintf(buf, sizeof buf, "%s: amount %.9g is not finite", what, value);
    throw MathError(buf);
  }
}

// "Relative Rotation": R' = R_rot R is a rotation because the set is closed; "as long as you
// occasionally correct for round-off error" it stays one.
void rotate(Camera& c, const glm::dmat4& Rrot) {
  c.R = Rrot * c.R;
  if (c.rotationsSinceRepair < INT_MAX) ++c.rotationsSinceRepair;
  if (c.reorthonormalizeEvery > 0 && c.rotationsSinceRepair >= c.reorthonormalizeEvery) {
    c.R = reorthonormalize(c.R);
    c.rotationsSinceRepair = 0;
  }
}

// "Relative Motion": add n times a row of R to the eye. Only T changes.
void move(Camera& c, const char* what, double n, const glm::dvec3& row) {
  requireFinite(what, n);
  const glm::dvec3 eye = c.eye + n * row;
  if (!(std::isfinite(eye.x) && std::isfinite(eye.y) && std::isfinite(eye.z))) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "%s: moving by %.9g overflows the eye (%.9g, %.9g, %.9g)", what,
                  n, c.eye.x, c.eye.y, c.eye.z);
    throw MathError(buf);
  }
  c.eye = eye;
}

}  // namespace

Camera makeCamera(const glm::dvec3& eye, const glm::dvec3& target, const glm::dvec3& worldUp) {
  const LookAt la = lookAt(eye, target, worldUp);
  Camera c;
  c.R = la.R;
  c.eye = eye;
  c.worldUp = worldUp;
  c.fallbackAxis = la.fallbackAxis;
  return c;
}

// Yaw is about Up (Ry), pitch about Right (Rx), roll about Out (Rz): "It just happens to be the
// Y axis when everything is at the default position".
void yaw(Camera& c, double radians) {
  rotate(c, rotY(radians));
}
void pitch(Camera& c, double radians) {
  rotate(c, rotX(radians));
}
void roll(Camera& c, double radians) {
  rotate(c, rotZ(radians));
}

void moveForward(Camera& c, double n) {
  move(c, "forward", n, out(c.R));
}
void strafe(Camera& c, double n) {
  move(c, "strafe", n, right(c.R));
}
void rise(Camera& c, double n) {
  move(c, "rise", n, up(c.R));
}

glm::dmat4 transformOf(const Camera& c) {
  return transform(c.R, c.eye);
}

}  // namespace lookout

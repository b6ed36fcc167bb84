// A camera as the article keeps it: the rotation R and the eye (the translation T = T(-eye)) held
// apart, combined into Tr only when needed. Relative moves follow "Relative Rotation" and
// "Relative Motion".
#pragma once

#include "math/rotation.h"

namespace lookout {

struct Camera {
  glm::dmat4 R{1.0};
  glm::dvec3 eye{0.0};
  glm::dvec3 worldUp{0, 1, 0};
  std::optional<glm::dvec3> fallbackAxis;  // set by lookAt when World Up degenerated
  // Re-orthonormalize after every `reorthonormalizeEvery` relative rotations (0 = never): the
  // article's "as long as you occasionally correct for round-off error".
  int reorthonormalizeEvery = 64;
  int rotationsSinceRepair = 0;
};

// A camera at eye looking at target (see lookAt for the errors it throws).
Camera makeCamera(const glm::dvec3& eye, const glm::dvec3& target,
                  const glm::dvec3& worldUp = glm::dvec3(0, 1, 0));

// Relative rotations premultiply R with the article's matrices as printed: yaw = Ry(a) R (about
// Up; positive turns left, Out toward -Right), pitch = Rx(a) R (about Right; positive looks up,
// Out toward Up), roll = Rz(a) R (about Out; positive turns Up toward Right). Radians.
void yaw(Camera& c, double radians);
void pitch(Camera& c, double radians);
void roll(Camera& c, double radians);

// Relative motion: eye += n Out (forward), n Right (strafe), n Up (rise). Changes T only.
void moveForward(Camera& c, double n);
void strafe(Camera& c, double n);
void rise(Camera& c, double n);

// Tr = R * T(-eye).
glm::dmat4 transformOf(const Camera& c);

}  // namespace lookout

// The article's rotation-matrix math ("The Mathematics of the 3D Rotation Matrix", D. Gruber,
// 2000) on GLM, in double precision. No Vulkan here.
//
// Conventions (docs/conventions.md has them all):
// - R is a 4x4 whose upper 3x3 rows are Right, Up, Out (the article's rows 1, 2, 3); the last row
//   and column are (0,0,0,1). GLM stores column-major, so row i is glm::row(R, i): use right(),
//   up(), out() and fromRows(), never index R by hand elsewhere.
// - Left-handed, as Fastgraph: Right = Up x Out.
// - T translates by -eye; Tr = R * T; p_view = Tr * p.
// - Angles are radians.
#pragma once

#include <glm/glm.hpp>

#include <optional>
#include <stdexcept>
#include <string>

namespace lookout {

// Thrown for inputs that have no rotation matrix (eye == target, non-finite values, zero World
// Up, a non-unit axis). The message names the input and its value.
struct MathError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

enum class Handedness { Left, Right };

// |Up_w - (Up_w.Out) Out| below this (with Up_w normalized, i.e. the sine of the angle between
// World Up and Out) counts as degenerate: the article's "0 or close to 0".
inline constexpr double kDegenerateUpEpsilon = 1e-6;

// Rows of R, in the article's words.
glm::dvec3 right(const glm::dmat4& R);
glm::dvec3 up(const glm::dmat4& R);
glm::dvec3 out(const glm::dmat4& R);
// R with the given rows (Right, Up, Out) and (0,0,0,1) as row 4 and column 4.
glm::dmat4 fromRows(const glm::dvec3& right, const glm::dvec3& up, const glm::dvec3& out);

struct LookAt {
  glm::dmat4 R;
  // Set when Up_w was (nearly) parallel to Out and another world axis was used instead: the
  // axis actually used ((0,0,1), then (1,0,0), as the article's fallback).
  std::optional<glm::dvec3> fallbackAxis;
};

// The article's "Building a Rotation Matrix": Out = normalize(target - eye),
// Up = normalize(Up_w - (Up_w.Out) Out), Right = Up x Out. Up_w is normalized first and need not
// be unit. Throws MathError for eye == target, a zero World Up, or any non-finite input.
LookAt lookAt(const glm::dvec3& eye, const glm::dvec3& target,
              const glm::dvec3& worldUp = glm::dvec3(0, 1, 0));

// The article's axis rotations as printed (left-handed); Handedness::Right flips the sines.
glm::dmat4 rotX(double phi, Handedness h = Handedness::Left);
glm::dmat4 rotY(double theta, Handedness h = Handedness::Left);
glm::dmat4 rotZ(double psi, Handedness h = Handedness::Left);
// The Graphics Gems arbitrary-axis matrix (the article's "any arbitrary axis"). Precondition:
// axis is unit length within 1e-9; throws MathError otherwise. rotAxis(x-axis, a) == rotX(a) etc.
glm::dmat4 rotAxis(const glm::dvec3& axis, double theta);

// T: identity with (offset, 1) as the last column. The camera's T is translation(-eye).
glm::dmat4 translation(const glm::dvec3& offset);
// Tr = R * T with T = translation(-eye).
glm::dmat4 transform(const glm::dmat4& R, const glm::dvec3& eye);
// The article's "R^T Tr = T": recovers the translation matrix from Tr (R must be a rotation).
glm::dmat4 translationFrom(const glm::dmat4& R, const glm::dmat4& Tr);

// Graphics Gems properties 1 and 2 plus det R = 1, on the upper 3x3.
struct RotationCheck {
  double maxNormError;  // max | |row or column|^2 - 1 |
  double maxDot;        // max |dot| over pairs of rows and pairs of columns
  double det;           // determinant of the upper 3x3
  bool ok;              // all of the above within the tolerance
};
RotationCheck checkRotation(const glm::dmat4& R, double tolerance = 1e-9);

// Round-off repair that keeps Out's direction: Out normalized, Up made orthogonal to Out
// (Gram-Schmidt) and normalized, Right = Up x Out.
glm::dmat4 reorthonormalize(const glm::dmat4& R);

// The article's "An Optimization": d = (p - eye).Out. A point is kept (in front) iff d > t,
// written exactly so, so a NaN point is culled. t is the near distance (0 = the article's test).
double signedDistance(const glm::dvec3& p, const glm::dvec3& eye, const glm::dvec3& out);
bool pointInFront(const glm::dvec3& p, const glm::dvec3& eye, const glm::dvec3& out,
                  double t = 0.0);
// An object (bounding sphere centre c, radius r) is kept iff (c - eye).Out > t - r: skipped only
// when its centre is more than its radius behind the plane.
bool sphereInFront(const glm::dvec3& c, double r, const glm::dvec3& eye, const glm::dvec3& out,
                   double t = 0.0);

}  // namespace lookout

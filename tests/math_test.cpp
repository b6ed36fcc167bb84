// The article's math (host/math): the worked example number by number ("An Example"), agreement
// with GLM's look-at, the rotation properties, the senses of the relative moves, the degenerate
// look-at cases, the behind-camera test, and round-off drift.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>

#include "math/camera.h"
#include "math/move.h"
#include "math/rotation.h"

namespace lookout {
namespace {

const double kS = 1.0 / std::sqrt(2.0);  // 1/√2, everywhere in the article's example
const double kSqrt2 = std::sqrt(2.0);
const double kTol = 1e-12;
const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

using Rows = std::array<std::array<double, 4>, 4>;

// The article writes matrices by rows; GLM stores columns. This is the one place the tests read
// an entry by (row, column).
double entry(const glm::dmat4& M, int row, int col) {
  return M[col][row];
}

void expectRows(const glm::dmat4& M, const Rows& rows, double tol = kTol) {
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      EXPECT_NEAR(entry(M, i, j), rows[i][j], tol) << "row " << i + 1 << ", column " << j + 1;
}

void expectVec(const glm::dvec3& v, const glm::dvec3& want, double tol = kTol) {
  EXPECT_NEAR(v.x, want.x, tol);
  EXPECT_NEAR(v.y, want.y, tol);
  EXPECT_NEAR(v.z, want.z, tol);
}

void expectMat(const glm::dmat4& A, const glm::dmat4& B, double tol) {
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      EXPECT_NEAR(entry(A, i, j), entry(B, i, j), tol) << "row " << i + 1 << ", column " << j + 1;
}

glm::dvec3 lastColumn(const glm::dmat4& M) {
  return {entry(M, 0, 3), entry(M, 1, 3), entry(M, 2, 3)};
}

// The article's camera: standing at (-1,0,1), facing (-2,0,2).
const glm::dvec3 kEye(-1, 0, 1);
const glm::dvec3 kTarget(-2, 0, 2);

Camera articleCamera() {
  return makeCamera(kEye, kTarget);
}

Camera articleCameraPitched() {
  Camera c = articleCamera();
  pitch(c, glm::radians(45.0));
  return c;
}

// The message of the MathError thrown by f, or "" if none was thrown.
template <typename F>
std::string mathErrorOf(F f) {
  try {
    f();
  } catch (const MathError& e) {
    return e.what();
  }
  return "";
}

double worstError(const RotationCheck& c) {
  return std::max({c.maxNormError, c.maxDot, std::abs(c.det - 1.0)});
}

// ---- "An Example", step by step --------------------------------------------------------------

TEST(WorkedExample, OutIsTheNormalizedLineOfSight) {
  expectVec(out(lookAt(kEye, kTarget).R), {-kS, 0, kS});
}

TEST(WorkedExample, UpIsWorldUp) {
  expectVec(up(lookAt(kEye, kTarget).R), {0, 1, 0});
}

TEST(WorkedExample, RightIsUpCrossOut) {
  expectVec(right(lookAt(kEye, kTarget).R), {kS, 0, kS});
}

TEST(WorkedExample, NoFallbackForTheArticlesCamera) {
  EXPECT_FALSE(lookAt(kEye, kTarget).fallbackAxis.has_value());
}

TEST(WorkedExample, RotationMatrixR) {
  expectRows(lookAt(kEye, kTarget).R,
             {{{kS, 0, kS, 0}, {0, 1, 0, 0}, {-kS, 0, kS, 0}, {0, 0, 0, 1}}});
}

TEST(WorkedExample, TranslationTUsesNegativeEye) {
  expectRows(translation(-kEye), {{{1, 0, 0, 1}, {0, 1, 0, 0}, {0, 0, 1, -1}, {0, 0, 0, 1}}});
}

TEST(WorkedExample, TransformTrBeforePitch) {
  expectRows(transformOf(articleCamera()),
             {{{kS, 0, kS, 0}, {0, 1, 0, 0}, {-kS, 0, kS, -kSqrt2}, {0, 0, 0, 1}}});
}

TEST(WorkedExample, TranslationFromRecoversT) {
  const Camera c = articleCamera();
  expectRows(translationFrom(c.R, transformOf(c)),
             {{{1, 0, 0, 1}, {0, 1, 0, 0}, {0, 0, 1, -1}, {0, 0, 0, 1}}});
}

TEST(WorkedExample, RXrotOf45Degrees) {
  expectRows(rotX(glm::radians(45.0)),
             {{{1, 0, 0, 0}, {0, kS, -kS, 0}, {0, kS, kS, 0}, {0, 0, 0, 1}}});
}

TEST(WorkedExample, RPrimeAfterPitchUp45) {
  expectRows(articleCameraPitched().R,
             {{{kS, 0, kS, 0}, {0.5, kS, -0.5, 0}, {-0.5, kS, 0.5, 0}, {0, 0, 0, 1}}});
}

TEST(WorkedExample, RPrimeIsASpecialOrthogonalMatrix) {
  const glm::dmat4 Rp = articleCameraPitched().R;
  expectMat(Rp * glm::transpose(Rp), glm::dmat4(1.0), kTol);
  const RotationCheck check = checkRotation(Rp);
  EXPECT_TRUE(check.ok);
  EXPECT_NEAR(check.det, 1.0, kTol);  // the step the article skips
}

TEST(WorkedExample, FinalTransformTr) {
  expectRows(transformOf(articleCameraPitched()),
             {{{kS, 0, kS, 0}, {0.5, kS, -0.5, 1}, {-0.5, kS, 0.5, -1}, {0, 0, 0, 1}}});
}

TEST(WorkedExample, FinalTranslationFromRecoversT) {
  const Camera c = articleCameraPitched();
  expectRows(translationFrom(c.R, transformOf(c)),
             {{{1, 0, 0, 1}, {0, 1, 0, 0}, {0, 0, 1, -1}, {0, 0, 0, 1}}});
}

TEST(WorkedExample, VerifiedPointLandsTwoUnitsAhead) {
  // The article prints the point as (2, √2, 2); its arithmetic uses (-2, √2, 2).
  const glm::dvec4 p = transformOf(articleCameraPitched()) * glm::dvec4(-2, kSqrt2, 2, 1);
  expectVec(glm::dvec3(p), {0, 0, 2});
  EXPECT_NEAR(p.w, 1.0, kTol);
}

TEST(WorkedExample, VerifiedPointIsInFront) {
  const Camera c = articleCameraPitched();
  EXPECT_NEAR(signedDistance({-2, kSqrt2, 2}, c.eye, out(c.R)), 2.0, kTol);
  EXPECT_TRUE(pointInFront({-2, kSqrt2, 2}, c.eye, out(c.R)));
}

TEST(WorkedExample, MovingForwardTwoReachesTheVerifiedPoint) {
  Camera c = articleCameraPitched();
  moveForward(c, 2.0);
  expectVec(c.eye, {-2, kSqrt2, 2});
}

// ---- agreement with GLM ----------------------------------------------------------------------

TEST(LookAt, AgreesWithGlmLookAtLHOnRandomCameras) {
  // glm::lookAtLH stores s = normalize(cross(up, f)), u = cross(f, s), f as the ROWS of its upper
  // 3x3 (Result[col][row]) and -dot(row, eye) in the last column: exactly Right, Up, Out and Tr.
  std::mt19937_64 rng(20000930);
  std::uniform_real_distribution<double> coord(-10.0, 10.0);
  int compared = 0;
  while (compared < 5000) {
    const glm::dvec3 eye(coord(rng), coord(rng), coord(rng));
    const glm::dvec3 target(coord(rng), coord(rng), coord(rng));
    const glm::dvec3 worldUp(coord(rng), coord(rng), coord(rng));
    if (glm::length(target - eye) < 0.1 || glm::length(worldUp) < 0.1) continue;
    const glm::dvec3 f = glm::normalize(target - eye);
    if (glm::length(glm::cross(glm::normalize(worldUp), f)) < 1e-2) continue;  // non-degenerate
    const LookAt ours = lookAt(eye, target, worldUp);
    ASSERT_FALSE(ours.fallbackAxis.has_value());
    const glm::dmat4 theirs = glm::lookAtLH(eye, target, worldUp);
    const glm::dmat4 Tr = transform(ours.R, eye);
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j)
        ASSERT_NEAR(entry(Tr, i, j), entry(theirs, i, j), 1e-9)
            << "row " << i + 1 << " column " << j + 1 << " for eye (" << eye.x << ", " << eye.y
            << ", " << eye.z << ")";
    ++compared;
  }
}

TEST(LookAt, NonUnitWorldUpIsNormalizedFirst) {
  expectMat(lookAt(kEye, kTarget, {0, 7, 0}).R, lookAt(kEye, kTarget).R, kTol);
}

// ---- the axis and arbitrary-axis matrices ----------------------------------------------------

TEST(AxisRotations, MatchTheArticlesPrintedMatrices) {
  const double a = 0.3, c = std::cos(a), s = std::sin(a);
  expectRows(rotX(a), {{{1, 0, 0, 0}, {0, c, -s, 0}, {0, s, c, 0}, {0, 0, 0, 1}}});
  expectRows(rotY(a), {{{c, 0, s, 0}, {0, 1, 0, 0}, {-s, 0, c, 0}, {0, 0, 0, 1}}});
  expectRows(rotZ(a), {{{c, -s, 0, 0}, {s, c, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}}});
}

TEST(AxisRotations, RightHandedFlipsEverySine) {
  for (double a : {0.3, -1.2, 2.9}) {
    expectMat(rotX(a, Handedness::Right), rotX(-a), kTol);
    expectMat(rotY(a, Handedness::Right), rotY(-a), kTol);
    expectMat(rotZ(a, Handedness::Right), rotZ(-a), kTol);
  }
}

TEST(AxisRotations, RotAxisOnCoordinateAxesEqualsRotXYZ) {
  for (double a : {0.0, 0.3, -1.2, 2.9, 4.0}) {
    expectMat(rotAxis({1, 0, 0}, a), rotX(a), kTol);
    expectMat(rotAxis({0, 1, 0}, a), rotY(a), kTol);
    expectMat(rotAxis({0, 0, 1}, a), rotZ(a), kTol);
  }
}

TEST(AxisRotations, RotAxisLeavesItsAxisFixed) {
  const glm::dvec3 axis = glm::normalize(glm::dvec3(1, -2, 3));
  expectVec(glm::dvec3(rotAxis(axis, 1.1) * glm::dvec4(axis, 0)), axis);
}

TEST(AxisRotations, RotAxisRejectsANonUnitAxis) {
  EXPECT_NE(mathErrorOf([] { rotAxis({0, 2, 0}, 1.0); }).find("axis (0, 2, 0)"), std::string::npos);
  EXPECT_FALSE(mathErrorOf([] { rotAxis({0, 1 + 1e-8, 0}, 1.0); }).empty());
  EXPECT_TRUE(mathErrorOf([] { rotAxis({0, 1 + 1e-10, 0}, 1.0); }).empty());
}

TEST(AxisRotations, RotAxisRejectsNonFiniteInput) {
  EXPECT_NE(mathErrorOf([] { rotAxis({kNaN, 0, 0}, 1.0); }).find("axis"), std::string::npos);
  EXPECT_NE(mathErrorOf([] { rotAxis({1, 0, 0}, kInf); }).find("angle"), std::string::npos);
}

TEST(AxisRotations, RandomCompositionsInBothHandednessAreRotations) {
  std::mt19937_64 rng(45);
  std::uniform_real_distribution<double> angle(-4.0, 4.0);
  std::uniform_real_distribution<double> coord(-1.0, 1.0);
  std::uniform_int_distribution<int> pick(0, 3);
  for (int trial = 0; trial < 2000; ++trial) {
    const Handedness h = trial % 2 ? Handedness::Right : Handedness::Left;
    glm::dmat4 M(1.0);
    for (int k = 0; k < 20; ++k) {
      switch (pick(rng)) {
        case 0:
          M = rotX(angle(rng), h) * M;
          break;
        case 1:
          M = rotY(angle(rng), h) * M;
          break;
        case 2:
          M = rotZ(angle(rng), h) * M;
          break;
        default: {
          glm::dvec3 axis(coord(rng), coord(rng), coord(rng));
          if (glm::length(axis) < 1e-3) axis = {0, 0, 1};
          M = rotAxis(glm::normalize(axis), angle(rng)) * M;
        }
      }
    }
    const RotationCheck check = checkRotation(M, 1e-12);
    ASSERT_TRUE(check.ok) << "trial " << trial << ": norm error " << check.maxNormError << ", dot "
                          << check.maxDot << ", det " << check.det;
    ASSERT_NEAR(check.det, 1.0, 1e-12);
  }
}

// ---- checkRotation and reorthonormalize ------------------------------------------------------

TEST(CheckRotation, RejectsAScaledMatrix) {
  const RotationCheck check = checkRotation(glm::scale(glm::dmat4(1.0), glm::dvec3(1, 1.001, 1)));
  EXPECT_FALSE(check.ok);
  EXPECT_GT(check.maxNormError, 1e-3);
}

TEST(CheckRotation, RejectsAReflection) {
  // Orthonormal rows, but Right = Out x Up: a right-handed frame has det -1 here.
  const RotationCheck check = checkRotation(fromRows({-1, 0, 0}, {0, 1, 0}, {0, 0, 1}));
  EXPECT_FALSE(check.ok);
  EXPECT_NEAR(check.det, -1.0, kTol);
  EXPECT_NEAR(check.maxNormError, 0.0, kTol);
}

TEST(CheckRotation, RejectsNaN) {
  EXPECT_FALSE(checkRotation(fromRows({1, 0, 0}, {0, kNaN, 0}, {0, 0, 1})).ok);
}

TEST(Reorthonormalize, KeepsOutsDirectionAndRestoresARotation) {
  const glm::dmat4 drifted =
      fromRows({0.71, 0.01, 0.70}, {0.02, 1.01, -0.01}, {-0.70, 0.015, 0.72});
  const glm::dmat4 R = reorthonormalize(drifted);
  EXPECT_TRUE(checkRotation(R, 1e-14).ok);
  expectVec(out(R), glm::normalize(out(drifted)), 1e-15);
}

TEST(Reorthonormalize, LeavesARotationAlone) {
  const glm::dmat4 R = articleCameraPitched().R;
  expectMat(reorthonormalize(R), R, 1e-15);
}

// ---- relative rotation: the senses -----------------------------------------------------------

TEST(RelativeRotation, PositivePitchTurnsOutTowardUp) {
  Camera c = articleCamera();
  const glm::dvec3 up0 = up(c.R), out0 = out(c.R), right0 = right(c.R);
  pitch(c, 0.1);
  expectVec(out(c.R), std::cos(0.1) * out0 + std::sin(0.1) * up0);
  expectVec(right(c.R), right0);  // pitch is about Right
}

TEST(RelativeRotation, PositiveYawTurnsOutTowardMinusRight) {
  Camera c = articleCamera();
  const glm::dvec3 up0 = up(c.R), out0 = out(c.R), right0 = right(c.R);
  yaw(c, 0.1);
  expectVec(out(c.R), std::cos(0.1) * out0 - std::sin(0.1) * right0);
  expectVec(up(c.R), up0);  // yaw is about Up
}

TEST(RelativeRotation, PositiveRollTurnsUpTowardRight) {
  Camera c = articleCamera();
  const glm::dvec3 up0 = up(c.R), out0 = out(c.R), right0 = right(c.R);
  roll(c, 0.1);
  expectVec(up(c.R), std::cos(0.1) * up0 + std::sin(0.1) * right0);
  expectVec(out(c.R), out0);  // roll is about Out
}

TEST(RelativeRotation, RotationsLeaveTheEyeAlone) {
  Camera c = articleCamera();
  yaw(c, 0.4);
  pitch(c, -0.2);
  roll(c, 1.0);
  EXPECT_EQ(c.eye, kEye);
}

TEST(RelativeRotation, OrderMatters) {
  Camera a = articleCamera(), b = articleCamera();
  yaw(a, glm::radians(90.0));
  pitch(a, glm::radians(30.0));
  pitch(b, glm::radians(30.0));
  yaw(b, glm::radians(90.0));
  EXPECT_GT(glm::length(out(a.R) - out(b.R)), 0.1);
}

// Premultiplying turns about the camera's own axes; the same turn, post-multiplied, is a
// rotAxis about that axis in world coordinates: Ry R = R (R^T Ry R) = R rotAxis(Up, theta).
TEST(RelativeRotation, PremultiplyingIsPostMultiplyingByRotAxisAboutTheOwnAxis) {
  const Camera c0 = articleCameraPitched();
  for (const double a : {0.3, -1.2, 2.5}) {
    Camera y = c0, p = c0, r = c0;
    yaw(y, a);
    pitch(p, a);
    roll(r, a);
    expectMat(y.R, c0.R * rotAxis(up(c0.R), a), 1e-12);
    expectMat(p.R, c0.R * rotAxis(right(c0.R), a), 1e-12);
    expectMat(r.R, c0.R * rotAxis(out(c0.R), a), 1e-12);
  }
}

// Turning about the world's axes is post-multiplying: pitch then yaw about the world's X and Y
// is the same R as yaw then pitch about the camera's own axes, from R = I.
TEST(RelativeRotation, WorldAxesTurnInTheOtherOrder) {
  Camera own = makeCamera({0, 0, 0}, {0, 0, 1});
  yaw(own, 0.7);
  pitch(own, 0.4);
  const glm::dmat4 world = glm::dmat4(1.0) * rotX(0.4) * rotY(0.7);
  expectMat(own.R, world, 1e-12);
}

TEST(RelativeRotation, FullTurnOfYawInDegreeStepsReturnsToStart) {
  Camera c = articleCamera();
  const glm::dmat4 R0 = c.R;
  for (int i = 0; i < 360; ++i) yaw(c, glm::radians(1.0));
  expectMat(c.R, R0, 1e-12);
}

TEST(RelativeRotation, RepairsEveryKRotations) {
  Camera c = articleCamera();
  c.reorthonormalizeEvery = 3;
  yaw(c, 0.1);
  pitch(c, 0.1);
  EXPECT_EQ(c.rotationsSinceRepair, 2);
  roll(c, 0.1);
  EXPECT_EQ(c.rotationsSinceRepair, 0);
}

TEST(RelativeRotation, NeverRepairsWhenKIsZero) {
  Camera c = articleCamera();
  c.reorthonormalizeEvery = 0;
  for (int i = 0; i < 100; ++i) yaw(c, 0.01);
  EXPECT_EQ(c.rotationsSinceRepair, 100);
}

TEST(RelativeRotation, RejectsNonFiniteAngles) {
  Camera c = articleCamera();
  EXPECT_NE(mathErrorOf([&] { yaw(c, kNaN); }).find("angle nan"), std::string::npos);
  EXPECT_FALSE(mathErrorOf([&] { pitch(c, kInf); }).empty());
  EXPECT_FALSE(mathErrorOf([&] { roll(c, -kInf); }).empty());
  EXPECT_EQ(c.R, articleCamera().R);
}

// ---- relative motion -------------------------------------------------------------------------

TEST(RelativeMotion, ForwardAddsNTimesOutToTheEyeOnly) {
  Camera c = articleCameraPitched();
  const glm::dmat4 R0 = c.R;
  moveForward(c, 3.0);
  expectVec(c.eye, kEye + 3.0 * out(R0));
  EXPECT_EQ(c.R, R0);
}

TEST(RelativeMotion, StrafeAddsNTimesRightToTheEyeOnly) {
  Camera c = articleCameraPitched();
  const glm::dmat4 R0 = c.R;
  strafe(c, -2.0);
  expectVec(c.eye, kEye - 2.0 * right(R0));
  EXPECT_EQ(c.R, R0);
}

TEST(RelativeMotion, RiseAddsNTimesUpToTheEyeOnly) {
  Camera c = articleCameraPitched();
  const glm::dmat4 R0 = c.R;
  rise(c, 0.5);
  expectVec(c.eye, kEye + 0.5 * up(R0));
  EXPECT_EQ(c.R, R0);
}

TEST(RelativeMotion, MovingChangesOnlyTheLastColumnOfTr) {
  Camera c = articleCameraPitched();
  const glm::dmat4 before = transformOf(c);
  moveForward(c, 1.0);
  const glm::dmat4 after = transformOf(c);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_EQ(entry(after, i, j), entry(before, i, j));
  // Moving forward by 1 brings everything 1 closer along Out: z decreases by 1.
  expectVec(lastColumn(after), lastColumn(before) - glm::dvec3(0, 0, 1));
}

TEST(RelativeMotion, RejectsNonFiniteAmountsAndOverflow) {
  Camera c = articleCamera();
  EXPECT_NE(mathErrorOf([&] { moveForward(c, kNaN); }).find("forward"), std::string::npos);
  EXPECT_NE(mathErrorOf([&] { strafe(c, kInf); }).find("strafe"), std::string::npos);
  EXPECT_NE(mathErrorOf([&] {
              rise(c, 1e308);
              rise(c, 1e308);
            }).find("overflows"),
            std::string::npos);
  EXPECT_TRUE(std::isfinite(c.eye.y));
}

// ---- degenerate look-at ----------------------------------------------------------------------

TEST(LookAtDegenerate, StraightUpFallsBackToZ) {
  const LookAt la = lookAt({0, 0, 0}, {0, 5, 0});
  ASSERT_TRUE(la.fallbackAxis.has_value());
  EXPECT_EQ(*la.fallbackAxis, glm::dvec3(0, 0, 1));
  EXPECT_EQ(out(la.R), glm::dvec3(0, 1, 0));  // exact
  EXPECT_TRUE(checkRotation(la.R).ok);
  expectVec(up(la.R), {0, 0, 1});
  expectVec(right(la.R), {-1, 0, 0});
}

TEST(LookAtDegenerate, StraightDownFallsBackToZ) {
  const LookAt la = lookAt({1, 2, 3}, {1, -4, 3});
  ASSERT_TRUE(la.fallbackAxis.has_value());
  EXPECT_EQ(*la.fallbackAxis, glm::dvec3(0, 0, 1));
  EXPECT_EQ(out(la.R), glm::dvec3(0, -1, 0));  // exact
  EXPECT_TRUE(checkRotation(la.R).ok);
  expectVec(up(la.R), {0, 0, 1});
  expectVec(right(la.R), {1, 0, 0});
}

TEST(LookAtDegenerate, SkipsAFallbackThatIsAlsoDegenerate) {
  // World Up (0,0,1) along Out: the first fallback is the same axis, so (1,0,0) is used.
  const LookAt la = lookAt({0, 0, 0}, {0, 0, 2}, {0, 0, 1});
  ASSERT_TRUE(la.fallbackAxis.has_value());
  EXPECT_EQ(*la.fallbackAxis, glm::dvec3(1, 0, 0));
  EXPECT_EQ(out(la.R), glm::dvec3(0, 0, 1));
  EXPECT_TRUE(checkRotation(la.R).ok);
}

TEST(LookAtDegenerate, MakeCameraReportsTheFallback) {
  const Camera c = makeCamera({0, 0, 0}, {0, 5, 0});
  ASSERT_TRUE(c.fallbackAxis.has_value());
  EXPECT_EQ(*c.fallbackAxis, glm::dvec3(0, 0, 1));
}

TEST(LookAtDegenerate, JustAboveEpsilonDoesNotFallBack) {
  // sin(angle between World Up and Out) = 2 epsilon: still usable, and still a rotation.
  const double s = 2 * kDegenerateUpEpsilon;
  const LookAt la = lookAt({0, 0, 0}, {s, std::sqrt(1 - s * s), 0});
  EXPECT_FALSE(la.fallbackAxis.has_value());
  EXPECT_TRUE(checkRotation(la.R).ok);
  // Up = Up_w - (Up_w.Out) Out = (-cs, s^2, 0), normalized (-c, s, 0).
  expectVec(up(la.R), {-std::sqrt(1 - s * s), s, 0}, 1e-9);
}

TEST(LookAtDegenerate, JustBelowEpsilonFallsBack) {
  const double s = 0.5 * kDegenerateUpEpsilon;
  const LookAt la = lookAt({0, 0, 0}, {s, std::sqrt(1 - s * s), 0});
  ASSERT_TRUE(la.fallbackAxis.has_value());
  EXPECT_TRUE(checkRotation(la.R).ok);
}

TEST(LookAtErrors, EyeEqualsTarget) {
  const std::string msg = mathErrorOf([] { lookAt({1, 2, 3}, {1, 2, 3}); });
  EXPECT_EQ(msg, "look-at: eye (1, 2, 3) equals target; no line of sight");
}

TEST(LookAtErrors, NaNInEye) {
  const std::string msg = mathErrorOf([] { lookAt({kNaN, 0, 0}, {1, 0, 0}); });
  EXPECT_NE(msg.find("eye (nan, 0, 0)"), std::string::npos) << msg;
}

TEST(LookAtErrors, InfInTarget) {
  const std::string msg = mathErrorOf([] { lookAt({0, 0, 0}, {0, kInf, 1}); });
  EXPECT_NE(msg.find("target (0, inf, 1)"), std::string::npos) << msg;
}

TEST(LookAtErrors, NaNInWorldUp) {
  const std::string msg = mathErrorOf([] { lookAt({0, 0, 0}, {0, 0, 1}, {0, kNaN, 0}); });
  EXPECT_NE(msg.find("world up (0, nan, 0)"), std::string::npos) << msg;
}

TEST(LookAtErrors, InfInWorldUp) {
  const std::string msg = mathErrorOf([] { lookAt({0, 0, 0}, {0, 0, 1}, {0, -kInf, 0}); });
  EXPECT_NE(msg.find("world up (0, -inf, 0)"), std::string::npos) << msg;
}

TEST(LookAtErrors, ZeroWorldUp) {
  const std::string msg = mathErrorOf([] { lookAt({0, 0, 0}, {0, 0, 1}, {0, 0, 0}); });
  EXPECT_NE(msg.find("world up (0, 0, 0)"), std::string::npos) << msg;
}

TEST(LookAtErrors, LineOfSightOverflow) {
  const std::string msg = mathErrorOf([] { lookAt({-1e308, 0, 0}, {1e308, 0, 0}); });
  EXPECT_NE(msg.find("overflows"), std::string::npos) << msg;
}

TEST(LookAt, TinyAndHugeButFiniteInputsGiveARotation) {
  // The normalizations scale first, so neither underflows nor overflows.
  EXPECT_TRUE(checkRotation(lookAt({0, 0, 0}, {1e-300, 0, 1e-300}, {0, 1e-300, 0}).R).ok);
  EXPECT_TRUE(checkRotation(lookAt({0, 0, 0}, {1e300, 0, 1e300}, {0, 1e300, 0}).R).ok);
}

// ---- "An Optimization": behind the camera ----------------------------------------------------

TEST(BehindCamera, PointInFrontIsKept) {
  EXPECT_TRUE(pointInFront({0, 0, 0.5}, {0, 0, 0}, {0, 0, 1}));
}

TEST(BehindCamera, PointBehindIsCulled) {
  EXPECT_FALSE(pointInFront({0, 0, -0.5}, {0, 0, 0}, {0, 0, 1}));
}

TEST(BehindCamera, PointExactlyOnThePlaneIsCulled) {
  EXPECT_FALSE(pointInFront({5, -3, 0}, {0, 0, 0}, {0, 0, 1}));
  EXPECT_FALSE(pointInFront({5, -3, 2}, {0, 0, 0}, {0, 0, 1}, 2.0));  // d == t
}

TEST(BehindCamera, NearDistanceCullsCloserPoints) {
  EXPECT_FALSE(pointInFront({0, 0, 0.5}, {0, 0, 0}, {0, 0, 1}, 1.0));
  EXPECT_TRUE(pointInFront({0, 0, 1.5}, {0, 0, 0}, {0, 0, 1}, 1.0));
}

TEST(BehindCamera, NaNAndInfPointsAreCulled) {
  EXPECT_FALSE(pointInFront({kNaN, 0, 1}, {0, 0, 0}, {0, 0, 1}));
  EXPECT_FALSE(pointInFront({0, 0, kNaN}, {0, 0, 0}, {0, 0, 1}));
  // inf along Out is "in front" (d = inf > 0); inf across Out gives 0*inf = NaN: culled.
  EXPECT_FALSE(pointInFront({kInf, 0, 1}, {0, 0, 0}, {0, 0, 1}));
}

TEST(BehindCamera, SignedDistanceUsesTheEyeNotTr) {
  // The article's typo: T14..T34 in the cull formula are the eye, not the entries of T(-eye).
  const Camera c = articleCameraPitched();
  const glm::dvec3 p(3, 1, -2);
  const glm::dvec4 pView = transformOf(c) * glm::dvec4(p, 1);
  EXPECT_NEAR(signedDistance(p, c.eye, out(c.R)), pView.z, kTol);
}

TEST(BehindCamera, SphereStraddlingThePlaneIsKept) {
  EXPECT_TRUE(sphereInFront({0, 0, -0.5}, 1.0, {0, 0, 0}, {0, 0, 1}));
}

TEST(BehindCamera, SphereFullyBehindIsCulled) {
  EXPECT_FALSE(sphereInFront({0, 0, -2.0}, 1.0, {0, 0, 0}, {0, 0, 1}));
}

TEST(BehindCamera, SphereTouchingThePlaneFromBehindIsCulled) {
  EXPECT_FALSE(sphereInFront({0, 0, -1.0}, 1.0, {0, 0, 0}, {0, 0, 1}));  // d == t - r
}

TEST(BehindCamera, NaNSphereIsCulled) {
  EXPECT_FALSE(sphereInFront({0, 0, kNaN}, 1.0, {0, 0, 0}, {0, 0, 1}));
  EXPECT_FALSE(sphereInFront({0, 0, 1}, kNaN, {0, 0, 0}, {0, 0, 1}));
}

// ---- round-off drift -------------------------------------------------------------------------

TEST(Drift, MillionSmallRotationsStayOrthonormalAndRepairBoundsTheDrift) {
  // "as long as you occasionally correct for round-off error, you will always have a rotation
  // matrix": the same seeded sequence of yaw/pitch/roll applied with repair every 100 rotations
  // and with none.
  const auto start = std::chrono::steady_clock::now();
  Camera repaired = articleCamera(), unrepaired = articleCamera();
  repaired.reorthonormalizeEvery = 100;
  unrepaired.reorthonormalizeEvery = 0;
  std::mt19937_64 rng(1000000);
  std::uniform_real_distribution<double> angle(-1e-3, 1e-3);
  std::uniform_int_distribution<int> kind(0, 2);
  double worstRepaired = 0.0;
  for (int i = 0; i < 1000000; ++i) {
    const double a = angle(rng);
    const int k = kind(rng);
    void (*const move)(Camera&, double) = k == 0 ? yaw : (k == 1 ? pitch : roll);
    move(repaired, a);
    move(unrepaired, a);
    if (i % 97 == 0) worstRepaired = std::max(worstRepaired, worstError(checkRotation(repaired.R)));
  }
  const RotationCheck finalRepaired = checkRotation(repaired.R, 1e-6);
  const RotationCheck finalUnrepaired = checkRotation(unrepaired.R, 1e-6);
  worstRepaired = std::max(worstRepaired, worstError(finalRepaired));
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  std::printf(
      "drift after 1e6 rotations of |angle| <= 1e-3 rad: repaired every 100: worst %.3g (final "
      "%.3g); never repaired: final %.3g (norm %.3g, dot %.3g, det-1 %.3g); %.0f ms\n",
      worstRepaired, worstError(finalRepaired), worstError(finalUnrepaired),
      finalUnrepaired.maxNormError, finalUnrepaired.maxDot, finalUnrepaired.det - 1.0, ms);
  RecordProperty("drift_repaired_worst", std::to_string(worstRepaired));
  RecordProperty("drift_unrepaired_final", std::to_string(worstError(finalUnrepaired)));

  EXPECT_TRUE(finalRepaired.ok);
  EXPECT_LT(worstRepaired, 1e-6);
  EXPECT_TRUE(std::isfinite(worstError(finalUnrepaired)));
  // Unrepaired, round-off random-walks for 1e6 steps (~sqrt(n) eps); repaired, for at most 100.
  EXPECT_LT(worstError(finalRepaired), worstError(finalUnrepaired));
}

// ---- Move (math/move.h): one type for the command-line moves and the camera path ----------

TEST(Move, RotationsAreGivenInDegreesAndAppliedInRadians) {
  const Move m = moveFrom(Move::Yaw, 90.0);
  EXPECT_EQ(m.amount, glm::radians(90.0));
  EXPECT_EQ(m.given, 90.0);
  Camera viaMove = makeCamera({0, 0, 0}, {0, 0, 1});
  Camera direct = viaMove;
  applyMove(viaMove, m);
  yaw(direct, glm::radians(90.0));
  EXPECT_EQ(viaMove.R, direct.R);
}

TEST(Move, MotionsAreUnits) {
  const Move m = moveFrom(Move::Rise, -2.5);
  EXPECT_EQ(m.amount, -2.5);
  Camera c = makeCamera({0, 0, 0}, {0, 0, 1});
  applyMove(c, m);
  EXPECT_EQ(c.eye, glm::dvec3(0, -2.5, 0));
}

TEST(Move, DescribeEchoesTheNumberAsGiven) {
  EXPECT_EQ(describe(moveFrom(Move::Pitch, 45)), "pitch +45\u00b0");
  EXPECT_EQ(describe(moveFrom(Move::Forward, -2)), "forward -2");
  EXPECT_EQ(describe(moveFrom(Move::Roll, -0.0)), "roll +0\u00b0");
  EXPECT_EQ(describe(moveFrom(Move::Yaw, 0.1234567891)), "yaw +0.123456789\u00b0");
}

}  // namespace
}  // namespace lookout

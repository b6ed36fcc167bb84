// One relative move of the camera, as the command line (--yaw ... --rise) and a camera path
// (yaw ... rise) give it: the article's "Relative Rotation" (yaw, pitch, roll) and "Relative
// Motion" (forward, strafe, rise). One type and one applyMove, so the two cannot drift apart.
#pragma once

#include "math/camera.h"

#include <string>

namespace lookout {

struct Move {
  enum Kind { Yaw, Pitch, Roll, Forward, Strafe, Rise } kind = Yaw;
  double amount = 0;  // radians (Yaw, Pitch, Roll) or units (Forward, Strafe, Rise)
  // The number as the user wrote it (degrees for a rotation), for describe(): printing
  // degrees(amount) back could differ from the input in its last digit.
  double given = 0;
};
inline constexpr int kMoveKinds = 6;

inline bool isRotation(Move::Kind kind) {
  return kind <= Move::Roll;
}

// A move from the user's number: degrees for a rotation (the CLI edge converts here), units for
// a motion.
Move moveFrom(Move::Kind kind, double given);

// Applies the move with yaw/pitch/roll/moveForward/strafe/rise (math/camera.h); throws MathError
// for a non-finite amount or an eye that overflows.
void applyMove(Camera& c, const Move& m);

// "yaw", "pitch", ...: the path command and the option without its dashes.
const char* moveName(Move::Kind kind);

// "pitch +45°", "forward -2" (no "-0").
std::string describe(const Move& m);

}  // namespace lookout

#include "math/move.h"

#include <cstdio>

namespace lookout {

Move moveFrom(Move::Kind kind, double given) {
  // glm::radians, as both callers always used: another rounding of D * pi / 180 would move the
  // camera by an ulp and change images.
  return {kind, isRotation(kind) ? glm::radians(given) : given, given};
}

void applyMove(Camera& c, const Move& m) {
  switch (m.kind) {
    case Move::Yaw:
      yaw(c, m.amount);
      break;
    case Move::Pitch:
      pitch(c, m.amount);
      break;
    case Move::Roll:
      roll(c, m.amount);
      break;
    case Move::Forward:
      moveForward(c, m.amount);
      break;
    case Move::Strafe:
      strafe(c, m.amount);
      break;
    case Move::Rise:
      rise(c, m.amount);
      break;
  }
}

const char* moveName(Move::Kind kind) {
  static const char* const names[kMoveKinds] = {"yaw",     "pitch",  "roll",
                                                "forward", "strafe", "rise"};
  return names[kind];
}

std::string describe(const Move& m) {
  char buf[64];
  const double given = m.given == 0 ? 0.0 : m.given;  // no "-0"
  std::snprintf(buf, sizeof buf, "%s %+.9g%s", moveName(m.kind), given,
                isRotation(m.kind) ? "\u00b0" : "");
  return buf;
}

}  // namespace lookout

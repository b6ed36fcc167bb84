// π and degrees: the API takes radians everywhere; degrees exist only at the CLI edge.
#pragma once

namespace lookout {

inline constexpr double kPi = 3.14159265358979323846;
constexpr double radians(double degrees) {
  return degrees * kPi / 180.0;
}

}  // namespace lookout

// What a cull removed and why, added up over every segment (GPU) or point (CPU reference).
#pragma once

#include <cstdint>

namespace lookout {

struct CullStats {
  uint64_t pointsIn = 0;
  uint64_t kept = 0;
  uint64_t culled = 0;        // pointsIn - kept: the sum of the four reasons below
  uint64_t nonFinite = 0;     // a NaN or Inf coordinate
  uint64_t behind = 0;        // d <= t: behind the camera (or nearer than t)
  uint64_t beyondFar = 0;     // frustum mode: d >= far
  uint64_t outsideSides = 0;  // frustum mode: outside a side plane
  bool operator==(const CullStats&) const = default;
  // The counts of a file culled chunk by chunk add up to the whole file's.
  CullStats& operator+=(const CullStats& o) {
    pointsIn += o.pointsIn;
    kept += o.kept;
    culled += o.culled;
    nonFinite += o.nonFinite;
    behind += o.behind;
    beyondFar += o.beyondFar;
    outsideSides += o.outsideSides;
    return *this;
  }
};

}  // namespace lookout

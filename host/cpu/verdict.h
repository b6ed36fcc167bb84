// Why the CPU reference culls a point or an object, or that it keeps it: one vocabulary for both
// (cpu::classify in cull.h, cpu::classifyObject in cull_objects.h), with the values of the
// shaders' verdict codes (shared.h: gpu::kKept, gpu::kRemoved*).
#pragma once

#include "shared.h"

#include <cstdint>

namespace lookout::cpu {

enum class Verdict : uint32_t {
  Kept = gpu::kKept,
  NonFinite = gpu::kRemovedNonFinite,        // a NaN or Inf coordinate (objects: or radius)
  Behind = gpu::kRemovedBehind,              // d <= t (objects: d <= t - r)
  BeyondFar = gpu::kRemovedBeyondFar,        // frustum mode: beyond the far plane
  OutsideSides = gpu::kRemovedOutsideSides,  // frustum mode: outside a side plane
};

// "kept", "non-finite", "behind", "beyond far", "outside the sides": what reports and traces print.
inline const char* verdictName(Verdict v) {
  switch (v) {
    case Verdict::Kept:
      return "kept";
    case Verdict::NonFinite:
      return "non-finite";
    case Verdict::Behind:
      return "behind";
    case Verdict::BeyondFar:
      return "beyond far";
    case Verdict::OutsideSides:
      return "outside the sides";
  }
  return "?";
}

}  // namespace lookout::cpu

// What the commands print about a cull: one format for render, cull, verify and bench.
#pragma once

#include "cull/cull_settings.h"
#include "cull/cull_stats.h"
#include "gpu/renderer.h"
#include "io/json_out.h"

#include <cstdio>
#include <string>

namespace lookout::app {

// "points  N in, K kept, C culled (behind B, beyond far F, outside sides S, non-finite X)"
void printCullStats(std::FILE* out, const CullStats& s);
// {"points_in": N, "kept": K, "culled": C, "behind": B, "beyond_far": F, "outside_sides": S,
// "non_finite": X}
io::Json cullStatsJson(const CullStats& s);
// "objects N in, K kept, C culled (P%, the whole sphere outside): B behind the camera, ..."
// (no newline: the callers go on with the draw path)
void printObjectCounts(std::FILE* out, const gpu::ObjectStats& s);
// {"objects_in": N, "kept": K, ...}, the same counts as cullStatsJson's; callers add keys
io::Json objectCountsJson(const gpu::ObjectStats& s);
bool sameObjectCounts(const gpu::ObjectStats& a, const gpu::ObjectStats& b);
// "gpu     cull 1.23 ms  draw ...  (timestamps), N compute invocations"
void printGpuTimes(std::FILE* out, const gpu::FrameResult& f, bool drew);

// Parses "behind" or "frustum"; throws UsageError naming --mode and the value.
CullMode parseCullMode(const std::string& text);

}  // namespace lookout::app

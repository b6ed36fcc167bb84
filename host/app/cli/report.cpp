#include "app/cli/report.h"
#include "app/cli/usage_error.h"

#include "shared.h"

#include <cinttypes>
#include <stdexcept>

namespace lookout::app {

void printCullStats(std::FILE* out, const CullStats& s) {
  const double pct = s.pointsIn ? 100.0 * double(s.culled) / double(s.pointsIn) : 0.0;
  std::fprintf(out,
               "points  %" PRIu64 " in, %" PRIu64 " kept, %" PRIu64 " culled (%.1f%%): %" PRIu64
               " behind the camera",
               s.pointsIn, s.kept, s.culled, pct, s.behind);
  if (s.beyondFar || s.outsideSides)
    std::fprintf(out, ", %" PRIu64 " beyond far, %" PRIu64 " outside the sides", s.beyondFar,
                 s.outsideSides);
  std::fprintf(out, ", %" PRIu64 " non-finite\n", s.nonFinite);
}

io::Json cullStatsJson(const CullStats& s) {
  return {{"points_in", s.pointsIn},   {"kept", s.kept},
          {"culled", s.culled},        {"behind", s.behind},
          {"beyond_far", s.beyondFar}, {"outside_sides", s.outsideSides},
          {"non_finite", s.nonFinite}};
}

void printObjectCounts(std::FILE* out, const gpu::ObjectStats& s) {
  const double pct = s.objectsIn ? 100.0 * double(s.culled) / double(s.objectsIn) : 0.0;
  std::fprintf(out,
               "objects %u in, %u kept, %u culled (%.1f%%, the whole sphere outside): %u behind "
               "the camera",
               s.objectsIn, s.kept, s.culled, pct, s.behind);
  if (s.beyondFar || s.outsideSides)
    std::fprintf(out, ", %u beyond far, %u outside the sides", s.beyondFar, s.outsideSides);
  std::fprintf(out, ", %u non-finite", s.nonFinite);
}

io::Json objectCountsJson(const gpu::ObjectStats& s) {
  return {{"objects_in", s.objectsIn}, {"kept", s.kept},
          {"culled", s.culled},        {"behind", s.behind},
          {"beyond_far", s.beyondFar}, {"outside_sides", s.outsideSides},
          {"non_finite", s.nonFinite}};
}

bool sameObjectCounts(const gpu::ObjectStats& a, const gpu::ObjectStats& b) {
  return a.objectsIn == b.objectsIn && a.kept == b.kept && a.culled == b.culled &&
         a.nonFinite == b.nonFinite && a.behind == b.behind && a.beyondFar == b.beyondFar &&
         a.outsideSides == b.outsideSides;
}

void printGpuTimes(std::FILE* out, const gpu::FrameResult& f, bool drew) {
  if (!f.gpu.valid) return;
  std::fprintf(out, "gpu     cull %.2f ms", f.gpu.cullMs);
  if (drew)
    std::fprintf(out, "  draw %.2f ms%s%s%s", f.gpu.drawMs, *f.raster ? " (" : "", f.raster,
                 *f.raster ? " raster)" : "");
  std::fprintf(out, "  copy %.2f ms (timestamps)", f.gpu.copyMs);
  // Scenes of objects only have no point dispatch to report.
  if (f.chunks > 0)
    std::fprintf(out, "; %u point dispatch%s, %u segments", f.chunks, f.chunks == 1 ? "" : "es",
                 f.segments);
  if (f.computeInvocations)
    std::fprintf(out, ", %" PRIu64 " compute invocations", f.computeInvocations);
  std::fprintf(out, "\n");
}

CullMode parseCullMode(const std::string& text) {
  if (text == "behind") return CullMode::Behind;
  if (text == "frustum") return CullMode::Frustum;
  throw UsageError("--mode: expected behind or frustum, got '" + text + "'");
}

}  // namespace lookout::app

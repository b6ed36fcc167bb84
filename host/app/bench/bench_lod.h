// The level-of-detail rows of `lookout bench` (issue 22 §3), opt-in (--lod-rows: they build two
// indexes): two clouds of the same surface (`gen-points --colors`, binary PLY) of --lod-small and
// --lod-large points, each indexed by this binary (`lookout index`) in a scratch directory
// removed afterwards, then drawn by `lookout render --scene DIR` as subprocesses, 1920x1080,
// from one camera (the small index's fitted one, through --camera-out/--camera):
//   lod_frame_ms_large_over_small  the warm frame time of the large index over the small one's
//                                  (the lod_frame_ms_1e9_over_1e7: the default sizes)
//   lod_frame_ms                   the large index's warm frame (a path's frames after the
//                                  first, their median; a frame is node tests, selection,
//                                  gathering, upload, cull, raster and readback)
//   lod_coverage                   of the pixels the small index lights with --lod off, the share
//                                  the LOD image lights, and the mean colour difference (8-bit
//                                  units, over the three channels) on the pixels both light
#pragma once

#include "io/json_out.h"

#include <cstdint>

namespace lookout::app {

struct LodBenchArgs {
  bool run = false;                // --lod-rows
  uint64_t small = 10'000'000;     // --lod-small: the 1e7
  uint64_t large = 1'000'000'000;  // --lod-large: the 1e9
  int frames = 5;                  // --lod-frames: warm frames timed per round
};

struct LodBench {
  LodBenchArgs args;
  double indexSmallMs = -1, indexLargeMs = -1;  // -1: the run failed
  double smallMs = -1, largeMs = -1;            // warm frame medians
  double largeRssMib = 0;                       // the large path's render, peak RSS
  uint64_t smallDrawn = 0, largeDrawn = 0;      // the points a frame drew
  double coverage = -1, colourDiff = -1;
};

LodBench benchLod(const LodBenchArgs& args);
void printLodBench(const LodBench& b);
// lod_frame_ms_large_over_small, lod_frame_ms, lod_points, lod_drawn_points, lod_coverage,
// lod_colour_diff (null where a run failed).
void addLodJson(io::Json& j, const LodBench& b);

}  // namespace lookout::app

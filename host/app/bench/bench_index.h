// The index row of `lookout bench`: a generated .f32 (`gen-points`, in a scratch directory
// removed afterwards) indexed by this binary as a subprocess (`lookout index`), its points/s
// and peak resident set, beside the same file read once in this process by the point reader
// (the baseline: what any pass over the file costs), and the build's CPU time. Past 2^24 points
// (or a quarter of the available memory) the build is out of core (index/octree_build.h).
#pragma once

#include "io/json_out.h"

#include <cstdint>

namespace lookout::app {

struct IndexBench {
  uint64_t points = 0;
  double indexMs = -1, indexRssMib = 0;  // -1: the run failed
  double readMs = -1;
  double indexCpuS = 0;  // the subprocess's user + system time
};

IndexBench benchIndex(uint64_t points);
void printIndexBench(const IndexBench& b);
// index_mpts_per_s, index_peak_rss_mb, index_over_read, index_cpu_s (null where not measured).
void addIndexJson(io::Json& j, const IndexBench& b);

}  // namespace lookout::app

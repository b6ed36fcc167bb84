// The index row of `lookout bench`: a generated .f32 (`gen-points`, in a scratch directory
// removed afterwards) indexed by this binary as a subprocess (`lookout index`), its points/s
// and peak resident set, beside the same file read once in this process by the point reader
// (the baseline: what any pass over the file costs).
#pragma once

#include "io/json_out.h"

#include <cstdint>

namespace lookout::app {

struct IndexBench {
  uint64_t points = 0;
  double indexMs = -1, indexRssMib = 0;  // -1: the run failed
  double readMs = -1;
};

IndexBench benchIndex(uint64_t points);
void printIndexBench(const IndexBench& b);
// index_mpts_per_s, index_peak_rss_mb, index_over_read (null where not measured).
void addIndexJson(io::Json& j, const IndexBench& b);

}  // namespace lookout::app

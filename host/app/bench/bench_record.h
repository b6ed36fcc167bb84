// The recording row of `lookout bench`: what binding and recording cost on the host per chunk.
// The limits are lowered so that every chunk is one quantum of points (the tests' seams); the
// same points under the device's limits, one chunk, are the baseline: a frame's fixed cost,
// measured in the same run, interleaved: the time of CullPass::record, and of re-planning the
// chunks (Points::setLimits) with the cull's bind to them.
#pragma once

#include "io/json_out.h"
#include "vk/context.h"

#include <cstdint>

namespace lookout::app {

struct RecordBench {
  uint32_t chunks = 0;
  int rounds = 0;
  // Medians, microseconds: recording the cull of `chunks` chunks and of one.
  double cullUs = 0, cullOneUs = 0;
  double bindUs = 0;  // setLimits to `chunks` chunks
  double cullPerChunkUs() const;
};

RecordBench benchRecord(const gpu::Context& ctx, uint32_t chunks, int rounds);
void printRecordBench(const RecordBench& b);
// record_* keys.
void addRecordJson(io::Json& j, const RecordBench& b);

}  // namespace lookout::app

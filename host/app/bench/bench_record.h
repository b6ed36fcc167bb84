// The recording row of `lookout bench`: what binding and recording cost on the host per chunk.
// The limits are lowered so that every chunk is one quantum of points (the tests' seams); the
// same points under the device's limits, one chunk, are the baseline: a frame's fixed cost,
// measured in the same run, interleaved. Two frames: the point cull alone (CullPass::record into
// a command buffer that is never submitted) and a whole small frame of the pipeline rasterizer
// (render()'s host time outside its fence wait); and the rebinding of every pass to the chunks
// (setLimits).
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
  // A 32x32 frame's host time outside the fence wait, `chunks` chunks and one.
  double frameUs = 0, frameOneUs = 0;
  double bindUs = 0;  // setLimits to `chunks` chunks
  double cullPerChunkUs() const;
  double framePerChunkUs() const;
};

RecordBench benchRecord(const gpu::Context& ctx, uint32_t chunks, int rounds);
void printRecordBench(const RecordBench& b);
// record_* keys.
void addRecordJson(io::Json& j, const RecordBench& b);

}  // namespace lookout::app

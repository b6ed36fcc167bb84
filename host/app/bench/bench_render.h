// The render rows of `lookout bench`, on issue 9's scene (app/bench/bench_scene.h: 1M points
// uniform in the article camera's frustum, 1920x1080, point size 1): per rasterizer (pipeline,
// compute, compute32), frames/s and the stages' times, in interleaved rounds; and the end-to-end
// frames/s of a camera path writing PNGs through io::PngQueue as `lookout render --path` does,
// pipeline against compute in alternating sequences.
#pragma once

#include "io/json_out.h"
#include "vk/context.h"

#include <cstdint>
#include <string>
#include <vector>

namespace lookout::app {

struct RenderBenchArgs {
  uint64_t points = 1000000;
  int frames = 5;  // timed rounds of the rows (each round: one frame of every rasterizer)
  uint32_t width = 1920, height = 1080;
  int sequenceFrames = 60;
  int sequenceRounds = 2;  // sequences of each rasterizer
  bool rows = true, sequences = true;
};

// One rasterizer's frame: medians over the rounds.
struct RasterRow {
  std::string raster;                           // what the frames report they ran
  double frameMs = 0;                           // submit to fence: cull + raster + copy
  double cullMs = 0, rasterMs = 0, copyMs = 0;  // GPU timestamps
  double pngMs = 0;                             // io::writePng of the frame (encode + write), host
  double fps() const { return frameMs > 0 ? 1000.0 / frameMs : 0; }
};

// A rasterizer's sequences: frames / (first render to the last PNG written), each sequence.
struct SequenceRow {
  std::string raster;
  std::vector<double> fps;  // in the order run
  double fpsMedian = 0;
};

struct RenderBench {
  RenderBenchArgs args;
  std::string autoRaster;              // what --raster auto draws with here
  std::string computeSkipped;          // why the 64-bit compute rows are missing; "" when present
  std::vector<RasterRow> rows;         // pipeline, compute, compute32
  std::vector<SequenceRow> sequences;  // pipeline, then compute (compute32 without int64)
  std::vector<uint64_t> differingPixels;  // per row: pixels unlike the pipeline's image
  const RasterRow* row(const std::string& raster) const;  // null when not measured
  // Raster-stage time of the pipeline over that of `raster`: > 1 when `raster` is faster. 0 when
  // either row is missing.
  double rasterOverPipeline(const std::string& raster) const;
  double sequenceComputeOverPipeline() const;  // frames/s of compute over pipeline; 0 if missing
};

// The rows and sequences of `args` on `ctx` (the sequences' PNGs go to a temp directory that is
// removed afterwards). Throws std::runtime_error when the cull does not keep every point (the
// scene would not be the one the rows are stated for) or a frame reports another rasterizer.
RenderBench benchRender(const gpu::Context& ctx, const RenderBenchArgs& args);
void printRenderBench(const RenderBench& r);
// The rows under "rasters", the sequences under "sequence", and the row `auto` picks under
// fps, frame_ms_median, gpu_cull_ms, gpu_draw_ms, gpu_copy_ms, png_ms (the keys of old).
io::Json renderBenchJson(const RenderBench& r);

}  // namespace lookout::app

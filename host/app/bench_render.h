// The render rows of `lookout bench`: frames per second and per-stage times of a point frame
// (1M points at 1920x1080 by default), start-up cold vs. with the pipeline cache and Mesa's
// shader cache warm, and the end-to-end time of the default `lookout` run.
#pragma once

#include "app/gpu_session.h"
#include "io/json_out.h"

#include <cstdint>
#include <string>

namespace lookout::app {

struct RenderBenchArgs {
  uint64_t points = 1000000;
  int frames = 5;
  uint32_t width = 1920, height = 1080;
};

struct RenderBench {
  uint64_t points = 0;
  uint32_t width = 0, height = 0;
  int frames = 0;
  double frameMsMedian = 0;                   // submit to fence: cull + draw + copy
  double cullMs = 0, drawMs = 0, copyMs = 0;  // GPU timestamps, medians
  double pngMs = 0;                           // libpng level 1, median
  double startupColdMs = 0;                   // context + pipelines + first frame, empty caches
  double startupCachedMs = 0;                 // the same again, caches as the cold run left them
  double startupPipelineCacheOnlyMs = 0;      // lookout's pipeline cache warm, Mesa's emptied
  double defaultRunMs = 0;                    // `lookout` with no arguments, wall time, median of 3
  double fps() const { return frameMsMedian > 0 ? 1000.0 / frameMsMedian : 0; }
};

RenderBench benchRender(const RenderBenchArgs& args, const DeviceArgs& device);
void printRenderBench(const RenderBench& r);
io::Json renderBenchJson(const RenderBench& r);

}  // namespace lookout::app

// `lookout bench --soak N`: N frames of the default scene along a camera path (the article's
// camera turning by 0.12 degrees a frame, as the report had it), rendered and read back as
// `render --path` does, with no PNG written; the process's resident memory and the Vulkan objects
// lookout owns, sampled after the first frame and along the way. Memory that grows with the
// frame count, or an object count that changes, is a leak.
#pragma once

#include "app/cli/gpu_session.h"
#include "io/json_out.h"

#include <cstdint>
#include <vector>

namespace lookout::app {

struct SoakSample {
  uint64_t frame = 0;     // frames rendered when sampled
  double rssMb = 0;       // resident set size, MiB (/proc/self/statm)
  int64_t vkObjects = 0;  // gpu::liveVulkanObjects()
};

struct SoakResult {
  uint32_t width = 0, height = 0;
  bool touched = false;             // device memory made resident at allocation (a CPU device)
  std::vector<SoakSample> warmup;   // after the warm-up's first frame and its last
  std::vector<SoakSample> samples;  // after frame 1, every tenth of the run, after the last
  double growthMb() const { return samples.back().rssMb - samples.front().rssMb; }
};

// Frames rendered before frame 1, along the same path. Within its first few dozen frames,
// llvmpipe's large per-frame blocks (freed each frame, kept by lookout's malloc thresholds)
// reach their high-water mark once, when two of them happen to be live together: a one-time
// step of ~24 MiB at 320x240 at a frame that varies with timing (docs/performance.md, the
// soak). The warm-up's RSS is reported; the growth is measured from frame 1 after it.
inline constexpr uint64_t kSoakWarmupFrames = 100;

// Issue 13's target: RSS growth from frame 1 under 5 MB over 10,000 frames, in MiB.
inline constexpr double kSoakTargetMib = 5e6 / (1024.0 * 1024.0);

SoakResult benchSoak(const DeviceArgs& device, uint64_t frames, uint32_t width, uint32_t height);
void printSoak(const SoakResult& r);
io::Json soakJson(const SoakResult& r);

}  // namespace lookout::app

// `lookout bench --soak N`: N frames of the default scene along a camera path (the article's
// camera turning by 0.12 degrees a frame, as the report had it), rendered and read back as
// `render --path` does, with no PNG written; the process's resident memory and the Vulkan objects
// lookout owns, sampled after the first frame and along the way. Memory that grows with the
// frame count, or an object count that changes, is a leak.
#pragma once

#include "app/gpu_session.h"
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
  std::vector<SoakSample> samples;  // after frame 1, every tenth of the run, after the last
  double growthMb() const { return samples.back().rssMb - samples.front().rssMb; }
  // From the first sample after one whole turn (3000 frames of 0.12 degrees) to the last: the
  // first turn raises high-water marks (memory the driver and malloc keep for the busiest view
  // seen so far), what comes after is growth per frame. Null when the run is shorter.
  const SoakSample* afterTurn() const;
};

inline constexpr uint64_t kSoakTurnFrames = 3000;  // 360 / 0.12

SoakResult benchSoak(const DeviceArgs& device, uint64_t frames, uint32_t width, uint32_t height);
void printSoak(const SoakResult& r);
io::Json soakJson(const SoakResult& r);

}  // namespace lookout::app

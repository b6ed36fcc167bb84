// Running a frame: its passes recorded in order into the submitter's command buffer, one
// submission, a finite wait on the fence, then each pass collects its results. The GPU times of
// the stages come from a FrameClock whose marks are passes in the list.
#pragma once

#include "gpu/pass.h"
#include "vk/owned.h"
#include "vk/resources.h"

#include <cstdint>
#include <initializer_list>
#include <vector>

namespace lookout::gpu {

// The passes of one frame, in order; a null entry (a layer the frame does not have) is skipped.
class Frame {
 public:
  Frame(std::initializer_list<Pass*> passes);
  // Records, submits, waits, collects; returns the host wall time from submission to the fence.
  double run(Submitter& submitter) const;

 private:
  std::vector<Pass*> passes_;
};

// GPU time of a frame's stages from timestamp queries: frame start, after the culls, after the
// draws, after the copies back.
struct GpuTimes {
  bool valid = false;  // false when the queue has no timestamps
  double cullMs = 0, drawMs = 0, copyMs = 0;
};

class FrameClock {
 public:
  explicit FrameClock(const Context& ctx);
  // The timestamp passes, to put in a frame: start (which also resets the queries), after the
  // culls (compute), after the draws (graphics), after the copies.
  Pass* start() { return &marks_[0]; }
  Pass* afterCull() { return &marks_[1]; }
  Pass* afterDraw() { return &marks_[2]; }
  Pass* afterCopies() { return &marks_[3]; }
  // After the fence of a frame that had all four; invalid when the queue has no timestamps.
  GpuTimes times() const;

 private:
  struct Mark : Pass {
    const FrameClock* clock = nullptr;
    uint32_t index = 0;
    VkPipelineStageFlags2 stage = 0;
    void record(VkCommandBuffer cmd) override;
    const char* label() const override { return nullptr; }  // a timestamp, no commands of note
  };
  const Context& ctx_;
  vk::QueryPool pool_;  // null when the queue has no timestamps
  Mark marks_[4];
};

// The compute invocations of the passes recorded between begin() and end(), when the device has
// pipeline statistics queries (else nothing is recorded and count() is 0).
class InvocationCounter {
 public:
  explicit InvocationCounter(const Context& ctx);
  void begin(VkCommandBuffer cmd) const;  // resets and begins the query
  void end(VkCommandBuffer cmd) const;
  uint64_t count() const;  // after the fence

 private:
  const Context& ctx_;
  vk::QueryPool pool_;
};

}  // namespace lookout::gpu

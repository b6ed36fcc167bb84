// A frame is a short list of passes recorded in order into one command buffer and submitted
// once (gpu/frame.h). Each pass records its own commands with the barriers its own reads and
// writes need, and after the frame's fence reads back what it produced. A pass's per-frame
// inputs are set on it before the frame runs.
#pragma once

#include <vulkan/vulkan.h>

namespace lookout::gpu {

class Pass {
 public:
  virtual ~Pass() = default;
  virtual void record(VkCommandBuffer cmd) = 0;
  virtual void collect() {}  // after the frame's fence: read what the GPU wrote
  // What a capture (RenderDoc) and a validation message call the pass's commands: Frame::run
  // puts them in a debug label of this name when VK_EXT_debug_utils is on; null: no label.
  virtual const char* label() const = 0;
};

}  // namespace lookout::gpu

// The CPU reference of the compute rasterizer (shaders/raster_common.glsl and its kernels): the
// same projection computed term by term in float (this file is built with -ffp-contract=off; the
// shader's are `precise`), the same clipping and coverage rule, and the same word per pixel: the
// nearest point's depth bits and, of equal depths, the lowest payload (its view z's bits). So the
// GPU's words can be compared with it exactly (`lookout verify --raster`, tests/raster_test.cpp).
#pragma once

#include "shared.h"

#include <cstdint>
#include <span>
#include <vector>

namespace lookout::cpu {

struct RasterInput {
  // The cull's output as CullOutput gathers it: the survivors in segment order and the DrawCmds
  // they came from (survivor slot = firstVertex + k).
  std::span<const glm::vec4> survivors;
  std::span<const gpu::DrawCmd> drawCmds;
  // With colours (RGBA8 per input point) the payload is the survivor's colour, opaque, found by
  // its input index (CullOutput::indices, one per gathered survivor); else its view z's bits.
  std::span<const uint32_t> colors;
  std::span<const uint32_t> survivorIndices;
  glm::mat4 projection{1.0f};
  float pointSize = 1.0f;  // as the GPU uses it (clamped to the device's range)
  uint32_t width = 0, height = 0;
  float subpixels = 256.0f;  // 2^subPixelPrecisionBits of the device
  bool clipXY = true;        // the device clips points at the view volume's sides too
};

// One uvec2 per pixel, row 0 at the top: x = payload (the point's colour or its view z bits),
// y = depth bits; kRasterEmpty in both where no point landed.
std::vector<glm::uvec2> rasterize(const RasterInput& input);

// The pixels one view-space point covers, as the shader decides: false when it is clipped.
struct PixelRange {
  int x0, y0, x1, y1;  // inclusive, clamped to the image
  uint32_t depthBits;
};
bool splatOf(const glm::vec4& v, const RasterInput& input, PixelRange& range);

}  // namespace lookout::cpu

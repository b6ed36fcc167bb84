// Drawing into an RGBA8 image on the host after the readback (row 0 at the top, R in the low
// byte, the bytes the GPU wrote): flat colours, no blending but a darkened backing, so a test
// can look for the exact colour drawn. What the observer's legend (scene/observer_legend.h) is
// drawn with.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <span>

namespace lookout::io {

struct RgbaImage {
  std::span<uint8_t> pixels;  // width * height * 4 bytes at least
  uint32_t width, height;
};

// Sets the pixels of [x0, x1) x [y0, y1) (clipped to the image) to `rgba`.
void fillRect(RgbaImage image, int x0, int y0, int x1, int y1, uint32_t rgba);
// Scales the colour of the pixels of [x0, x1) x [y0, y1) (clipped) by `keep` in 0..1.
void darkenRect(RgbaImage image, int x0, int y0, int x1, int y1, double keep);
// Sets every pixel whose centre is within width / 2 of the segment a-b (pixel coordinates, x
// right, y down; a pixel's centre at +0.5) to `rgba`.
void drawSegment(RgbaImage image, glm::dvec2 a, glm::dvec2 b, double width, uint32_t rgba);

}  // namespace lookout::io

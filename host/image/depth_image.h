// The camera's final depth (gpu/pixel_readback.h) as distances along Out, and the 16-bit image
// --depth-out writes of them (docs/conventions.md, "Depth and index images").
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace lookout::image {

// View z (the distance along Out) of every pixel from its depth texel, by inverting the
// projection's depth row (clip z and w are affine in view z for a perspective and an
// orthographic projection alike); NaN where the depth is the clear value 1 (nothing drawn).
// `unorm24`: X8_D24 texels (the depth in the low 24 bits), else D32_SFLOAT bits.
std::vector<float> viewDepths(std::span<const uint32_t> texels, bool unorm24,
                              const glm::mat4& projection);

// --depth-out's values: 0 where nothing was drawn, else 1..65535 linear in view z between the
// nearest and the farthest drawn pixel of the frame:
//   z = near + (v - 1) * (far - near) / 65534
// (all drawn pixels at one depth: near = far, every v 1).
struct DepthImage {
  std::vector<uint16_t> values;
  double nearZ = 0, farZ = 0;  // 0, 0 when nothing was drawn
  uint64_t drawn = 0;
};
DepthImage quantizeDepths(std::span<const float> viewZ);
double depthOfValue(uint16_t v, double nearZ, double farZ);  // the formula above; NaN for 0

// A float's shortest decimal text that reads back as the same float.
std::string shortest(double v);
// The mapping in words, for the PNG's tEXt chunk and the printed line.
std::string depthMappingText(double nearZ, double farZ);

}  // namespace lookout::image

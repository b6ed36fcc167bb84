// Linear to sRGB on the host, as shaders/srgb.glsl does it on the device: for the values the host
// hands a target directly (the background a target is cleared to, the compute resolve's empty
// pixels), so they are the bytes a shader would have written.
#pragma once

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace lookout::gpu {

inline float encodeSrgb(float linear) {
  const float c = std::clamp(linear, 0.0f, 1.0f);
  return c > 0.0031308f ? 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f : c * 12.92f;
}

// RGBA8 with R in the low byte, as GLSL's packUnorm4x8(encodeSrgb(c)); alpha is not encoded.
inline uint32_t packSrgb(const glm::vec4& linear) {
  const auto byte = [](float v) {
    return uint32_t(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
  };
  return byte(encodeSrgb(linear.r)) | byte(encodeSrgb(linear.g)) << 8 |
         byte(encodeSrgb(linear.b)) << 16 | byte(linear.a) << 24;
}

// The same bytes as the float a UNORM8 clear value needs to store them exactly.
inline glm::vec4 unpackUnorm8(uint32_t rgba) {
  return glm::vec4(rgba & 0xff, rgba >> 8 & 0xff, rgba >> 16 & 0xff, rgba >> 24) / 255.0f;
}

}  // namespace lookout::gpu

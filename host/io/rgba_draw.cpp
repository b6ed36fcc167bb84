#include "io/rgba_draw.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

namespace lookout::io {

namespace {

void check(const RgbaImage& image) {
  if (image.pixels.size() < size_t(image.width) * image.height * 4)
    throw std::invalid_argument("rgba_draw: expected a " + std::to_string(image.width) + "x" +
                                std::to_string(image.height) + " RGBA image, got " +
                                std::to_string(image.pixels.size()) + " bytes");
}

// [x0, x1) x [y0, y1) clipped to the image; false when nothing is left.
bool clip(const RgbaImage& image, int& x0, int& y0, int& x1, int& y1) {
  x0 = std::max(x0, 0);
  y0 = std::max(y0, 0);
  x1 = std::min(x1, int(image.width));
  y1 = std::min(y1, int(image.height));
  return x0 < x1 && y0 < y1;
}

void put(const RgbaImage& image, int x, int y, uint32_t rgba) {
  uint8_t* p = image.pixels.data() + (size_t(y) * image.width + size_t(x)) * 4;
  for (int c = 0; c < 4; ++c) p[c] = uint8_t(rgba >> (8 * c));
}

}  // namespace

void fillRect(RgbaImage image, int x0, int y0, int x1, int y1, uint32_t rgba) {
  check(image);
  if (!clip(image, x0, y0, x1, y1)) return;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) put(image, x, y, rgba);
}

void darkenRect(RgbaImage image, int x0, int y0, int x1, int y1, double keep) {
  check(image);
  if (!clip(image, x0, y0, x1, y1)) return;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      uint8_t* p = image.pixels.data() + (size_t(y) * image.width + size_t(x)) * 4;
      for (int c = 0; c < 3; ++c) p[c] = uint8_t(std::lround(p[c] * keep));
    }
}

void drawSegment(RgbaImage image, glm::dvec2 a, glm::dvec2 b, double width, uint32_t rgba) {
  check(image);
  const double half = 0.5 * width;
  int x0 = int(std::floor(std::min(a.x, b.x) - half)),
      y0 = int(std::floor(std::min(a.y, b.y) - half));
  int x1 = int(std::ceil(std::max(a.x, b.x) + half)) + 1,
      y1 = int(std::ceil(std::max(a.y, b.y) + half)) + 1;
  if (!clip(image, x0, y0, x1, y1)) return;
  const glm::dvec2 d = b - a;
  const double length2 = glm::dot(d, d);
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      const glm::dvec2 p(x + 0.5, y + 0.5);
      const double t = length2 > 0 ? std::clamp(glm::dot(p - a, d) / length2, 0.0, 1.0) : 0.0;
      if (glm::length(p - (a + t * d)) <= half) put(image, x, y, rgba);
    }
}

}  // namespace lookout::io

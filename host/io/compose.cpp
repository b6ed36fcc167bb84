#include "io/compose.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace lookout::io {

void sideBySide(std::span<const uint8_t> left, std::span<const uint8_t> right, uint32_t width,
                uint32_t height, std::vector<uint8_t>& out) {
  const size_t row = size_t(width) * 4;
  if (left.size() < row * height || right.size() < row * height)
    throw std::invalid_argument("sideBySide: expected two " + std::to_string(width) + "x" +
                                std::to_string(height) + " RGBA images, got " +
                                std::to_string(left.size()) + " and " +
                                std::to_string(right.size()) + " bytes");
  out.resize(2 * row * height);
  for (size_t y = 0; y < height; ++y) {
    std::copy_n(left.data() + y * row, row, out.data() + 2 * y * row);
    std::copy_n(right.data() + y * row, row, out.data() + (2 * y + 1) * row);
  }
}

}  // namespace lookout::io

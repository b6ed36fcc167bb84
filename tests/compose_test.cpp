// Image composition on the host (io/compose.h): --observer side-by-side's one image of two.
#include "io/compose.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace lookout::test {
namespace {

// A width x height RGBA image whose every byte is `base` + its index (mod 256).
std::vector<uint8_t> ramp(uint32_t width, uint32_t height, uint8_t base) {
  std::vector<uint8_t> rgba(size_t(width) * height * 4);
  for (size_t i = 0; i < rgba.size(); ++i) rgba[i] = uint8_t(base + i);
  return rgba;
}

TEST(SideBySide, EachRowIsTheLeftRowThenTheRightRow) {
  const uint32_t w = 3, h = 2;
  const std::vector<uint8_t> left = ramp(w, h, 0), right = ramp(w, h, 100);
  std::vector<uint8_t> out;
  io::sideBySide(left, right, w, h, out);
  ASSERT_EQ(out.size(), size_t(2 * w) * h * 4);
  const size_t row = w * 4;
  for (size_t y = 0; y < h; ++y)
    for (size_t x = 0; x < row; ++x) {
      EXPECT_EQ(out[2 * y * row + x], left[y * row + x]) << y << "," << x;
      EXPECT_EQ(out[(2 * y + 1) * row + x], right[y * row + x]) << y << "," << x;
    }
}

TEST(SideBySide, ReusesTheOutputBufferAtTheNewSize) {
  std::vector<uint8_t> out(1000, 7);
  io::sideBySide(ramp(1, 1, 1), ramp(1, 1, 9), 1, 1, out);
  EXPECT_EQ(out, (std::vector<uint8_t>{1, 2, 3, 4, 9, 10, 11, 12}));
}

TEST(SideBySide, EmptyImagesGiveAnEmptyImage) {
  std::vector<uint8_t> out(5);
  io::sideBySide({}, {}, 0, 0, out);
  EXPECT_TRUE(out.empty());
}

TEST(SideBySide, TooFewBytesIsAnError) {
  std::vector<uint8_t> out;
  const std::vector<uint8_t> full = ramp(2, 2, 0), short_(full.begin(), full.end() - 1);
  EXPECT_THROW(io::sideBySide(full, short_, 2, 2, out), std::invalid_argument);
  EXPECT_THROW(io::sideBySide(short_, full, 2, 2, out), std::invalid_argument);
}

}  // namespace
}  // namespace lookout::test

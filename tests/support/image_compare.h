// Test-only image comparison for the golden-image tests: a per-channel tolerance and a budget of
// pixels allowed beyond it, the count and the worst pixel for the failure message, and a diff
// image a person can look at.
#pragma once

#include "io/png_write.h"

#include <array>
#include <cstdint>
#include <string>

namespace lookout::test {

struct CompareResult {
  bool sameSize = false;
  uint64_t failingPixels = 0;  // pixels with any channel differing by more than the tolerance
  int worstDelta = 0;          // the largest per-channel difference anywhere
  uint32_t worstCol = 0, worstRow = 0;
  std::array<uint8_t, 4> worstActual{}, worstGolden{};
  bool passed = false;  // sameSize and failingPixels <= the budget
};

// Compares two RGBA8 images channel by channel (alpha included). A pixel fails when any channel
// differs by more than perChannelTolerance; the images match when at most maxFailingPixels fail.
// Images of different sizes never match.
CompareResult compare(const io::PngImage& actual, const io::PngImage& golden,
                      int perChannelTolerance, uint64_t maxFailingPixels);

// One line for a failure message: the size mismatch, or the count against the budget and the
// worst pixel with both values.
std::string describe(const CompareResult& result, int perChannelTolerance,
                     uint64_t maxFailingPixels);

// Writes a diff PNG: the golden, grey and dimmed to a quarter, with the pixels beyond the
// tolerance in red and those that differ within it in dark yellow. Precondition: same size.
void writeDiff(const std::string& path, const io::PngImage& actual, const io::PngImage& golden,
               int perChannelTolerance);

}  // namespace lookout::test

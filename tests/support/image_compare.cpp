#include "support/image_compare.h"

#include <algorithm>
#include <cstdlib>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace lookout::test {
namespace {

// The largest per-channel difference of pixel i.
int pixelDelta(const io::PngImage& a, const io::PngImage& b, size_t i) {
  int worst = 0;
  for (size_t c = 0; c < 4; ++c)
    worst = std::max(worst, std::abs(int(a.rgba[i * 4 + c]) - int(b.rgba[i * 4 + c])));
  return worst;
}

std::string rgba(const std::array<uint8_t, 4>& p) {
  std::ostringstream s;
  s << "(" << int(p[0]) << "," << int(p[1]) << "," << int(p[2]) << "," << int(p[3]) << ")";
  return s.str();
}

}  // namespace

CompareResult compare(const io::PngImage& actual, const io::PngImage& golden,
                      int perChannelTolerance, uint64_t maxFailingPixels) {
  CompareResult r;
  r.sameSize = actual.width == golden.width && actual.height == golden.height &&
               actual.rgba.size() == size_t(actual.width) * actual.height * 4 &&
               golden.rgba.size() == actual.rgba.size();
  if (!r.sameSize) return r;
  for (uint32_t row = 0; row < actual.height; ++row)
    for (uint32_t col = 0; col < actual.width; ++col) {
      const size_t i = size_t(row) * actual.width + col;
      const int delta = pixelDelta(actual, golden, i);
      if (delta > perChannelTolerance) ++r.failingPixels;
      if (delta > r.worstDelta) {
        r.worstDelta = delta;
        r.worstCol = col;
        r.worstRow = row;
        for (size_t c = 0; c < 4; ++c) {
          r.worstActual[c] = actual.rgba[i * 4 + c];
          r.worstGolden[c] = golden.rgba[i * 4 + c];
        }
      }
    }
  r.passed = r.failingPixels <= maxFailingPixels;
  return r;
}

std::string describe(const CompareResult& r, int perChannelTolerance, uint64_t maxFailingPixels) {
  if (!r.sameSize) return "image sizes differ";
  std::ostringstream s;
  s << r.failingPixels << " pixels differ by more than " << perChannelTolerance
    << " in a channel (budget " << maxFailingPixels << ")";
  if (r.worstDelta > 0)
    s << "; worst: " << r.worstDelta << " at column " << r.worstCol << ", row " << r.worstRow
      << ": actual " << rgba(r.worstActual) << ", golden " << rgba(r.worstGolden);
  return s.str();
}

void writeDiff(const std::string& path, const io::PngImage& actual, const io::PngImage& golden,
               int perChannelTolerance) {
  if (actual.width != golden.width || actual.height != golden.height ||
      actual.rgba.size() != golden.rgba.size())
    throw std::invalid_argument("writeDiff: image sizes differ for '" + path + "'");
  std::vector<uint8_t> out(golden.rgba.size());
  const size_t n = size_t(golden.width) * golden.height;
  for (size_t i = 0; i < n; ++i) {
    const uint8_t* g = &golden.rgba[i * 4];
    uint8_t* o = &out[i * 4];
    const int delta = pixelDelta(actual, golden, i);
    if (delta > perChannelTolerance) {
      o[0] = 255, o[1] = 0, o[2] = 0;
    } else if (delta > 0) {
      o[0] = 128, o[1] = 128, o[2] = 0;
    } else {
      const auto grey = uint8_t((int(g[0]) + int(g[1]) + int(g[2])) / 3 / 4);
      o[0] = o[1] = o[2] = grey;
    }
    o[3] = 255;
  }
  io::writePng(path, out, golden.width, golden.height);
}

}  // namespace lookout::test

#include "image/eye_dome.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace lookout::image {

void eyeDomeLighting(std::span<uint8_t> rgba, std::span<const float> viewZ, uint32_t width,
                     uint32_t height, const EdlParams& params) {
  int dx[8], dy[8];
  for (int k = 0; k < 8; ++k) {
    const double a = k * 3.14159265358979323846 / 4.0;
    dx[k] = int(std::lround(params.radius * std::cos(a)));
    dy[k] = int(std::lround(params.radius * std::sin(a)));
  }
  // log2 z once per pixel; NaN (nothing drawn) stays NaN and compares false below.
  std::vector<float> logZ(viewZ.size());
  for (size_t i = 0; i < viewZ.size(); ++i) logZ[i] = std::log2(std::max(viewZ[i], 1e-30f));
  for (uint32_t y = 0; y < height; ++y) {
    for (uint32_t x = 0; x < width; ++x) {
      const size_t i = size_t(y) * width + x;
      if (std::isnan(viewZ[i])) continue;
      double sum = 0;
      for (int k = 0; k < 8; ++k) {
        const int64_t nx = int64_t(x) + dx[k], ny = int64_t(y) + dy[k];
        if (nx < 0 || ny < 0 || nx >= width || ny >= height) continue;
        const float n = logZ[size_t(ny) * width + size_t(nx)];
        if (n < logZ[i]) sum += logZ[i] - n;
      }
      if (sum == 0) continue;
      const double shade = std::exp(-300.0 * params.strength * (sum / 8.0));
      for (int c = 0; c < 3; ++c) rgba[4 * i + c] = uint8_t(std::lround(rgba[4 * i + c] * shade));
    }
  }
}

}  // namespace lookout::image

#include "image/depth_image.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>

namespace lookout::image {

std::vector<float> viewDepths(std::span<const uint32_t> texels, bool unorm24,
                              const glm::mat4& projection) {
  // depth = (A z + B) / (C z + D) with A, B the clip z row and C, D the clip w row (glm's
  // P[column][row]), so z = (B - depth D) / (depth C - A).
  const double A = projection[2][2], B = projection[3][2];
  const double C = projection[2][3], D = projection[3][3];
  std::vector<float> z(texels.size(), std::numeric_limits<float>::quiet_NaN());
  for (size_t i = 0; i < texels.size(); ++i) {
    double depth;
    if (unorm24) {
      depth = double(texels[i] & 0xFFFFFFu) / 16777215.0;
    } else {
      float f;
      static_assert(sizeof f == sizeof texels[i]);
      std::memcpy(&f, &texels[i], sizeof f);
      depth = f;
    }
    if (!(depth < 1.0)) continue;  // the clear value: nothing drawn
    z[i] = float((B - depth * D) / (depth * C - A));
  }
  return z;
}

DepthImage quantizeDepths(std::span<const float> viewZ) {
  DepthImage d;
  d.values.assign(viewZ.size(), 0);
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const float z : viewZ) {
    if (std::isnan(z)) continue;
    lo = std::min(lo, double(z));
    hi = std::max(hi, double(z));
    ++d.drawn;
  }
  if (d.drawn == 0) return d;
  d.nearZ = lo;
  d.farZ = hi;
  const double scale = hi > lo ? 65534.0 / (hi - lo) : 0.0;
  for (size_t i = 0; i < viewZ.size(); ++i)
    if (!std::isnan(viewZ[i]))
      d.values[i] = uint16_t(1 + std::lround(std::clamp((viewZ[i] - lo) * scale, 0.0, 65534.0)));
  return d;
}

double depthOfValue(uint16_t v, double nearZ, double farZ) {
  if (v == 0) return std::numeric_limits<double>::quiet_NaN();
  return nearZ + double(v - 1) * (farZ - nearZ) / 65534.0;
}

std::string shortest(double v) {
  // near and far are floats (the drawn pixels' z): their shortest text reads back exactly.
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, float(v));
  return std::string(buf, r.ptr);
}

std::string depthMappingText(double nearZ, double farZ) {
  return "z = " + shortest(nearZ) + " + (v - 1) * (" + shortest(farZ) + " - " + shortest(nearZ) +
         ") / 65534 along Out; v = 0: nothing drawn";
}

}  // namespace lookout::image

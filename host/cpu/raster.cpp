#include "cpu/raster.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace lookout::cpu {

namespace {

uint32_t bitsOf(float f) {
  uint32_t u;
  std::memcpy(&u, &f, sizeof(u));
  return u;
}

}  // namespace

bool splatOf(const glm::vec4& v, const RasterInput& in, PixelRange& r) {
  const glm::mat4& P = in.projection;
  // The shader's order, term by term (P[column][row]).
  const float cx = P[0][0] * v.x + P[1][0] * v.y + P[2][0] * v.z + P[3][0];
  const float cy = P[0][1] * v.x + P[1][1] * v.y + P[2][1] * v.z + P[3][1];
  const float cz = P[0][2] * v.x + P[1][2] * v.y + P[2][2] * v.z + P[3][2];
  const float cw = P[0][3] * v.x + P[1][3] * v.y + P[2][3] * v.z + P[3][3];
  if (!(cw > 0.0f) || !(cz >= 0.0f) || !(cz <= cw)) return false;
  if (in.clipXY && (!(std::abs(cx) <= cw) || !(std::abs(cy) <= cw))) return false;
  const float z = cz / cw;
  const float s = in.subpixels;
  const float xf = std::nearbyint((cx / cw * 0.5f + 0.5f) * float(in.width) * s) / s;
  const float yf = std::nearbyint((cy / cw * 0.5f + 0.5f) * float(in.height) * s) / s;
  const float halfSize = in.pointSize * 0.5f;
  const float x0 = std::ceil(xf - halfSize - 0.5f), x1 = std::ceil(xf + halfSize - 0.5f) - 1.0f;
  const float y0 = std::ceil(yf - halfSize - 0.5f), y1 = std::ceil(yf + halfSize - 0.5f) - 1.0f;
  r.x0 = int(std::clamp(x0, 0.0f, float(in.width)));
  r.y0 = int(std::clamp(y0, 0.0f, float(in.height)));
  r.x1 = int(std::clamp(x1, -1.0f, float(in.width) - 1.0f));
  r.y1 = int(std::clamp(y1, -1.0f, float(in.height) - 1.0f));
  r.depthBits = bitsOf(z);
  return true;
}

std::vector<glm::uvec2> rasterize(const RasterInput& in) {
  std::vector<glm::uvec2> words(size_t(in.width) * in.height,
                                glm::uvec2(gpu::kRasterEmpty, gpu::kRasterEmpty));
  size_t next = 0;  // the gathered survivors, segment by segment
  for (const gpu::DrawCmd& cmd : in.drawCmds) {
    for (uint32_t k = 0; k < cmd.vertexCount; ++k, ++next) {
      PixelRange r;
      if (!splatOf(in.survivors[next], in, r)) continue;
      const uint32_t payload = in.colors.empty()
                                   ? bitsOf(in.survivors[next].z)
                                   : in.colors[in.survivorIndices[next]] | 0xFF000000u;
      for (int y = r.y0; y <= r.y1; ++y)
        for (int x = r.x0; x <= r.x1; ++x) {
          glm::uvec2& w = words[size_t(y) * in.width + size_t(x)];
          // The 64-bit word's order: depth first, then payload.
          if (r.depthBits < w.y || (r.depthBits == w.y && payload < w.x))
            w = {payload, r.depthBits};
        }
    }
  }
  return words;
}

}  // namespace lookout::cpu

// What the bench's sections share: a generator that gives the same points on every platform,
// and the median of a section's rounds.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace lookout::app {

// PCG32 (O'Neill, 2014): the same sequence on every platform, unlike std's distributions.
struct Pcg32 {
  uint64_t state = 0x853c49e6748fea9bull;
  explicit Pcg32(uint64_t seed) {
    next();
    state += seed;
    next();
  }
  uint32_t next() {
    const uint64_t old = state;
    state = old * 6364136223846793005ull + 1442695040888963407ull;
    const uint32_t x = uint32_t(((old >> 18u) ^ old) >> 27u);
    const uint32_t rot = uint32_t(old >> 59u);
    return (x >> rot) | (x << ((32 - rot) & 31));
  }
  double unit() { return double(next()) * (1.0 / 4294967296.0); }          // [0, 1)
  float unitFloat() { return float(next() >> 8) * (1.0f / 16777216.0f); }  // [0, 1)
};

// The middle value; of an even count, the mean of the two middle ones; 0 for none.
inline double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

}  // namespace lookout::app

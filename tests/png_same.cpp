// png_same A.png B.png: exit 0 when both decode to the same size and the same RGBA bytes, else 1
// naming the first pixel that differs (tests/consumer_test.cmake).
#include "io/png_write.h"

#include <cstdio>
#include <exception>

int main(int argc, char** argv) {
  if (argc != 3) return 64;
  try {
    const lookout::io::PngImage a = lookout::io::readPng(argv[1]);
    const lookout::io::PngImage b = lookout::io::readPng(argv[2]);
    if (a.width != b.width || a.height != b.height) {
      std::fprintf(stderr, "png_same: %ux%u against %ux%u\n", a.width, a.height, b.width, b.height);
      return 1;
    }
    for (size_t i = 0; i < a.rgba.size(); ++i)
      if (a.rgba[i] != b.rgba[i]) {
        const size_t p = i / 4;
        std::fprintf(stderr, "png_same: pixel (%zu, %zu) channel %zu: %u against %u\n", p % a.width,
                     p / a.width, i % 4, a.rgba[i], b.rgba[i]);
        return 1;
      }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "png_same: %s\n", e.what());
    return 2;
  }
  return 0;
}

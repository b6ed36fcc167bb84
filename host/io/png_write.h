// PNG output through libpng, at zlib level 1 with no filter: about 3x faster than
// stb_image_write for a 1080p frame (docs/performance.md). Written atomically (io/atomic_file.h).
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace lookout::io {

struct PngOptions {
  int zlibLevel = 1;  // 1: fast; the images are mostly background and compress well anyway
};

// rgba: width * height * 4 bytes, row 0 at the top; already sRGB-encoded (the PNG is tagged
// sRGB). Throws std::runtime_error naming the path on failure.
void writePng(const std::string& path, std::span<const uint8_t> rgba, uint32_t width,
              uint32_t height, const PngOptions& options = {});

// Reads an 8-bit RGBA (or RGB, converted) PNG; for tests and golden images.
struct PngImage {
  uint32_t width = 0, height = 0;
  std::vector<uint8_t> rgba;
};
PngImage readPng(const std::string& path);

}  // namespace lookout::io

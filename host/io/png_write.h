// PNG output. The default encoder is libdeflate at level 1 with no filter, writing the chunks
// itself (io/png_encode.cpp): the fastest of the encoders measured on 1080p frames of 1M points
// (docs/performance.md, "PNG encoding"). Written atomically (io/atomic_file.h).
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace lookout::io {

enum class PngEncoder {
  Libdeflate,  // libdeflate's whole-buffer zlib stream, one thread; lookout writes the chunks
  ZlibStrips,  // zlib on `threads` strips of rows joined into one stream (as pigz does)
  Libpng,      // libpng's writer (the encoder before libdeflate; the bench's baseline)
};

struct PngOptions {
  // 1: fast; the images are mostly background and compress well anyway. libdeflate takes 0-12,
  // zlib and libpng 0-9. First, so `{9}` still means level 9.
  int zlibLevel = 1;
  PngEncoder encoder = PngEncoder::Libdeflate;
  int zlibStrategy = 0;   // ZlibStrips and Libpng: zlib.h's Z_* strategy (0: Z_DEFAULT_STRATEGY)
  int libpngFilters = 0;  // Libpng: png.h's PNG_FILTER_* mask (0: PNG_FILTER_NONE); the others
                          // always write filter type 0 (none) on every row
  unsigned threads = 0;   // ZlibStrips: strips compressed at once (0: one per hardware thread)
};

// rgba: width * height * 4 bytes, row 0 at the top; already sRGB-encoded (the PNG is tagged
// sRGB, with gAMA and cHRM for decoders that ignore sRGB). Throws std::runtime_error naming the
// path on failure.
void writePng(const std::string& path, std::span<const uint8_t> rgba, uint32_t width,
              uint32_t height, const PngOptions& options = {});

// The whole PNG file writePng writes, in memory (for the bench and the tests). width and height
// are 1..2^31-1. Throws std::invalid_argument for a bad size, std::runtime_error if the encoder
// fails.
std::vector<uint8_t> encodePng(std::span<const uint8_t> rgba, uint32_t width, uint32_t height,
                               const PngOptions& options = {});

// Reads an 8-bit RGBA (or RGB, converted) PNG; for tests and golden images.
struct PngImage {
  uint32_t width = 0, height = 0;
  std::vector<uint8_t> rgba;
};
PngImage readPng(const std::string& path);
// The same from a PNG file's bytes; `what` names them in the error message.
PngImage decodePng(std::span<const uint8_t> png, const std::string& what = "PNG data");

}  // namespace lookout::io

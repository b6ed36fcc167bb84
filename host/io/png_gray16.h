// A 16-bit greyscale PNG (colour type 0, bit depth 16) with tEXt chunks: --depth-out's image.
// Samples are stored big-endian as the PNG spec (7.1) requires; rows are filter type 0.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace lookout::io {

struct PngText {
  std::string keyword;  // 1..79 printable Latin-1 characters (PNG spec 11.3.4.3)
  std::string text;
};

// values: width * height samples, row 0 at the top. Throws std::invalid_argument for a bad size
// or keyword, std::runtime_error if zlib fails.
std::vector<uint8_t> encodeGray16Png(std::span<const uint16_t> values, uint32_t width,
                                     uint32_t height, std::span<const PngText> texts = {});

}  // namespace lookout::io

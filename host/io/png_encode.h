// The encoders behind io::encodePng (io/png_write.h), one function each. Preconditions (checked
// by encodePng): width, height >= 1 and rgba holds width * height * 4 bytes.
#pragma once

#include "io/png_write.h"

#include <cstdint>
#include <span>
#include <vector>

namespace lookout::io {

// lookout's own chunk writer: signature, IHDR, sRGB, gAMA, cHRM, IDAT (at most 1 MiB each),
// IEND, every chunk with its CRC-32 (PNG spec, sections 5.3 and 11). Rows are filter type 0.
std::vector<uint8_t> encodePngLibdeflate(std::span<const uint8_t> rgba, uint32_t width,
                                         uint32_t height, const PngOptions& options);
std::vector<uint8_t> encodePngZlibStrips(std::span<const uint8_t> rgba, uint32_t width,
                                         uint32_t height, const PngOptions& options);
// libpng's writer, to memory.
std::vector<uint8_t> encodePngLibpng(std::span<const uint8_t> rgba, uint32_t width, uint32_t height,
                                     const PngOptions& options);

}  // namespace lookout::io

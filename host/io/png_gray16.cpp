#include "io/png_gray16.h"

#include <zlib.h>

#include <algorithm>
#include <cstring>
#include <stdexcept>

namespace lookout::io {

namespace {

void put32(std::vector<uint8_t>& out, uint32_t v) {
  const uint8_t b[4] = {uint8_t(v >> 24), uint8_t(v >> 16), uint8_t(v >> 8), uint8_t(v)};
  out.insert(out.end(), b, b + 4);
}

// Length, type, data, CRC-32 of type and data (PNG spec 5.3).
void putChunk(std::vector<uint8_t>& out, const char* type, const uint8_t* data, size_t size) {
  put32(out, uint32_t(size));
  const size_t start = out.size();
  out.insert(out.end(), type, type + 4);
  if (size) out.insert(out.end(), data, data + size);
  put32(out, uint32_t(crc32(0, out.data() + start, uInt(4 + size))));
}

}  // namespace

std::vector<uint8_t> encodeGray16Png(std::span<const uint16_t> values, uint32_t width,
                                     uint32_t height, std::span<const PngText> texts) {
  if (width == 0 || height == 0 || width > 0x7FFFFFFF || height > 0x7FFFFFFF ||
      values.size() != size_t(width) * height)
    throw std::invalid_argument("encodeGray16Png: " + std::to_string(values.size()) +
                                " samples for " + std::to_string(width) + "x" +
                                std::to_string(height));
  const size_t row = size_t(width) * 2 + 1;
  std::vector<uint8_t> raw(row * height);
  for (uint32_t y = 0; y < height; ++y) {
    uint8_t* dst = raw.data() + y * row;
    dst[0] = 0;  // filter type: none
    for (uint32_t x = 0; x < width; ++x) {
      const uint16_t v = values[size_t(y) * width + x];
      dst[1 + 2 * x] = uint8_t(v >> 8);
      dst[2 + 2 * x] = uint8_t(v);
    }
  }
  uLongf size = compressBound(uLong(raw.size()));
  std::vector<uint8_t> zlib(size);
  if (compress2(zlib.data(), &size, raw.data(), uLong(raw.size()), 6) != Z_OK)
    throw std::runtime_error("encodeGray16Png: zlib compress2 failed");

  std::vector<uint8_t> out = {137, 80, 78, 71, 13, 10, 26, 10};
  // Width, height, 16 bits, colour type 0 (greyscale), deflate, filter method 0, no interlace.
  std::vector<uint8_t> ihdr;
  put32(ihdr, width);
  put32(ihdr, height);
  ihdr.insert(ihdr.end(), {16, 0, 0, 0, 0});
  putChunk(out, "IHDR", ihdr.data(), ihdr.size());
  for (const PngText& t : texts) {
    if (t.keyword.empty() || t.keyword.size() > 79 || t.keyword.find('\0') != std::string::npos)
      throw std::invalid_argument("encodeGray16Png: bad tEXt keyword '" + t.keyword + "'");
    std::vector<uint8_t> data(t.keyword.begin(), t.keyword.end());
    data.push_back(0);
    data.insert(data.end(), t.text.begin(), t.text.end());
    putChunk(out, "tEXt", data.data(), data.size());
  }
  for (size_t at = 0; at < size; at += size_t(1) << 20)
    putChunk(out, "IDAT", zlib.data() + at, std::min<size_t>(size_t(1) << 20, size - at));
  putChunk(out, "IEND", nullptr, 0);
  return out;
}

}  // namespace lookout::io

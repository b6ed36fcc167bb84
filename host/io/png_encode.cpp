#include "io/png_encode.h"

#include <libdeflate.h>
#include <zlib.h>

#include <algorithm>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>

namespace lookout::io {

namespace {

// IDAT chunks are cut at this size: any size up to 2^31-1 is legal (PNG spec 5.3), and a bounded
// chunk suits decoders that buffer a whole chunk.
constexpr size_t kMaxIdat = size_t(1) << 20;

void store32(uint8_t* p, uint32_t v) {
  p[0] = uint8_t(v >> 24), p[1] = uint8_t(v >> 16), p[2] = uint8_t(v >> 8), p[3] = uint8_t(v);
}

// resize + memcpy rather than insert: GCC 12 warns falsely (-Wstringop-overflow) on inserting
// a few bytes into a vector.
void append(std::vector<uint8_t>& out, const void* data, size_t size) {
  const size_t at = out.size();
  out.resize(at + size);
  if (size) std::memcpy(out.data() + at, data, size);
}

void put32(std::vector<uint8_t>& out, uint32_t v) {
  uint8_t b[4];
  store32(b, v);
  append(out, b, 4);
}

// A chunk: length, type, data, CRC-32 of type and data (PNG spec 5.3).
void putChunk(std::vector<uint8_t>& out, const char* type, const uint8_t* data, size_t size) {
  put32(out, uint32_t(size));
  const size_t start = out.size();
  append(out, type, 4);
  append(out, data, size);
  put32(out, uint32_t(libdeflate_crc32(0, out.data() + start, 4 + size)));
}

// Signature, IHDR (8-bit RGBA, not interlaced) and the colour space chunks libpng's
// png_set_sRGB_gAMA_and_cHRM writes, in its order: gAMA, sRGB, cHRM (PNG spec 11.3.3.5 asks
// for both fallbacks beside sRGB).
void putHeader(std::vector<uint8_t>& out, uint32_t width, uint32_t height) {
  static const uint8_t signature[8] = {137, 80, 78, 71, 13, 10, 26, 10};
  append(out, signature, 8);
  // Width, height, then 8 bits, colour type 6 (RGBA), deflate, filter method 0, no interlace.
  uint8_t ihdr[13] = {0, 0, 0, 0, 0, 0, 0, 0, 8, 6, 0, 0, 0};
  store32(ihdr, width);
  store32(ihdr + 4, height);
  putChunk(out, "IHDR", ihdr, sizeof ihdr);
  uint8_t gama[4];
  store32(gama, 45455);  // 1/2.2 in units of 1e-5
  putChunk(out, "gAMA", gama, 4);
  const uint8_t intent = 0;  // perceptual
  putChunk(out, "sRGB", &intent, 1);
  // White point, then red, green, blue x and y of the sRGB primaries, in units of 1e-5.
  const uint32_t chrmValues[8] = {31270, 32900, 64000, 33000, 30000, 60000, 15000, 6000};
  uint8_t chrm[32];
  for (int i = 0; i < 8; ++i) store32(chrm + 4 * i, chrmValues[i]);
  putChunk(out, "cHRM", chrm, sizeof chrm);
}

std::vector<uint8_t> finish(uint32_t width, uint32_t height, const uint8_t* zlib, size_t size) {
  std::vector<uint8_t> out;
  out.reserve(100 + size + 12 * (size / kMaxIdat + 1));
  putHeader(out, width, height);
  for (size_t at = 0; at < size; at += kMaxIdat)
    putChunk(out, "IDAT", zlib + at, std::min(kMaxIdat, size - at));
  putChunk(out, "IEND", nullptr, 0);
  return out;
}

size_t rowBytes(uint32_t width) {
  return size_t(width) * 4;
}

// Buffers kept per thread (the PNG queue's writer) so steady frames neither allocate nor fault
// pages in.
thread_local std::vector<uint8_t> tFiltered, tCompressed;

struct CompressorCache {
  struct Free {
    void operator()(libdeflate_compressor* c) const { libdeflate_free_compressor(c); }
  };
  std::unique_ptr<libdeflate_compressor, Free> compressor;
  int level = 0;
};
thread_local CompressorCache tCompressor;

libdeflate_compressor* compressorFor(int level) {
  if (!tCompressor.compressor || tCompressor.level != level) {
    tCompressor.compressor.reset(libdeflate_alloc_compressor(level));
    if (!tCompressor.compressor)
      throw std::runtime_error("libdeflate_alloc_compressor(" + std::to_string(level) +
                               ") failed (level outside 0..12, or out of memory)");
    tCompressor.level = level;
  }
  return tCompressor.compressor.get();
}

// One strip of rows as raw deflate data, ended by a sync flush (an empty stored block, so the
// next strip starts on a byte) or, for the last strip, by the final block. Like pigz, but
// without priming each strip with the previous one's window: at a few strips a frame that costs
// next to nothing.
struct Strip {
  uint32_t firstRow = 0, rows = 0;
  bool last = false;
  std::vector<uint8_t> deflated;
  uint32_t adler = 1;
  std::string error;
};

void deflateStrip(Strip& s, std::span<const uint8_t> rgba, uint32_t width,
                  const PngOptions& options) {
  z_stream z = {};
  // -15: raw deflate with a 32 KiB window; the zlib header and Adler-32 are written once.
  if (deflateInit2(&z, options.zlibLevel, Z_DEFLATED, -15, 8, options.zlibStrategy) != Z_OK) {
    s.error = "deflateInit2(level " + std::to_string(options.zlibLevel) + ", strategy " +
              std::to_string(options.zlibStrategy) + ") failed";
    return;
  }
  const size_t row = rowBytes(width);
  s.deflated.resize(deflateBound(&z, (row + 1) * s.rows) + 16);
  z.next_out = s.deflated.data();
  z.avail_out = uInt(s.deflated.size());
  auto grow = [&] {
    const size_t used = s.deflated.size() - z.avail_out;
    s.deflated.resize(s.deflated.size() * 2);
    z.next_out = s.deflated.data() + used;
    z.avail_out = uInt(s.deflated.size() - used);
  };
  auto feed = [&](const uint8_t* data, size_t size, int flush) {
    z.next_in = const_cast<Bytef*>(data);
    z.avail_in = uInt(size);
    for (;;) {
      const int r = deflate(&z, flush);
      if (r == Z_STREAM_ERROR) return false;
      // Z_NO_FLUSH is done when the input is taken; a sync flush when it left output space
      // unused (zlib's rule); Z_FINISH when the stream ends.
      if (flush == Z_FINISH ? r == Z_STREAM_END
                            : z.avail_in == 0 && (flush == Z_NO_FLUSH || z.avail_out > 0))
        return true;
      if (z.avail_out == 0) grow();
    }
  };
  const uint8_t filterNone = 0;
  bool ok = true;
  for (uint32_t y = s.firstRow; ok && y < s.firstRow + s.rows; ++y) {
    const uint8_t* p = rgba.data() + size_t(y) * row;
    ok = feed(&filterNone, 1, Z_NO_FLUSH) && feed(p, row, Z_NO_FLUSH);
    s.adler = uint32_t(libdeflate_adler32(s.adler, &filterNone, 1));
    s.adler = uint32_t(libdeflate_adler32(s.adler, p, row));
  }
  ok = ok && feed(nullptr, 0, s.last ? Z_FINISH : Z_SYNC_FLUSH);
  if (!ok) s.error = std::string("deflate failed: ") + (z.msg ? z.msg : "stream error");
  s.deflated.resize(s.deflated.size() - z.avail_out);
  deflateEnd(&z);
}

// The zlib header (RFC 1950 2.2): deflate with a 32 KiB window, FLEVEL as zlib itself sets it.
void putZlibHeader(std::vector<uint8_t>& out, int level, int strategy) {
  const unsigned cmf = 0x78;
  const unsigned flevel = strategy >= Z_HUFFMAN_ONLY || level < 2 ? 0
                          : level < 6                             ? 1
                          : level == 6                            ? 2
                                                                  : 3;
  unsigned flg = flevel << 6;
  flg += 31 - (cmf * 256 + flg) % 31;
  out.push_back(uint8_t(cmf));
  out.push_back(uint8_t(flg));
}

}  // namespace

std::vector<uint8_t> encodePngLibdeflate(std::span<const uint8_t> rgba, uint32_t width,
                                         uint32_t height, const PngOptions& options) {
  const size_t row = rowBytes(width);
  tFiltered.resize((row + 1) * height);
  for (uint32_t y = 0; y < height; ++y) {
    uint8_t* dst = tFiltered.data() + size_t(y) * (row + 1);
    dst[0] = 0;  // filter type: none
    std::memcpy(dst + 1, rgba.data() + size_t(y) * row, row);
  }
  libdeflate_compressor* c = compressorFor(options.zlibLevel);
  tCompressed.resize(libdeflate_zlib_compress_bound(c, tFiltered.size()));
  const size_t size = libdeflate_zlib_compress(c, tFiltered.data(), tFiltered.size(),
                                               tCompressed.data(), tCompressed.size());
  if (size == 0) throw std::runtime_error("libdeflate_zlib_compress: output exceeds its bound");
  return finish(width, height, tCompressed.data(), size);
}

std::vector<uint8_t> encodePngZlibStrips(std::span<const uint8_t> rgba, uint32_t width,
                                         uint32_t height, const PngOptions& options) {
  unsigned threads = options.threads ? options.threads : std::thread::hardware_concurrency();
  threads = std::clamp(threads, 1u, height);
  std::vector<Strip> strips(threads);
  for (unsigned i = 0; i < threads; ++i) {
    strips[i].firstRow = uint32_t(uint64_t(height) * i / threads);
    strips[i].rows = uint32_t(uint64_t(height) * (i + 1) / threads) - strips[i].firstRow;
    strips[i].last = i + 1 == threads;
  }
  {
    std::vector<std::jthread> workers;
    for (unsigned i = 1; i < threads; ++i)
      workers.emplace_back([&, i] { deflateStrip(strips[i], rgba, width, options); });
    deflateStrip(strips[0], rgba, width, options);
  }  // joined
  std::vector<uint8_t> zlib;
  size_t total = 6;
  for (const Strip& s : strips) {
    if (!s.error.empty()) throw std::runtime_error(s.error);
    total += s.deflated.size();
  }
  zlib.reserve(total);
  putZlibHeader(zlib, options.zlibLevel, options.zlibStrategy);
  uint32_t adler = strips[0].adler;
  for (const Strip& s : strips) {
    zlib.insert(zlib.end(), s.deflated.begin(), s.deflated.end());
    if (&s != &strips[0])
      adler = uint32_t(adler32_combine(adler, s.adler, z_off_t((rowBytes(width) + 1) * s.rows)));
  }
  put32(zlib, adler);
  return finish(width, height, zlib.data(), zlib.size());
}

}  // namespace lookout::io

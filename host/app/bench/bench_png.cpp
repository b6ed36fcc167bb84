#include "app/bench/bench_png.h"
#include "app/bench/bench_util.h"

#include "io/png_write.h"

#include <png.h>
#include <zlib.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <ostream>
#include <stdexcept>
#include <thread>

namespace lookout::app {

namespace {

// The sRGB transfer function (IEC 61966-2-1), as the R8G8B8A8_SRGB attachment applies it.
uint8_t srgbByte(float linear) {
  const float c = std::clamp(linear, 0.0f, 1.0f);
  const float s = c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
  return uint8_t(std::lround(s * 255.0f));
}

// shaders/points.frag's ramp: near orange, mid magenta, far blue, dimmer with depth.
std::array<uint8_t, 4> rampColor(float depth01) {
  const float nearC[3] = {1.0f, 0.45f, 0.05f}, midC[3] = {0.75f, 0.2f, 0.55f},
              farC[3] = {0.1f, 0.3f, 1.0f};
  std::array<uint8_t, 4> out = {0, 0, 0, 255};
  for (int i = 0; i < 3; ++i) {
    const float c = depth01 < 0.5f ? nearC[i] + (midC[i] - nearC[i]) * depth01 * 2.0f
                                   : midC[i] + (farC[i] - midC[i]) * (depth01 * 2.0f - 1.0f);
    out[i] = srgbByte(c * (1.0f - 0.6f * depth01));
  }
  return out;
}

size_t scaledCount(double countAt1080p, uint32_t width, uint32_t height) {
  return std::max<size_t>(1, size_t(std::llround(countAt1080p * width * height / (1920.0 * 1080))));
}

struct Candidate {
  std::string name;
  io::PngOptions options;
};

io::PngOptions libpng(int level, int filters = 0, int strategy = 0) {
  io::PngOptions o;
  o.encoder = io::PngEncoder::Libpng;
  o.zlibLevel = level;
  o.libpngFilters = filters;
  o.zlibStrategy = strategy;
  return o;
}

io::PngOptions strips(int level, unsigned threads, int strategy = 0) {
  io::PngOptions o;
  o.encoder = io::PngEncoder::ZlibStrips;
  o.zlibLevel = level;
  o.threads = threads;
  o.zlibStrategy = strategy;
  return o;
}

io::PngOptions libdeflate(int level) {
  io::PngOptions o;
  o.encoder = io::PngEncoder::Libdeflate;
  o.zlibLevel = level;
  return o;
}

// Every candidate on the ball frame; the few that could win on the others.
std::vector<Candidate> candidates(PngBenchFrame frame) {
  const unsigned cores = std::max(2u, std::thread::hardware_concurrency());
  const std::string n = "zlib-1-strips" + std::to_string(cores);
  if (frame != PngBenchFrame::Ball)
    return {{kPngBenchBaseline, libpng(1)},   {"libpng-1-none-rle", libpng(1, 0, Z_RLE)},
            {"zlib-1-strips1", strips(1, 1)}, {n, strips(1, cores)},
            {"libdeflate-1", libdeflate(1)},  {"libdeflate-2", libdeflate(2)}};
  return {{kPngBenchBaseline, libpng(1)},
          {"libpng-2-none", libpng(2)},
          {"libpng-3-none", libpng(3)},
          {"libpng-1-none-rle", libpng(1, 0, Z_RLE)},
          {"libpng-1-none-filtered", libpng(1, 0, Z_FILTERED)},
          {"libpng-1-none-huffman", libpng(1, 0, Z_HUFFMAN_ONLY)},
          {"libpng-1-sub", libpng(1, PNG_FILTER_SUB)},
          {"libpng-1-up", libpng(1, PNG_FILTER_UP)},
          {"libpng-1-paeth", libpng(1, PNG_FILTER_PAETH)},
          {"libpng-1-adaptive", libpng(1, PNG_ALL_FILTERS)},
          {"zlib-1-strips1", strips(1, 1)},
          {n, strips(1, cores)},
          {n + "-rle", strips(1, cores, Z_RLE)},
          {"zlib-2-strips" + std::to_string(cores), strips(2, cores)},
          {"libdeflate-1", libdeflate(1)},
          {"libdeflate-2", libdeflate(2)},
          {"libdeflate-3", libdeflate(3)}};
}

}  // namespace

const char* pngBenchFrameName(PngBenchFrame frame) {
  switch (frame) {
    case PngBenchFrame::Ball:
      return "ball";
    case PngBenchFrame::Sparse:
      return "sparse";
    case PngBenchFrame::Dense:
      return "dense";
  }
  return "?";
}

std::vector<uint8_t> makePngBenchFrame(PngBenchFrame frame, uint32_t width, uint32_t height) {
  // The default clear colour, linear (0.004, 0.004, 0.012): sRGB bytes (13, 13, 29).
  const uint8_t bg[4] = {srgbByte(0.004f), srgbByte(0.004f), srgbByte(0.012f), 255};
  std::vector<uint8_t> rgba(size_t(width) * height * 4);
  for (size_t i = 0; i < rgba.size(); i += 4) std::copy(bg, bg + 4, rgba.begin() + i);
  std::vector<float> depth(size_t(width) * height, std::numeric_limits<float>::infinity());
  std::array<std::array<uint8_t, 4>, 1024> ramp;
  for (size_t i = 0; i < ramp.size(); ++i) ramp[i] = rampColor(float(i) / (ramp.size() - 1));

  Pcg32 rng(uint64_t(frame) + 1);
  const size_t count = scaledCount(frame == PngBenchFrame::Sparse ? 1e5 : 1e6, width, height);
  const float radius = 0.45f * float(std::min(width, height));
  for (size_t i = 0; i < count; ++i) {
    float x, y, d;  // pixel position, depth in 0..1
    if (frame == PngBenchFrame::Ball) {
      float bx, by, bz;
      do {  // uniform in the unit ball
        bx = 2 * rng.unitFloat() - 1, by = 2 * rng.unitFloat() - 1, bz = 2 * rng.unitFloat() - 1;
      } while (bx * bx + by * by + bz * bz > 1);
      x = 0.5f * width + radius * bx, y = 0.5f * height + radius * by;
      d = 0.3f + 0.25f * bz;
    } else {  // uniform in a view frustum: uniform on screen, depth with density d^2
      x = rng.unitFloat() * width, y = rng.unitFloat() * height, d = std::cbrt(rng.unitFloat());
    }
    const std::array<uint8_t, 4>& c = ramp[size_t(d * (ramp.size() - 1) + 0.5f)];
    // A 2x2 splat: the pixels whose centres fall in the square of side 2 around the point.
    const int x0 = int(std::lround(x)) - 1, y0 = int(std::lround(y)) - 1;
    for (int py = std::max(y0, 0); py < std::min(y0 + 2, int(height)); ++py)
      for (int px = std::max(x0, 0); px < std::min(x0 + 2, int(width)); ++px) {
        const size_t p = size_t(py) * width + size_t(px);
        if (d >= depth[p]) continue;  // nearest wins; ties keep the first point
        depth[p] = d;
        std::copy(c.begin(), c.end(), rgba.begin() + p * 4);
      }
  }
  return rgba;
}

std::vector<PngBenchRow> benchPng(uint32_t width, uint32_t height, int repeat) {
  if (repeat < 1) throw std::invalid_argument("benchPng: repeat " + std::to_string(repeat));
  using Clock = std::chrono::steady_clock;
  std::vector<PngBenchRow> rows;
  for (PngBenchFrame frame : {PngBenchFrame::Ball, PngBenchFrame::Sparse, PngBenchFrame::Dense}) {
    const std::vector<uint8_t> rgba = makePngBenchFrame(frame, width, height);
    const std::vector<Candidate> list = candidates(frame);
    std::vector<std::vector<double>> ms(list.size());
    std::vector<size_t> bytes(list.size());
    for (int round = 0; round < repeat; ++round)
      for (size_t k = 0; k < list.size(); ++k) {
        // Each round starts one encoder later, so none always runs right after the same one.
        const size_t i = (k + size_t(round)) % list.size();
        const auto start = Clock::now();
        const std::vector<uint8_t> png = io::encodePng(rgba, width, height, list[i].options);
        ms[i].push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count());
        bytes[i] = png.size();
        if (round > 0) continue;  // check each encoder's output once
        const std::string name = std::string(pngBenchFrameName(frame)) + "/" + list[i].name;
        const io::PngImage back = io::decodePng(png, name + "'s PNG");
        if (back.width != width || back.height != height || back.rgba != rgba)
          throw std::runtime_error("benchPng: " + name + " does not decode to its input");
      }
    for (size_t i = 0; i < list.size(); ++i)
      rows.push_back({std::string(pngBenchFrameName(frame)) + "/" + list[i].name, median(ms[i]),
                      double(bytes[i])});
  }
  return rows;
}

void printPngBench(std::ostream& out, const std::vector<PngBenchRow>& rows) {
  char line[160];
  std::snprintf(line, sizeof line, "%-32s %10s %12s %9s %9s\n", "PNG encoder", "median ms", "bytes",
                "time/base", "size/base");
  out << line;
  const PngBenchRow* base = nullptr;
  for (const PngBenchRow& r : rows) {
    const std::string frame = r.name.substr(0, r.name.find('/'));
    if (r.name == frame + "/" + kPngBenchBaseline) base = &r;
    const bool same = base && base->name.substr(0, base->name.find('/')) == frame;
    std::snprintf(line, sizeof line, "%-32s %10.1f %12.0f %9.2f %9.2f\n", r.name.c_str(),
                  r.msMedian, r.bytes, same ? r.msMedian / base->msMedian : 0.0,
                  same ? r.bytes / base->bytes : 0.0);
    out << line;
  }
}

}  // namespace lookout::app

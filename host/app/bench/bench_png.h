// The PNG encoders side by side (io::encodePng and its options) on generated frames: median
// encode time to memory and file size, each against libpng at level 1 with no filter (the
// encoder lookout used before libdeflate). Self-contained: no GPU, no files.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

namespace lookout::app {

// Frames like a render's, RGBA8, sRGB-encoded: the default background with 2x2 splats coloured
// by the points' depth ramp (shaders/points.frag), nearest point winning. Point counts are for
// 1920x1080 and scale with the area. Deterministic: the same bytes on every run and machine.
enum class PngBenchFrame {
  Ball,    // 1M points in a ball in the middle of the frame: about 64% background
  Sparse,  // 100k points over the whole frame: about 83% background
  Dense,   // 1M points over the whole frame (the bench's render scene): about 15% background
};
const char* pngBenchFrameName(PngBenchFrame frame);  // "ball", "sparse", "dense"
std::vector<uint8_t> makePngBenchFrame(PngBenchFrame frame, uint32_t width, uint32_t height);

// name: "<frame>/<encoder>", e.g. "ball/libdeflate-1"; the first row of each frame is its
// baseline, "<frame>/libpng-1-none". bytes: the PNG's size.
struct PngBenchRow {
  std::string name;
  double msMedian;
  double bytes;
};
constexpr const char* kPngBenchBaseline = "libpng-1-none";

// Each encoder's median over `repeat` rounds (>= 1); in a round every encoder runs once, in
// turn, so a machine that slows down slows them alike. Every encoder's output is decoded once
// and compared with the frame; a difference throws std::runtime_error. About 9 s at 1080p
// with repeat 5 on 2 cores.
std::vector<PngBenchRow> benchPng(uint32_t width, uint32_t height, int repeat);
// A table: name, median ms, bytes, and time and size as ratios to the frame's baseline row.
void printPngBench(std::ostream& out, const std::vector<PngBenchRow>& rows);

}  // namespace lookout::app

#include "app/bench/bench_lod.h"

#include "app/bench/bench_stream.h"
#include "gpu/view_settings.h"
#include "io/png_write.h"
#include "vk/srgb.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace lookout::app {

namespace fs = std::filesystem;

namespace {

const std::vector<std::string> kFrame = {"--size", "1920x1080", "--camera", "cam.json"};

std::vector<std::string> renderArgs(const std::string& idx, std::vector<std::string> more) {
  std::vector<std::string> a = {"render", "--scene", idx};
  a.insert(a.end(), kFrame.begin(), kFrame.end());
  a.insert(a.end(), more.begin(), more.end());
  return a;
}

// The median gpu_frame of a path's frames after the first (warm: its nodes in the cache), and
// the points the last one drew.
double warmMedian(const fs::path& stats, uint64_t& drawn) {
  std::ifstream f(stats);
  const io::Json j = io::Json::parse(f, nullptr, false);
  if (j.is_discarded() || !j.contains("frames") || !j.contains("index")) return -1;
  drawn = j["index"]["drawn_points"].get<uint64_t>();
  std::vector<double> ms;
  for (size_t i = 1; i < j["frames"].size(); ++i)
    ms.push_back(j["frames"][i]["stages_ms"]["gpu_frame"].get<double>());
  if (ms.empty()) return -1;
  std::sort(ms.begin(), ms.end());
  return ms[ms.size() / 2];
}

bool lit(const io::PngImage& image, size_t pixel, uint32_t background) {
  for (int c = 0; c < 3; ++c)
    if (image.rgba[4 * pixel + size_t(c)] != (background >> (8 * c) & 255)) return true;
  return false;
}

void coverage(const fs::path& dir, LodBench& b) {
  const io::PngImage lod = io::readPng((dir / "lod.png").string());
  const io::PngImage off = io::readPng((dir / "off.png").string());
  if (lod.width != off.width || lod.height != off.height) return;
  const uint32_t background = gpu::packSrgb(gpu::ViewSettings{}.background);
  uint64_t offLit = 0, both = 0;
  double diff = 0;
  for (size_t i = 0; i < size_t(off.width) * off.height; ++i) {
    if (!lit(off, i, background)) continue;
    ++offLit;
    if (!lit(lod, i, background)) continue;
    ++both;
    for (int c = 0; c < 3; ++c)
      diff += std::abs(int(lod.rgba[4 * i + size_t(c)]) - int(off.rgba[4 * i + size_t(c)]));
  }
  b.coverage = offLit ? double(both) / double(offLit) : -1;
  b.colourDiff = both ? diff / (3.0 * double(both)) : -1;
}

}  // namespace

LodBench benchLod(const LodBenchArgs& args) {
  LodBench b;
  b.args = args;
  const fs::path dir =
      fs::temp_directory_path() / ("lookout-bench-lod." + std::to_string(getpid()));
  fs::create_directories(dir);
  const std::string small = std::to_string(args.small), large = std::to_string(args.large);
  std::fprintf(stderr, "bench: writing and indexing a %s- and a %s-point cloud...\n", small.c_str(),
               large.c_str());
  const bool made =
      runSelf(dir, {"gen-points", "--count", small, "--colors", "--out", "small.ply"}).ms >= 0 &&
      runSelf(dir, {"gen-points", "--count", large, "--colors", "--out", "large.ply"}).ms >= 0;
  if (made) {
    b.indexSmallMs = runSelf(dir, {"index", "small.ply", "--out", "small.idx"}).ms;
    fs::remove(dir / "small.ply");
    b.indexLargeMs = runSelf(dir, {"index", "large.ply", "--out", "large.idx"}).ms;
    fs::remove(dir / "large.ply");
  }
  if (b.indexSmallMs >= 0 && b.indexLargeMs >= 0) {
    std::ofstream(dir / "path.txt") << "forward 0\nframes " << args.frames << "\n";
    // The small index's fitted camera, for every run.
    runSelf(dir, {"render", "--scene", "small.idx", "--size", "1920x1080", "--camera-out",
                  "cam.json", "--out", "fit.png"});
    // Interleaved, two rounds each: the faster round of each (the machine is shared).
    for (int round = 0; round < 2; ++round) {
      for (const char* idx : {"small.idx", "large.idx"}) {
        const bool isLarge = idx[0] == 'l';
        const StreamRun r = runSelf(
            dir, renderArgs(idx, {"--path", "path.txt", "--out", "f.png", "--stats", "s.json"}));
        const double ms =
            r.ms >= 0 ? warmMedian(dir / "s.json", isLarge ? b.largeDrawn : b.smallDrawn) : -1;
        double& best = isLarge ? b.largeMs : b.smallMs;
        if (ms >= 0 && (best < 0 || ms < best)) best = ms;
        if (isLarge) b.largeRssMib = std::max(b.largeRssMib, r.rssMib);
      }
    }
    if (runSelf(dir, renderArgs("small.idx", {"--out", "lod.png"})).ms >= 0 &&
        runSelf(dir, renderArgs("small.idx", {"--lod", "off", "--out", "off.png"})).ms >= 0)
      coverage(dir, b);
  }
  std::error_code ec;
  fs::remove_all(dir, ec);
  return b;
}

void printLodBench(const LodBench& b) {
  if (b.smallMs < 0 || b.largeMs < 0) {
    std::printf("\nlod     %llu and %llu points: a run failed\n", (unsigned long long)b.args.small,
                (unsigned long long)b.args.large);
    return;
  }
  std::printf(
      "\nlod     two indexes of one surface (gen-points --colors), one camera, 1920x1080, warm "
      "frames (median of %d, the faster of 2 interleaved rounds):\n"
      "        %llu points (indexed in %.0f ms): %.1f ms a frame, %llu points drawn\n"
      "        %llu points (indexed in %.0f ms): %.1f ms a frame, %llu points drawn, peak RSS "
      "%.0f MiB\n"
      "        lod_frame_ms_large_over_small %.2f (the issue's lod_frame_ms_1e9_over_1e7 at the "
      "default sizes)\n",
      b.args.frames, (unsigned long long)b.args.small, b.indexSmallMs, b.smallMs,
      (unsigned long long)b.smallDrawn, (unsigned long long)b.args.large, b.indexLargeMs, b.largeMs,
      (unsigned long long)b.largeDrawn, b.largeRssMib, b.largeMs / b.smallMs);
  if (b.coverage >= 0)
    std::printf(
        "        lod_coverage %.4f of the --lod off image's lit pixels lit at LOD (the %llu-point "
        "index); mean colour difference on them %.2f (8-bit)\n",
        b.coverage, (unsigned long long)b.args.small, b.colourDiff);
}

void addLodJson(io::Json& j, const LodBench& b) {
  const bool ok = b.smallMs >= 0 && b.largeMs >= 0;
  j["lod_frame_ms_large_over_small"] = ok ? io::Json(b.largeMs / b.smallMs) : nullptr;
  j["lod_frame_ms"] = ok ? io::Json(b.largeMs) : nullptr;
  j["lod_points"] = ok ? io::Json({{"small", b.args.small}, {"large", b.args.large}}) : nullptr;
  j["lod_drawn_points"] =
      ok ? io::Json({{"small", b.smallDrawn}, {"large", b.largeDrawn}}) : nullptr;
  j["lod_coverage"] = b.coverage >= 0 ? io::Json(b.coverage) : nullptr;
  j["lod_colour_diff"] = b.colourDiff >= 0 ? io::Json(b.colourDiff) : nullptr;
}

}  // namespace lookout::app

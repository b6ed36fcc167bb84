#include "app/bench/bench_index.h"

#include "app/bench/bench_stream.h"
#include "app/cli/stopwatch.h"
#include "scene/point_reader.h"

#include <sys/resource.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>

namespace lookout::app {

namespace fs = std::filesystem;

namespace {

// User + system time of the waited-for children so far: on a shared machine the build's own CPU
// time says more than its wall time.
double childrenCpuSeconds() {
  rusage u{};
  ::getrusage(RUSAGE_CHILDREN, &u);
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         double(u.ru_utime.tv_usec + u.ru_stime.tv_usec) * 1e-6;
}

}  // namespace

IndexBench benchIndex(uint64_t points) {
  IndexBench b;
  b.points = points;
  const fs::path dir =
      fs::temp_directory_path() / ("lookout-bench-index." + std::to_string(getpid()));
  fs::create_directories(dir);
  std::fprintf(stderr, "bench: writing a %llu-point x.f32 and indexing it...\n",
               (unsigned long long)points);
  if (runSelf(dir, {"gen-points", "--count", std::to_string(points), "--out", "x.f32"}).ms >= 0) {
    const auto t = Clock::now();
    scene::PointReader r = scene::PointReader::open((dir / "x.f32").string());
    uint64_t n = 0;
    for (scene::PointChunk c; r.next(c, size_t(1) << 20);) n += c.size();
    b.readMs = n == points ? msSince(t) : -1;
    const double cpuBefore = childrenCpuSeconds();
    const StreamRun run = runSelf(dir, {"index", "x.f32", "--out", "x.idx"});
    b.indexMs = run.ms;
    b.indexRssMib = run.rssMib;
    b.indexCpuS = childrenCpuSeconds() - cpuBefore;
  }
  std::error_code ec;
  fs::remove_all(dir, ec);
  return b;
}

void printIndexBench(const IndexBench& b) {
  if (b.indexMs < 0 || b.readMs < 0) {
    std::printf("\nindex   %llu points: the run failed\n", (unsigned long long)b.points);
    return;
  }
  std::printf(
      "\nindex   %llu-point .f32, `lookout index` end to end: %.2f M points/s (%.0f ms), peak "
      "RSS %.0f MiB; reading the file alone: %.0f ms (index / read %.1f); the build's CPU time "
      "%.1f s (%.2f M points per CPU second)\n",
      (unsigned long long)b.points, double(b.points) / b.indexMs / 1000.0, b.indexMs, b.indexRssMib,
      b.readMs, b.indexMs / b.readMs, b.indexCpuS, double(b.points) / b.indexCpuS / 1e6);
}

void addIndexJson(io::Json& j, const IndexBench& b) {
  const bool ok = b.indexMs >= 0 && b.readMs >= 0;
  j["index_mpts_per_s"] = ok ? io::Json(double(b.points) / b.indexMs / 1000.0) : nullptr;
  j["index_peak_rss_mb"] = ok ? io::Json(b.indexRssMib) : nullptr;
  j["index_over_read"] = ok ? io::Json(b.indexMs / b.readMs) : nullptr;
  j["index_cpu_s"] = ok ? io::Json(b.indexCpuS) : nullptr;
}

}  // namespace lookout::app

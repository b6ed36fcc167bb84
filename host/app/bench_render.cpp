#include "app/bench_render.h"

#include "app/stopwatch.h"
#include "gpu/point_renderer.h"
#include "io/png_write.h"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cinttypes>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <vector>

namespace lookout::app {

namespace {

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

Camera articleCamera() {
  Camera c = makeCamera({-1, 0, 1}, {-2, 0, 2});
  pitch(c, kPi / 4);
  return c;
}

std::vector<glm::vec4> cloud(uint64_t n) {
  std::mt19937 rng(777);
  auto u = [&] { return float(rng() >> 8) * (40.0f / 16777216.0f) - 20.0f; };
  std::vector<glm::vec4> points(n);
  for (auto& p : points) p = glm::vec4(u(), u(), u(), 1.0f);
  return points;
}

// Context, pipelines and the first frame of a small render: what a run pays before its work.
double startup(const DeviceArgs& device, const std::vector<glm::vec4>& points,
               const gpu::ViewSettings& view) {
  const auto t = Clock::now();
  gpu::Context ctx(contextOptions(device));
  gpu::PointRenderer renderer(ctx);
  renderer.setPoints(points);
  renderer.render(gpu::makeCullParams(articleCamera(), 0.0f), view);
  return msSince(t);
}

// Runs this binary with no arguments in `dir` and returns its wall time (ms), or -1.
double timeDefaultRun(const std::filesystem::path& dir) {
  const std::string self = std::filesystem::read_symlink("/proc/self/exe").string();
  // Else the child inherits unwritten output and its freopen writes it a second time.
  std::fflush(stdout);
  std::fflush(stderr);
  const auto t = Clock::now();
  const pid_t pid = fork();
  if (pid < 0) return -1;
  if (pid == 0) {
    if (chdir(dir.c_str()) != 0) _exit(127);
    if (!freopen("/dev/null", "w", stdout)) _exit(127);
    execl(self.c_str(), self.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  if (waitpid(pid, &status, 0) < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) return -1;
  return msSince(t);
}

}  // namespace

RenderBench benchRender(const RenderBenchArgs& args, const DeviceArgs& device) {
  namespace fs = std::filesystem;
  RenderBench r;
  r.points = args.points;
  r.width = args.width;
  r.height = args.height;
  r.frames = args.frames;
  const std::vector<glm::vec4> points = cloud(args.points);
  gpu::ViewSettings view;
  view.width = args.width;
  view.height = args.height;
  view.pointSize = 1.0f;
  view.depthFar = 40.0f;

  // Start-up with empty caches, then with what that run left in them. Both caches live in a
  // scratch directory so the user's are neither used nor disturbed.
  const fs::path scratch =
      fs::temp_directory_path() / ("lookout-bench-" + std::to_string(getpid()));
  fs::remove_all(scratch);
  fs::create_directories(scratch);
  const std::string oldXdg = std::getenv("XDG_CACHE_HOME") ? std::getenv("XDG_CACHE_HOME") : "";
  const std::string oldMesa =
      std::getenv("MESA_SHADER_CACHE_DIR") ? std::getenv("MESA_SHADER_CACHE_DIR") : "";
  setenv("XDG_CACHE_HOME", (scratch / "cache").c_str(), 1);
  setenv("MESA_SHADER_CACHE_DIR", (scratch / "mesa").c_str(), 1);
  gpu::ViewSettings small = view;
  small.width = 64;
  small.height = 64;
  const std::vector<glm::vec4> few(points.begin(),
                                   points.begin() + std::min<size_t>(points.size(), 1000));
  r.startupColdMs = startup(device, few, small);
  r.startupCachedMs = startup(device, few, small);
  // lookout's pipeline cache alone: Mesa's shader cache emptied again.
  fs::remove_all(scratch / "mesa");
  r.startupPipelineCacheOnlyMs = startup(device, few, small);
  r.defaultRunMs = -1;
  std::vector<double> runs;
  for (int i = 0; i < 3; ++i) runs.push_back(timeDefaultRun(scratch));
  if (std::all_of(runs.begin(), runs.end(), [](double v) { return v >= 0; }))
    r.defaultRunMs = median(runs);
  auto restore = [](const char* name, const std::string& value) {
    if (value.empty())
      unsetenv(name);
    else
      setenv(name, value.c_str(), 1);
  };
  restore("XDG_CACHE_HOME", oldXdg);
  restore("MESA_SHADER_CACHE_DIR", oldMesa);

  gpu::Context ctx(contextOptions(device));
  gpu::PointRenderer renderer(ctx);
  renderer.setPoints(points);
  const gpu::CullParams params = gpu::makeCullParams(articleCamera(), 0.0f);
  renderer.render(params, view);  // warm-up: JIT, first touch of the images
  std::vector<double> frame, cull, draw, copy, png;
  const std::string pngPath = (scratch / "frame.png").string();
  for (int i = 0; i < args.frames; ++i) {
    const gpu::FrameResult f = renderer.render(params, view);
    frame.push_back(f.submitToFenceMs);
    cull.push_back(f.gpu.cullMs);
    draw.push_back(f.gpu.drawMs);
    copy.push_back(f.gpu.copyMs);
    const auto t = Clock::now();
    io::writePng(pngPath, renderer.pixels(), view.width, view.height);
    png.push_back(msSince(t));
  }
  r.frameMsMedian = median(frame);
  r.cullMs = median(cull);
  r.drawMs = median(draw);
  r.copyMs = median(copy);
  r.pngMs = median(png);
  std::error_code ec;
  fs::remove_all(scratch, ec);
  return r;
}

void printRenderBench(const RenderBench& r) {
  std::printf("\nrender  %" PRIu64 " points at %ux%u, median of %d frames after a warm-up:\n",
              r.points, r.width, r.height, r.frames);
  std::printf(
      "        %.2f frames/s: frame %.1f ms (GPU cull %.1f, draw %.1f, copy %.1f), PNG %.1f "
      "ms\n",
      r.fps(), r.frameMsMedian, r.cullMs, r.drawMs, r.copyMs, r.pngMs);
  std::printf(
      "startup context + pipelines + first frame: cold %.1f ms, both caches warm %.1f ms "
      "(%.2f of cold), lookout's pipeline cache alone %.1f ms (%.2f of cold)\n",
      r.startupColdMs, r.startupCachedMs,
      r.startupColdMs > 0 ? r.startupCachedMs / r.startupColdMs : 0.0, r.startupPipelineCacheOnlyMs,
      r.startupColdMs > 0 ? r.startupPipelineCacheOnlyMs / r.startupColdMs : 0.0);
  if (r.defaultRunMs >= 0)
    std::printf("default `lookout` run, end to end: %.0f ms (median of 3)\n", r.defaultRunMs);
}

io::Json renderBenchJson(const RenderBench& r) {
  return {
      {"points", r.points},
      {"width", r.width},
      {"height", r.height},
      {"frames", r.frames},
      {"fps", r.fps()},
      {"frame_ms_median", r.frameMsMedian},
      {"gpu_cull_ms", r.cullMs},
      {"gpu_draw_ms", r.drawMs},
      {"gpu_copy_ms", r.copyMs},
      {"png_ms", r.pngMs},
      {"startup_cold_ms", r.startupColdMs},
      {"startup_cached_ms", r.startupCachedMs},
      {"startup_cached_over_cold", r.startupColdMs > 0 ? r.startupCachedMs / r.startupColdMs : 0.0},
      {"startup_pipeline_cache_only_ms", r.startupPipelineCacheOnlyMs},
      {"default_run_ms", r.defaultRunMs}};
}

}  // namespace lookout::app

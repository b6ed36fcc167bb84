// `lookout bench`: throughput of the point cull, the stable kernel against its two baselines
// measured in the same run on the same data (the transform-only ceiling and the peers'
// atomic-append cull), printed as a table and ratios, optionally as JSON.
#include "app/bench_kernels.h"
#include "app/bench_render.h"
#include "app/commands.h"
#include "app/gpu_session.h"
#include "app/report.h"
#include "cpu/cull.h"
#include "gpu/point_renderer.h"
#include "io/atomic_file.h"
#include "io/json_out.h"

#include <algorithm>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <functional>
#include <random>
#include <stdexcept>
#include <vector>

namespace lookout::app {

namespace {

struct BenchArgs {
  uint64_t count = uint64_t(1) << 24;  // 16M points
  int repeat = 15;
  std::string json;
  DeviceArgs device;
  RenderBenchArgs render;
  bool skipRender = false;
};

struct Row {
  std::string name;
  uint64_t n = 0;
  double medianMs = 0, minMs = 0, maxMs = 0;
  double pointsPerSecond() const { return medianMs > 0 ? double(n) / (medianMs * 1e-3) : 0; }
  double bestPointsPerSecond() const { return minMs > 0 ? double(n) / (minMs * 1e-3) : 0; }
};

// The points are within 20 of the origin and |Tr| <= 1 per entry: a few ulps of 64.
constexpr float kBenchTolerance = 1e-5f * 64.0f;

std::vector<glm::vec4> benchPoints(uint64_t n) {
  // Uniform in a cube around the article's camera: the plane through the eye cuts it about in
  // half, the case the targets are stated for (50% culled).
  std::mt19937 rng(12345);
  auto u = [&] { return float(rng() >> 8) * (40.0f / 16777216.0f) - 20.0f; };
  std::vector<glm::vec4> points(n);
  for (auto& p : points) p = glm::vec4(u(), u(), u(), 1.0f);
  return points;
}

// The same kept indices in the same order and the same stats, and every survivor's view-space
// position within a few ulps of the largest term of Tr*p (the GPU may fuse its multiply-adds).
void checkAgainstReference(const char* kernel, const CullStats& stats, const gpu::CullOutput& out,
                           const cpu::CullResult& ref) {
  if (!(stats == ref.stats) || out.indices != ref.keptIndices)
    throw std::runtime_error(std::string("the ") + kernel +
                             " cull keeps other points than the CPU reference; not benchmarking");
  for (size_t i = 0; i < out.survivors.size(); ++i)
    for (int c = 0; c < 4; ++c)
      if (!(std::abs(out.survivors[i][c] - ref.survivors[i][c]) <= kBenchTolerance))
        throw std::runtime_error(std::string("the ") + kernel + " cull's survivor " +
                                 std::to_string(i) + " (input point " +
                                 std::to_string(ref.keptIndices[i]) +
                                 ") differs from the CPU reference; not benchmarking");
}

// A row of the table: one frame of a kernel, timed.
struct Variant {
  std::string name;
  std::function<gpu::FrameResult()> frame;
};

// Every variant once to warm up (pipeline JIT, first touch of memory), then `repeat` rounds of
// every variant in turn: interleaved, a machine that slows down for a while slows all of them
// alike, and the ratios stay fair.
std::vector<Row> measure(const std::vector<Variant>& variants, uint64_t points, int repeat) {
  std::vector<std::vector<double>> ms(variants.size());
  for (const Variant& v : variants) v.frame();
  for (int round = 0; round < repeat; ++round) {
    std::fprintf(stderr, "\rbench: round %d of %d...", round + 1, repeat);
    // Each round starts one variant later, so no variant always runs right after the same one.
    for (size_t k = 0; k < variants.size(); ++k) {
      const size_t i = (size_t(round) + k) % variants.size();
      const gpu::FrameResult f = variants[i].frame();
      ms[i].push_back(f.gpu.valid ? f.gpu.cullMs : f.submitToFenceMs);
    }
  }
  std::fprintf(stderr, "\n");
  std::vector<Row> rows;
  for (size_t i = 0; i < variants.size(); ++i) {
    std::sort(ms[i].begin(), ms[i].end());
    rows.push_back(
        {variants[i].name, points, ms[i][ms[i].size() / 2], ms[i].front(), ms[i].back()});
  }
  return rows;
}

// Of the medians, as the targets are stated; and of the fastest rounds, which a machine that
// slows down now and then disturbs least.
struct Ratios {
  double overNocompact, overAtomic, frustumOverBehind;
  double bestOverNocompact, bestOverAtomic;
};

Ratios ratiosOf(const std::vector<Row>& rows) {
  const Row &nocompact = rows[0], &atomic = rows[1], &stable = rows[2], &frustum = rows[3];
  return {stable.pointsPerSecond() / nocompact.pointsPerSecond(),
          stable.pointsPerSecond() / atomic.pointsPerSecond(),
          frustum.pointsPerSecond() / stable.pointsPerSecond(),
          stable.bestPointsPerSecond() / nocompact.bestPointsPerSecond(),
          stable.bestPointsPerSecond() / atomic.bestPointsPerSecond()};
}

io::Json benchJson(const std::vector<Row>& rows, const Ratios& q, const std::string& device,
                   const io::Json& render) {
  io::Json results = io::Json::array();
  for (const Row& r : rows)
    results.push_back({{"name", r.name},
                       {"n", r.n},
                       {"points_per_s", r.pointsPerSecond()},
                       {"ms_median", r.medianMs},
                       {"ms_min", r.minMs},
                       {"ms_max", r.maxMs}});
  return {{"device", device},
          {"results", results},
          {"ratios",
           {{"stable_over_nocompact", q.overNocompact},
            {"stable_over_atomic", q.overAtomic},
            {"frustum_over_behind", q.frustumOverBehind},
            {"stable_over_nocompact_best", q.bestOverNocompact},
            {"stable_over_atomic_best", q.bestOverAtomic}}},
          {"render", render}};
}

void checkArgs(const BenchArgs& args) {
  if (args.count == 0 || args.count > UINT32_MAX)
    throw std::invalid_argument("--count: expected 1..4294967295 points, got " +
                                std::to_string(args.count));
  if (args.repeat < 1 || args.repeat > 1000)
    throw std::invalid_argument("--repeat: expected 1..1000, got " + std::to_string(args.repeat));
  if (!args.json.empty()) io::checkWritable(args.json);
  if (args.render.frames < 1 || args.render.frames > 1000)
    throw std::invalid_argument("--render-frames: expected 1..1000, got " +
                                std::to_string(args.render.frames));
  if (args.render.points == 0 || args.render.points > UINT32_MAX)
    throw std::invalid_argument("--render-points: expected 1..4294967295, got " +
                                std::to_string(args.render.points));
}

int bench(const BenchArgs& args) {
  checkArgs(args);
  gpu::Context ctx(contextOptions(args.device));
  std::printf("device  %s\n", ctx.info().name.c_str());
  std::fprintf(stderr, "bench: generating %" PRIu64 " points...\n", args.count);
  const std::vector<glm::vec4> points = benchPoints(args.count);
  gpu::PointRenderer renderer(ctx);
  renderer.setPoints(points);

  Camera camera = makeCamera({-1, 0, 1}, {-2, 0, 2});
  pitch(camera, kPi / 4);
  const gpu::CullParams behind = gpu::makeCullParams(camera, 0.0f);
  const gpu::CullParams frustum = gpu::makeCullParams(
      camera, CullSettings{CullMode::Frustum, 0.05f, 30.0f, kPi / 3, 16.0 / 9.0});

  // Both stable kernels are checked against the CPU before anything is timed: a fast wrong
  // answer is no result.
  const gpu::CullKernel chosen = gpu::stableKernelFor(ctx);
  const gpu::CullKernel other = chosen == gpu::CullKernel::StableLanes
                                    ? gpu::CullKernel::StableSubgroups
                                    : gpu::CullKernel::StableLanes;
  {
    const cpu::CullResult ref = cpu::cullPoints(points, behind);
    for (const gpu::CullKernel kernel : {chosen, other}) {
      gpu::CullOutput out;
      const CullStats gpuStats = renderer.cull(behind, &out, kernel).stats;
      checkAgainstReference(gpu::kernelName(kernel), gpuStats, out, ref);
    }
    std::printf("check   %s and %s == CPU reference (%" PRIu64 " of %" PRIu64
                " kept, %.1f%% culled)\n",
                gpu::kernelName(chosen), gpu::kernelName(other), ref.stats.kept, ref.stats.pointsIn,
                100.0 * double(ref.stats.culled) / double(ref.stats.pointsIn));
  }

  BaselineCull baselines(ctx, renderer);
  const auto baseline = [&](Baseline b) { return [&, b] { return baselines.run(b, behind); }; };
  const auto stable = [&](gpu::CullKernel k, const gpu::CullParams& p) {
    return [&, k] { return renderer.cull(p, nullptr, k); };
  };
  const std::vector<Variant> variants = {{"nocompact", baseline(Baseline::NoCompact)},
                                         {"atomic", baseline(Baseline::Atomic)},
                                         {"stable", stable(chosen, behind)},
                                         {"stable_frustum", stable(chosen, frustum)},
                                         {gpu::kernelName(other), stable(other, behind)}};
  const std::vector<Row> rows = measure(variants, renderer.pointCount(), args.repeat);
  std::printf("\n%-16s %12s %14s %10s %10s %10s\n", "kernel", "points", "points/s", "median ms",
              "min ms", "max ms");
  for (const Row& r : rows)
    std::printf("%-16s %12" PRIu64 " %14.4g %10.2f %10.2f %10.2f\n", r.name.c_str(), r.n,
                r.pointsPerSecond(), r.medianMs, r.minMs, r.maxMs);
  const Ratios q = ratiosOf(rows);
  std::printf("\n                   medians  fastest rounds\n");
  std::printf("stable / nocompact  %7.3f  %7.3f   (target >= 0.9)\n", q.overNocompact,
              q.bestOverNocompact);
  std::printf("stable / atomic     %7.3f  %7.3f   (target >= 3)\n", q.overAtomic, q.bestOverAtomic);
  std::printf("frustum / behind    %7.3f\n", q.frustumOverBehind);
  std::printf("stable is %s, the work split for a %s; %s is the other\n", gpu::kernelName(chosen),
              chosen == gpu::CullKernel::StableLanes ? "CPU device" : "GPU",
              gpu::kernelName(other));
  std::printf(
      "(GPU timestamps around the dispatches, median of %d interleaved rounds after a warm-up; %u "
      "dispatch%s of %u segments)\n",
      args.repeat, uint32_t(renderer.chunks().size()), renderer.chunks().size() == 1 ? "" : "es",
      uint32_t((args.count + gpu::kPointsPerSegment - 1) / gpu::kPointsPerSegment));
  io::Json renderJson;  // null with --no-render
  if (!args.skipRender) {
    std::fprintf(stderr, "bench: render...\n");
    const RenderBench r = benchRender(args.render, args.device);
    printRenderBench(r);
    renderJson = renderBenchJson(r);
  }
  if (!args.json.empty()) {
    io::writeJsonFile(args.json, benchJson(rows, q, ctx.info().name, renderJson));
    std::printf("wrote   %s\n", args.json.c_str());
  }
  return validationExitCode(ctx, 0);
}

}  // namespace

void addBenchCommand(CLI::App& app, int& exitCode) {
  static BenchArgs args;
  auto* cmd = app.add_subcommand(
      "bench",
      "Measure the point cull's throughput: the stable kernel lookout uses (in both modes)\n"
      "against a transform-only kernel with no compaction (the device's ceiling) and the\n"
      "peers' atomicAdd-per-point cull, plus the other work split of the stable cull, on the\n"
      "same points in the same run. Both stable kernels are checked against the CPU first.\n"
      "The kernels run in interleaved rounds, so a machine that slows down slows them alike;\n"
      "times are GPU timestamps around the dispatches. Ratios are printed of the medians and\n"
      "of the fastest rounds. Then the render rows: frames/s, start-up, the default run.");
  cmd->add_option("--count", args.count, "Points to cull (default 16M)")->capture_default_str();
  cmd->add_option("--repeat", args.repeat, "Timed rounds (the median is reported)")
      ->capture_default_str();
  cmd->add_option("--json", args.json, "Also write the results and ratios as JSON");
  cmd->add_option("--render-points", args.render.points, "Points in the render rows")
      ->capture_default_str();
  cmd->add_option("--render-frames", args.render.frames, "Timed frames in the render rows")
      ->capture_default_str();
  cmd->add_flag("--no-render", args.skipRender, "Skip the render rows");
  addDeviceOptions(*cmd, args.device);
  cmd->callback([&exitCode] { exitCode = bench(args); });
}

}  // namespace lookout::app

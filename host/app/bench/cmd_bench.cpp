// `lookout bench`: every number of docs/performance.md as a ratio against a baseline measured
// in the same run, interleaved. Sections: the point cull (the stable kernel against the
// transform-only ceiling and the peers' atomic-append cull), the render rows and camera-path
// sequences per rasterizer (app/bench/bench_render.h), start-up and the default run with warm and
// disabled caches (app/bench/bench_startup.h), the PNG encoders (app/bench/bench_png.h). Optionally
// as JSON.
#include "app/bench/bench_index.h"
#include "app/bench/bench_kernels.h"
#include "app/bench/bench_lod.h"
#include "app/bench/bench_mesh.h"
#include "app/bench/bench_png.h"
#include "app/bench/bench_record.h"
#include "app/bench/bench_render.h"
#include "app/bench/bench_soak.h"
#include "app/bench/bench_startup.h"
#include "app/bench/bench_stream.h"
#include "app/cli/commands.h"
#include "app/cli/gpu_session.h"
#include "app/cli/report.h"
#include "app/cli/usage_error.h"
#include "cpu/cull.h"
#include "gpu/renderer.h"
#include "io/atomic_file.h"
#include "io/json_out.h"
#include "scene/camera_path.h"

#include <algorithm>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <functional>
#include <iostream>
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
  StreamBenchArgs stream;
  bool skipStream = false;
  uint64_t meshTriangles = 1000000;
  int meshRounds = 3;
  bool skipMesh = false;
  uint64_t indexPoints = 2'000'000;  // the index row's cloud (0 skips it)
  LodBenchArgs lod;                  // the LOD rows, opt-in
  int defaultRuns = 3;
  int pngRepeat = 5;
  uint32_t recordChunks = 64;  // the record row (0 skips it); lavapipe 22.3 crashed at 128
  bool skipCull = false, skipRender = false, skipSequence = false, skipStartup = false,
       skipPng = false;
  uint64_t soak = 0;  // --soak N: only the soak, N frames
  std::string soakSize = "320x240";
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

// The cull section: both stable kernels checked against the CPU, then the table and ratios.
// Its renderer (16M points by default) is gone before the render rows make theirs.
struct CullBench {
  std::vector<Row> rows;
  Ratios ratios;
};

CullBench benchCull(const gpu::Context& ctx, const BenchArgs& args) {
  std::fprintf(stderr, "bench: generating %" PRIu64 " points...\n", args.count);
  const std::vector<glm::vec4> points = benchPoints(args.count);
  gpu::Renderer renderer(ctx);
  gpu::Points gpuPoints(ctx);
  gpuPoints.set(points);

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
      const CullStats gpuStats =
          renderer.run({.points = &gpuPoints, .cull = behind, .kernel = kernel, .survivors = &out})
              .stats;
      checkAgainstReference(gpu::kernelName(kernel), gpuStats, out, ref);
    }
    std::printf("check   %s and %s == CPU reference (%" PRIu64 " of %" PRIu64
                " kept, %.1f%% culled)\n",
                gpu::kernelName(chosen), gpu::kernelName(other), ref.stats.kept, ref.stats.pointsIn,
                100.0 * double(ref.stats.culled) / double(ref.stats.pointsIn));
  }

  BaselineCull baselines(ctx, gpuPoints);
  const auto baseline = [&](Baseline b) { return [&, b] { return baselines.run(b, behind); }; };
  const auto stable = [&](gpu::CullKernel k, const gpu::CullParams& p) {
    return [&, k] { return renderer.run({.points = &gpuPoints, .cull = p, .kernel = k}); };
  };
  const std::vector<Variant> variants = {{"nocompact", baseline(Baseline::NoCompact)},
                                         {"atomic", baseline(Baseline::Atomic)},
                                         {"stable", stable(chosen, behind)},
                                         {"stable_frustum", stable(chosen, frustum)},
                                         {gpu::kernelName(other), stable(other, behind)}};
  CullBench b;
  b.rows = measure(variants, gpuPoints.count(), args.repeat);
  std::printf("\n%-16s %12s %14s %10s %10s %10s\n", "kernel", "points", "points/s", "median ms",
              "min ms", "max ms");
  for (const Row& r : b.rows)
    std::printf("%-16s %12" PRIu64 " %14.4g %10.2f %10.2f %10.2f\n", r.name.c_str(), r.n,
                r.pointsPerSecond(), r.medianMs, r.minMs, r.maxMs);
  const Ratios& q = b.ratios = ratiosOf(b.rows);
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
      args.repeat, uint32_t(gpuPoints.chunks().size()), gpuPoints.chunks().size() == 1 ? "" : "es",
      uint32_t((args.count + gpu::kPointsPerSegment - 1) / gpu::kPointsPerSegment));
  return b;
}

io::Json cullRowsJson(const std::vector<Row>& rows) {
  io::Json results = io::Json::array();
  for (const Row& r : rows)
    results.push_back({{"name", r.name},
                       {"n", r.n},
                       {"points_per_s", r.pointsPerSecond()},
                       {"ms_median", r.medianMs},
                       {"ms_min", r.minMs},
                       {"ms_max", r.maxMs}});
  return results;
}

io::Json ratiosJson(const Ratios& q) {
  return {{"stable_over_nocompact", q.overNocompact},
          {"stable_over_atomic", q.overAtomic},
          {"frustum_over_behind", q.frustumOverBehind},
          {"stable_over_nocompact_best", q.bestOverNocompact},
          {"stable_over_atomic_best", q.bestOverAtomic}};
}

io::Json pngJson(const std::vector<PngBenchRow>& rows) {
  io::Json j = io::Json::array();
  const PngBenchRow* base = nullptr;
  for (const PngBenchRow& r : rows) {
    const std::string frame = r.name.substr(0, r.name.find('/'));
    if (r.name == frame + "/" + kPngBenchBaseline) base = &r;
    j.push_back({{"name", r.name},
                 {"ms_median", r.msMedian},
                 {"bytes", r.bytes},
                 {"time_over_baseline", base ? r.msMedian / base->msMedian : 0.0},
                 {"size_over_baseline", base ? r.bytes / base->bytes : 0.0}});
  }
  return j;
}

// A measurement for the JSON: null when it was not made (0, or -1 for a failed run).
io::Json measuredOrNull(double v) {
  return v > 0 ? io::Json(v) : io::Json();
}

void checkArgs(const BenchArgs& args) {
  if (args.count == 0 || args.count > UINT32_MAX)
    throw UsageError("--count: expected 1..4294967295 points, got " + std::to_string(args.count));
  if (args.repeat < 1 || args.repeat > 1000)
    throw UsageError("--repeat: expected 1..1000, got " + std::to_string(args.repeat));
  if (!args.json.empty()) io::checkWritable(args.json);
  const auto range = [](const char* name, int v, int hi) {
    if (v < 1 || v > hi)
      throw UsageError(std::string(name) + ": expected 1.." + std::to_string(hi) + ", got " +
                       std::to_string(v));
  };
  range("--render-frames", args.render.frames, 1000);
  range("--sequence-frames", args.render.sequenceFrames, 10000);
  range("--sequences", args.render.sequenceRounds, 100);
  range("--default-runs", args.defaultRuns, 100);
  range("--png-repeat", args.pngRepeat, 1000);
  if (args.render.points == 0 || args.render.points > UINT32_MAX)
    throw UsageError("--render-points: expected 1..4294967295, got " +
                     std::to_string(args.render.points));
}

int soak(const BenchArgs& args) {
  if (args.soak > scene::kMaxPathFrames)
    throw UsageError("--soak: expected 1.." + std::to_string(scene::kMaxPathFrames) +
                     " frames, got " + std::to_string(args.soak));
  unsigned long w = 0, h = 0;
  char x = 0, extra = 0;
  if (std::sscanf(args.soakSize.c_str(), "%lu%c%lu%c", &w, &x, &h, &extra) != 3 || x != 'x' ||
      w == 0 || h == 0 || w > 16384 || h > 16384)
    throw UsageError("--soak-size: expected WxH with 1..16384 each, got '" + args.soakSize + "'");
  if (!args.json.empty()) io::checkWritable(args.json);
  const SoakResult r = benchSoak(args.device, args.soak, uint32_t(w), uint32_t(h));
  printSoak(r);
  if (!args.json.empty()) {
    io::writeJsonFile(args.json, {{"soak", soakJson(r)}});
    std::printf("wrote   %s\n", args.json.c_str());
  }
  return 0;
}

// The sections that write and read files: stream, mesh, index, level of detail, PNG.
void benchFiles(const BenchArgs& args, io::Json& j) {
  j["stream_over_memory"] = nullptr;
  j["stream_peak_rss_mb"] = nullptr;
  if (!args.skipStream) {
    const StreamBench s = benchStream(args.stream);
    printStreamBench(s);
    addStreamJson(j, s);
  }
  j["mesh"] = nullptr;
  if (!args.skipMesh) {
    std::fprintf(stderr, "bench: mesh loads...\n");
    const std::vector<MeshBenchRow> rows = benchMesh(args.meshTriangles, args.meshRounds);
    printMeshBench(rows, args.meshRounds);
    j["mesh"] = meshBenchJson(rows);
  }
  j["index_mpts_per_s"] = nullptr;
  if (args.indexPoints > 0) {
    const IndexBench b = benchIndex(args.indexPoints);
    printIndexBench(b);
    addIndexJson(j, b);
  }
  if (args.lod.run) {
    const LodBench b = benchLod(args.lod);
    printLodBench(b);
    addLodJson(j, b);
  }
  if (!args.skipPng) {
    std::fprintf(stderr, "bench: PNG encoders...\n");
    const std::vector<PngBenchRow> rows =
        benchPng(args.render.width, args.render.height, args.pngRepeat);
    std::printf(
        "\npng     encoders on generated %ux%u frames, median of %d interleaved rounds, "
        "each against libpng level 1 (every output decoded and compared first):\n",
        args.render.width, args.render.height, args.pngRepeat);
    printPngBench(std::cout, rows);
    j["png"] = pngJson(rows);
  }
}

int bench(BenchArgs args) {
  if (args.soak > 0) return soak(args);
  checkArgs(args);
  args.render.rows = !args.skipRender;
  args.render.sequences = !args.skipRender && !args.skipSequence;
  gpu::Context ctx(contextOptions(args.device));
  std::printf("device  %s\n", ctx.info().name.c_str());
  io::Json j = {{"device", ctx.info().name}, {"results", io::Json::array()}, {"ratios", nullptr}};
  if (!args.skipCull) {
    const CullBench c = benchCull(ctx, args);
    j["results"] = cullRowsJson(c.rows);
    j["ratios"] = ratiosJson(c.ratios);
  }
  if (args.recordChunks > 0) {
    const RecordBench r = benchRecord(ctx, args.recordChunks, args.repeat);
    printRecordBench(r);
    addRecordJson(j, r);
  }
  j["render"] = nullptr;  // null with --no-render
  j["raster_compute_over_pipeline"] = nullptr;
  j["raster_compute32_over_pipeline"] = nullptr;
  j["sequence_fps_compute_over_pipeline"] = nullptr;
  j["default_run_cold_cache_ms"] = nullptr;
  if (!args.skipRender) {
    const RenderBench r = benchRender(ctx, args.render);
    printRenderBench(r);
    j["render"] = renderBenchJson(r);
    j["raster_compute_over_pipeline"] = measuredOrNull(r.rasterOverPipeline("compute"));
    j["raster_compute32_over_pipeline"] = measuredOrNull(r.rasterOverPipeline("compute32"));
    j["sequence_fps_compute_over_pipeline"] = measuredOrNull(r.sequenceComputeOverPipeline());
  }
  if (!args.skipStartup) {
    std::fprintf(stderr, "bench: start-up and the default run...\n");
    const StartupBench s = benchStartup(args.device, args.defaultRuns);
    printStartupBench(s);
    if (j["render"].is_null()) j["render"] = io::Json::object();
    addStartupJson(j["render"], s);
    j["default_run_cold_cache_ms"] = measuredOrNull(s.defaultRunColdMs);
  }
  benchFiles(args, j);
  if (!args.json.empty()) {
    io::writeJsonFile(args.json, j);
    std::printf("wrote   %s\n", args.json.c_str());
  }
  return validationExitCode(ctx, 0);
}

// The options of the stream, mesh, index, LOD and record sections.
void addFileSectionOptions(CLI::App& cmd, BenchArgs& args) {
  cmd.add_option("--stream-points", args.stream.points,
                 "Points of the file rendered loaded whole and streamed")
      ->capture_default_str();
  cmd.add_option("--stream-big-points", args.stream.bigPoints,
                 "Points of the file only streamed, for its peak memory (0: skip)")
      ->capture_default_str();
  cmd.add_flag("--no-stream", args.skipStream, "Skip the stream rows");
  cmd.add_option("--mesh-triangles", args.meshTriangles, "Triangles of the mesh rows' model")
      ->capture_default_str();
  cmd.add_option("--mesh-rounds", args.meshRounds, "Rounds of the mesh rows")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  cmd.add_flag("--no-mesh", args.skipMesh, "Skip the mesh rows");
  cmd.add_option("--index-points", args.indexPoints,
                 "Points of the cloud the index row indexes (0 skips the row)")
      ->capture_default_str();
  cmd.add_flag("--lod-rows", args.lod.run,
               "Run the level-of-detail rows: index two clouds of one surface and draw them "
               "from one camera (minutes at the default sizes; scratch disk ~40 bytes a point)");
  cmd.add_option("--lod-small", args.lod.small, "Points of the LOD rows' small index")
      ->capture_default_str();
  cmd.add_option("--lod-large", args.lod.large, "Points of the LOD rows' large index")
      ->capture_default_str();
  cmd.add_option("--lod-frames", args.lod.frames, "Warm frames the LOD rows time per round")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  cmd.add_option("--record-chunks", args.recordChunks, "Chunks of the record row (0 skips it)")
      ->check(CLI::Range(0, 65536))
      ->capture_default_str();
}

}  // namespace

void addBenchCommand(CLI::App& app, int& exitCode) {
  static BenchArgs args;
  auto* cmd = app.add_subcommand(
      "bench",
      "Measure lookout against baselines measured in the same run, interleaved (a machine\n"
      "that slows down slows every variant alike), medians. Sections, each skippable:\n"
      "  cull      the stable cull kernel (both modes, --count points, half behind the eye)\n"
      "            against a transform-only kernel with no compaction (the device's ceiling),\n"
      "            the peers' atomicAdd-per-point cull and the other work split; both stable\n"
      "            kernels are checked against the CPU first. GPU timestamps of the dispatches.\n"
      "  render    --render-points uniform in the article camera's frustum at 1920x1080, point\n"
      "            size 1, per rasterizer (pipeline, compute, compute32; compute needs 64-bit\n"
      "            atomics): frames/s and GPU cull, raster and copy times, the PNG write; the\n"
      "            raster-stage ratio pipeline ms / compute ms (> 1: compute is faster).\n"
      "  sequence  a --sequence-frames camera path writing PNGs through the writer thread, as\n"
      "            `render --path` does, pipeline against compute in alternating sequences:\n"
      "            end-to-end frames/s and their ratio.\n"
      "  startup   context + pipelines + first frame with empty and warm caches; the default\n"
      "            `lookout` run (a subprocess) with caches warm and disabled\n"
      "            (MESA_SHADER_CACHE_DISABLE=true, LOOKOUT_PIPELINE_CACHE=0), alternating.\n"
      "  stream    a --stream-points .f32 (gen-points) rendered at 1920x1080 by a subprocess,\n"
      "            loaded whole against streamed, alternating: points/s, their ratio, peak\n"
      "            RSS; then a --stream-big-points file streamed (0 skips it), its peak RSS.\n"
      "  mesh      a --mesh-triangles model (a generated grid) as OBJ and binary PLY, loaded as\n"
      "            render loads a mesh file (Assimp), against reading its bytes alone.\n"
      "  record    the host cost of binding and recording a frame per chunk: --record-chunks\n"
      "            chunks of one segment quantum each against the same points in one chunk.\n"
      "  png       the PNG encoders on generated frames against libpng level 1 (bytes, time).\n"
      "About 2-3 minutes at the defaults on a 2-core lavapipe machine, plus about 2 for the\n"
      "200M-point stream (a 2.4 GB scratch file in the temp directory).");
  cmd->add_option("--count", args.count, "Points to cull (default 16M)")->capture_default_str();
  cmd->add_option("--repeat", args.repeat, "Timed rounds of the cull (the median is reported)")
      ->capture_default_str();
  cmd->add_option("--json", args.json, "Also write the results and ratios as JSON");
  cmd->add_option("--render-points", args.render.points, "Points in the render rows and sequences")
      ->capture_default_str();
  cmd->add_option("--render-frames", args.render.frames, "Timed rounds of the render rows")
      ->capture_default_str();
  cmd->add_option("--sequence-frames", args.render.sequenceFrames, "Frames of each sequence")
      ->capture_default_str();
  cmd->add_option("--sequences", args.render.sequenceRounds, "Sequences of each rasterizer")
      ->capture_default_str();
  cmd->add_option("--default-runs", args.defaultRuns, "Default runs of each kind (warm, cold)")
      ->capture_default_str();
  cmd->add_option("--png-repeat", args.pngRepeat, "Rounds of the PNG encoders")
      ->capture_default_str();
  cmd->add_flag("--no-cull", args.skipCull, "Skip the cull section");
  cmd->add_flag("--no-render", args.skipRender, "Skip the render rows and the sequences");
  cmd->add_flag("--no-sequence", args.skipSequence, "Skip the sequences");
  cmd->add_flag("--no-startup", args.skipStartup, "Skip start-up and the default runs");
  cmd->add_flag("--no-png", args.skipPng, "Skip the PNG encoders");
  addFileSectionOptions(*cmd, args);
  cmd->add_option("--soak", args.soak,
                  "Instead of the sections: render N frames of the default scene along a path "
                  "(yaw 0.12 a frame, no PNGs) and report the resident memory and the Vulkan "
                  "objects alive after the first frame, every tenth of the run and at the end")
      ->check(wholeNumber())
      ->type_name("N");
  cmd->add_option("--soak-size", args.soakSize, "The soak's image size")->capture_default_str();
  addDeviceOptions(*cmd, args.device);
  cmd->callback([&exitCode] { exitCode = bench(args); });
}

}  // namespace lookout::app

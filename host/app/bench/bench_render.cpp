#include "app/bench/bench_render.h"
#include "app/bench/bench_util.h"

#include "app/bench/bench_scene.h"
#include "app/cli/stopwatch.h"
#include "app/render/render_path.h"
#include "gpu/renderer.h"
#include "io/png_queue.h"
#include "io/png_write.h"

#include <unistd.h>

#include <algorithm>
#include <cinttypes>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <stdexcept>

namespace lookout::app {

namespace {

namespace fs = std::filesystem;

// The sequences' path: a slow walk into the points, turning left.
constexpr double kPathYawDegrees = 0.25, kPathForward = 0.1;

gpu::ViewSettings benchView(const RenderBenchArgs& args, const BenchFrustum& f) {
  gpu::ViewSettings view;
  view.width = args.width;
  view.height = args.height;
  view.fovYRadians = f.fovYRadians;
  view.pointSize = 1.0f;
  view.depthNear = float(f.nearDepth);
  view.depthFar = float(f.farDepth);
  return view;
}

// One renderer per rasterizer, each with its own copy of the points: switching one renderer's
// compute kind remakes its rasterizer, whose first frame would then be timed.
struct Rasters {
  std::vector<gpu::RasterKind> kinds;
  std::vector<std::unique_ptr<gpu::Renderer>> renderers;
  std::vector<std::unique_ptr<gpu::Points>> points;
  Rasters(const gpu::Context& ctx, const std::vector<glm::vec4>& cloud,
          std::vector<gpu::RasterKind> list)
      : kinds(std::move(list)) {
    for (size_t i = 0; i < kinds.size(); ++i) {
      renderers.push_back(std::make_unique<gpu::Renderer>(ctx));
      points.push_back(std::make_unique<gpu::Points>(ctx));
      points.back()->set(cloud);
    }
  }
  gpu::FrameResult run(size_t i, const gpu::CullParams& params, const gpu::ViewSettings& view) {
    return renderers[i]->run(
        {.points = points[i].get(), .cull = params, .view = view, .raster = kinds[i]});
  }
};

// A frame of rasterizer i, checked: every point kept (the scene is inside the frustum) and drawn
// by the rasterizer asked for.
gpu::FrameResult frame(Rasters& r, size_t i, const gpu::CullParams& params,
                       const gpu::ViewSettings& view) {
  const gpu::FrameResult f = r.run(i, params, view);
  if (f.stats.kept != r.points[i]->count())
    throw std::runtime_error("bench: the cull kept " + std::to_string(f.stats.kept) + " of " +
                             std::to_string(r.points[i]->count()) +
                             " frustum points; not benchmarking");
  if (std::strcmp(f.raster, gpu::rasterKindName(r.kinds[i])) != 0)
    throw std::runtime_error(std::string("bench: asked for the ") +
                             gpu::rasterKindName(r.kinds[i]) + " rasterizer, " + f.raster +
                             " drew; not benchmarking");
  return f;
}

uint64_t pixelsUnlike(std::span<const uint8_t> a, std::span<const uint8_t> b) {
  uint64_t n = 0;
  for (size_t i = 0; i + 3 < a.size() && i + 3 < b.size(); i += 4)
    n += std::memcmp(&a[i], &b[i], 4) != 0;
  return n;
}

// Every rasterizer once to warm up, then `frames` rounds of one frame each, each round starting
// one rasterizer later; the frame's PNG written after it, as a single `lookout render` does.
void measureRows(RenderBench& out, Rasters& r, const gpu::CullParams& params,
                 const gpu::ViewSettings& view, const fs::path& dir) {
  std::vector<uint8_t> reference;
  for (size_t i = 0; i < r.kinds.size(); ++i) {
    frame(r, i, params, view);
    const std::span<const uint8_t> px = r.renderers[i]->pixels();
    if (i == 0) reference.assign(px.begin(), px.end());
    out.differingPixels.push_back(pixelsUnlike(px, reference));
  }
  const size_t k = r.kinds.size();
  std::vector<std::vector<double>> frameMs(k), cull(k), raster(k), copy(k), png(k);
  const std::string pngPath = (dir / "frame.png").string();
  for (int round = 0; round < out.args.frames; ++round) {
    std::fprintf(stderr, "\rbench: render round %d of %d...", round + 1, out.args.frames);
    for (size_t j = 0; j < k; ++j) {
      const size_t i = (size_t(round) + j) % k;
      const gpu::FrameResult f = frame(r, i, params, view);
      frameMs[i].push_back(f.submitToFenceMs);
      cull[i].push_back(f.gpu.cullMs);
      raster[i].push_back(f.gpu.drawMs);
      copy[i].push_back(f.gpu.copyMs);
      const auto t = Clock::now();
      io::writePng(pngPath, r.renderers[i]->pixels(), view.width, view.height);
      png[i].push_back(msSince(t));
    }
  }
  std::fprintf(stderr, "\n");
  for (size_t i = 0; i < k; ++i)
    out.rows.push_back({gpu::rasterKindName(r.kinds[i]), median(frameMs[i]), median(cull[i]),
                        median(raster[i]), median(copy[i]), median(png[i])});
}

// One sequence: frames along the path from the bench camera, each pushed to a PNG writer thread
// two frames deep; frames/s from the first render to the last file written.
double sequenceFps(Rasters& r, size_t i, const gpu::ViewSettings& view, int frames,
                   const fs::path& dir) {
  Camera camera = benchCamera();
  const std::string out = (dir / "seq.png").string();
  io::PngQueue writer(2);
  const auto t = Clock::now();
  for (int n = 1; n <= frames; ++n) {
    yaw(camera, kPathYawDegrees * kPi / 180);
    moveForward(camera, kPathForward);
    r.run(i, gpu::makeCullParams(camera, 0.0f), view);
    if (!writer.push(frameName(out, uint64_t(n), digitsFor(uint64_t(frames))),
                     r.renderers[i]->pixels(), view.width, view.height))
      break;
  }
  writer.finish();  // throws the writer's error
  return frames / (msSince(t) * 1e-3);
}

// Sequences of rasterizers 0 and 1 alternating ABBA: pipeline, compute, compute, pipeline, ...
void measureSequences(RenderBench& out, Rasters& r, const gpu::ViewSettings& view,
                      const fs::path& dir) {
  for (size_t i = 0; i < 2; ++i) out.sequences.push_back({gpu::rasterKindName(r.kinds[i]), {}, 0});
  const int total = 2 * out.args.sequenceRounds;
  for (int s = 0; s < total; ++s) {
    std::fprintf(stderr, "\rbench: sequence %d of %d...", s + 1, total);
    const size_t i = (size_t(s) + size_t(s / 2)) % 2;
    out.sequences[i].fps.push_back(sequenceFps(r, i, view, out.args.sequenceFrames, dir));
  }
  std::fprintf(stderr, "\n");
  for (SequenceRow& row : out.sequences) row.fpsMedian = median(row.fps);
}

}  // namespace

const RasterRow* RenderBench::row(const std::string& raster) const {
  for (const RasterRow& r : rows)
    if (r.raster == raster) return &r;
  return nullptr;
}

double RenderBench::rasterOverPipeline(const std::string& raster) const {
  const RasterRow *p = row("pipeline"), *c = row(raster);
  return p && c && c->rasterMs > 0 ? p->rasterMs / c->rasterMs : 0;
}

double RenderBench::sequenceComputeOverPipeline() const {
  if (sequences.size() != 2 || sequences[0].fpsMedian <= 0) return 0;
  return sequences[1].fpsMedian / sequences[0].fpsMedian;
}

RenderBench benchRender(const gpu::Context& ctx, const RenderBenchArgs& args) {
  RenderBench out;
  out.args = args;
  const BenchFrustum f{kPi / 3, double(args.width) / args.height, 1.0, 40.0};
  const gpu::ViewSettings view = benchView(args, f);
  std::fprintf(stderr, "bench: generating %" PRIu64 " points in the frustum...\n", args.points);
  const std::vector<glm::vec4> points = frustumPoints(args.points, benchCamera(), f);
  const gpu::CullParams params = gpu::makeCullParams(benchCamera(), 0.0f);

  std::vector<gpu::RasterKind> kinds = {gpu::RasterKind::Pipeline};
  if (ctx.features.int64Atomics)
    kinds.push_back(gpu::RasterKind::Compute);
  else
    out.computeSkipped = "the device has no 64-bit storage-buffer atomics";
  kinds.push_back(gpu::RasterKind::Compute32);
  {
    gpu::Renderer probe(ctx);  // what auto picks for this frame
    gpu::Points one(ctx);
    one.set(std::span(points).first(std::min<size_t>(points.size(), 1)));
    out.autoRaster =
        probe.run({.points = &one, .cull = params, .view = view, .raster = gpu::RasterKind::Auto})
            .raster;
  }
  Rasters rasters(ctx, points, kinds);

  const fs::path dir =
      fs::temp_directory_path() / ("lookout-bench-render-" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  try {
    if (args.rows) measureRows(out, rasters, params, view, dir);
    // Pipeline against the compute rasterizer `auto` takes: 64-bit, else 32-bit (kinds[1]).
    if (args.sequences) measureSequences(out, rasters, view, dir);
  } catch (...) {
    std::error_code ec;
    fs::remove_all(dir, ec);
    throw;
  }
  std::error_code ec;
  fs::remove_all(dir, ec);
  return out;
}

void printRenderBench(const RenderBench& r) {
  const RenderBenchArgs& a = r.args;
  if (!r.rows.empty()) {
    std::printf("\nrender  %" PRIu64
                " points uniform in the frustum (view depth 1..40) at %ux%u, point size 1,\n"
                "        median of %d interleaved rounds after a warm-up; GPU timestamps, PNG on "
                "the host:\n",
                a.points, a.width, a.height, a.frames);
    std::printf("%-10s %9s %9s %8s %10s %8s %8s %12s\n", "raster", "frames/s", "frame ms",
                "cull ms", "raster ms", "copy ms", "png ms", "px unlike p.");
    for (size_t i = 0; i < r.rows.size(); ++i) {
      const RasterRow& row = r.rows[i];
      std::printf("%-10s %9.2f %9.1f %8.1f %10.1f %8.1f %8.1f %12" PRIu64 "\n", row.raster.c_str(),
                  row.fps(), row.frameMs, row.cullMs, row.rasterMs, row.copyMs, row.pngMs,
                  i < r.differingPixels.size() ? r.differingPixels[i] : 0);
    }
    std::printf(
        "(frames/s: 1000 / frame ms, the GPU frame without the PNG; px unlike p.: pixels "
        "that differ from the pipeline's image)\n");
    if (!r.computeSkipped.empty()) std::printf("compute skipped: %s\n", r.computeSkipped.c_str());
    std::printf(
        "raster compute / pipeline    %7.2f   (pipeline raster ms / compute raster ms: > 1 "
        "means compute is faster; target >= 5)\n",
        r.rasterOverPipeline("compute"));
    std::printf("raster compute32 / pipeline  %7.2f   (the same for the 32-bit fallback)\n",
                r.rasterOverPipeline("compute32"));
    std::printf("--raster auto draws with %s here\n", r.autoRaster.c_str());
  }
  if (r.sequences.size() == 2) {
    std::printf(
        "\nsequence %d frames of a camera path (yaw %.2f deg + forward %.1f a frame), "
        "PNGs through the writer queue, %d sequence%s each, alternating:\n",
        a.sequenceFrames, kPathYawDegrees, kPathForward, a.sequenceRounds,
        a.sequenceRounds == 1 ? "" : "s");
    for (const SequenceRow& s : r.sequences) {
      std::printf("%-10s %7.2f frames/s (median; runs:", s.raster.c_str(), s.fpsMedian);
      for (const double v : s.fps) std::printf(" %.2f", v);
      std::printf(")\n");
    }
    std::printf(
        "sequence %s / pipeline  %7.2f   (frames/s ratio: > 1 means compute is faster; "
        "target >= 3)\n",
        r.sequences[1].raster.c_str(), r.sequenceComputeOverPipeline());
  }
}

io::Json renderBenchJson(const RenderBench& r) {
  io::Json j = {{"points", r.args.points},
                {"width", r.args.width},
                {"height", r.args.height},
                {"frames", r.args.frames},
                {"raster", r.autoRaster}};
  if (const RasterRow* a = r.row(r.autoRaster)) {
    j["fps"] = a->fps();
    j["frame_ms_median"] = a->frameMs;
    j["gpu_cull_ms"] = a->cullMs;
    j["gpu_draw_ms"] = a->rasterMs;
    j["gpu_copy_ms"] = a->copyMs;
    j["png_ms"] = a->pngMs;
  }
  io::Json rows = io::Json::array();
  for (size_t i = 0; i < r.rows.size(); ++i) {
    const RasterRow& row = r.rows[i];
    rows.push_back({{"raster", row.raster},
                    {"fps", row.fps()},
                    {"frame_ms", row.frameMs},
                    {"cull_ms", row.cullMs},
                    {"raster_ms", row.rasterMs},
                    {"copy_ms", row.copyMs},
                    {"png_ms", row.pngMs},
                    {"pixels_unlike_pipeline", r.differingPixels[i]}});
  }
  j["rasters"] = rows;
  if (!r.computeSkipped.empty()) j["compute_skipped"] = r.computeSkipped;
  if (r.sequences.size() == 2) {
    io::Json seq = io::Json::array();
    for (const SequenceRow& s : r.sequences)
      seq.push_back({{"raster", s.raster}, {"fps_median", s.fpsMedian}, {"fps", s.fps}});
    j["sequence"] = {{"frames", r.args.sequenceFrames},
                     {"rounds", r.args.sequenceRounds},
                     {"path_yaw_degrees_per_frame", kPathYawDegrees},
                     {"path_forward_per_frame", kPathForward},
                     {"rows", seq}};
  }
  return j;
}

}  // namespace lookout::app

#include "app/verify/verify_raster.h"

#include "app/verify/verify_raster_scenes.h"
#include "cpu/raster.h"
#include "gpu/compute_raster.h"
#include "gpu/renderer.h"

#include <algorithm>
#include <cinttypes>
#include <cstdio>
#include <cstring>
#include <optional>
#include <string>

namespace lookout::app {

namespace {

// Where a kernel first left a word other than the CPU's.
struct Difference {
  std::string scene;
  float pointSize;
  uint32_t col, row;
  glm::uvec2 gpu, cpu;
};

struct KernelTally {
  gpu::RasterKind kind;
  uint64_t frames = 0, pixels = 0, differ = 0;
  std::optional<Difference> first;
};

// "view z 0x40a00000 (5), depth 0x3f7d70a4 (0.99)" or "empty".
std::string describeWord(glm::uvec2 w) {
  if (w.x == gpu::kRasterEmpty && w.y == gpu::kRasterEmpty) return "empty";
  float depth, viewZ;
  std::memcpy(&depth, &w.y, sizeof(depth));
  std::memcpy(&viewZ, &w.x, sizeof(viewZ));
  char text[128];
  std::snprintf(text, sizeof(text), "view z 0x%08x (%.9g), depth 0x%08x (%.9g)", w.x, double(viewZ),
                w.y, double(depth));
  return text;
}

// The size the compute rasterizer draws with (ComputeRaster::params): clamped to the device's
// range, 1 without largePoints.
float drawnPointSize(const gpu::Context& ctx, float size) {
  return ctx.features.largePoints ? std::min(size, ctx.properties.limits.pointSizeRange[1]) : 1.0f;
}

// The compute kernels this device can run: the 32-bit fallback always, the 64-bit one with
// shaderBufferInt64Atomics.
std::vector<gpu::RasterKind> computeKernels(const gpu::Context& ctx) {
  std::vector<gpu::RasterKind> kinds;
  if (ctx.features.int64Atomics) kinds.push_back(gpu::RasterKind::Compute);
  kinds.push_back(gpu::RasterKind::Compute32);
  return kinds;
}

void useScene(gpu::Points& points, const gpu::Context& ctx, const RasterScene& scene) {
  gpu::CullLimits limits = gpu::cullLimitsOf(ctx);
  if (scene.seams) {
    limits.maxBindingBytes = 3 * gpu::kPointsPerSegment * sizeof(glm::vec4);
    limits.maxGroups = 2;  // and the splat's grid loops over its slots
  }
  points.setLimits(limits);
  points.set(scene.points);
}

void compareWords(KernelTally& t, std::span<const glm::uvec2> gpuWords,
                  const std::vector<glm::uvec2>& cpuWords, const RasterScene& scene,
                  float pointSize) {
  ++t.frames;
  t.pixels += cpuWords.size();
  if (gpuWords.size() != cpuWords.size()) {  // no words came back: every pixel differs
    t.differ += cpuWords.size();
    if (!t.first) t.first = Difference{scene.name, pointSize, 0, 0, {}, cpuWords[0]};
    return;
  }
  for (size_t i = 0; i < cpuWords.size(); ++i) {
    if (gpuWords[i] == cpuWords[i]) continue;
    ++t.differ;
    if (!t.first)
      t.first = Difference{
          scene.name,  pointSize,  uint32_t(i % scene.view.width), uint32_t(i / scene.view.width),
          gpuWords[i], cpuWords[i]};
  }
}

// The CPU's words for each scene at each size, printing a line per scene.
std::vector<std::vector<glm::uvec2>> referenceWords(gpu::Renderer& renderer, gpu::Points& points,
                                                    const gpu::Context& ctx,
                                                    const std::vector<RasterScene>& scenes) {
  std::vector<std::vector<glm::uvec2>> frames;
  for (const RasterScene& scene : scenes) {
    useScene(points, ctx, scene);
    gpu::CullOutput survivors;
    const CullStats stats =
        renderer.run({.points = &points, .cull = scene.params, .survivors = &survivors}).stats;
    std::printf("scene   %-21s %3ux%-3u sizes", scene.name.c_str(), scene.view.width,
                scene.view.height);
    for (float size : scene.sizes) std::printf(" %g", double(size));
    std::printf(": %" PRIu64 " points, %" PRIu64 " survive the cull (%s)\n", stats.pointsIn,
                stats.kept, scene.params.cullMode == gpu::kCullModeFrustum ? "frustum" : "behind");
    for (float size : scene.sizes) {
      cpu::RasterInput in;
      in.survivors = survivors.survivors;
      in.drawCmds = survivors.drawCmds;
      gpu::ViewSettings view = scene.view;
      view.pointSize = size;
      in.projection = gpu::projection(view);
      in.pointSize = drawnPointSize(ctx, size);
      in.width = view.width;
      in.height = view.height;
      in.subpixels = gpu::ComputeRaster::subpixels(ctx);
      in.clipXY = ctx.pointsClippedAtSides;
      frames.push_back(cpu::rasterize(in));
    }
  }
  return frames;
}

}  // namespace

int verifyRaster(uint32_t seed, const Camera& cam, const DeviceArgs& device) {
  gpu::Context ctx(contextOptions(device));
  const std::vector<RasterScene> scenes = makeRasterScenes(seed, cam);
  size_t frames = 0;
  for (const RasterScene& s : scenes) frames += s.sizes.size();
  std::printf("verify  raster: %zu scenes, %zu frames, seed %u, device %s\n", scenes.size(), frames,
              seed, ctx.info().name.c_str());
  // One renderer for every scene and kernel: each pipeline is made once.
  gpu::Renderer renderer(ctx);
  gpu::Points points(ctx);
  // The cull's output order is stable: the same survivors for every kernel.
  const std::vector<std::vector<glm::uvec2>> reference =
      referenceWords(renderer, points, ctx, scenes);
  uint64_t pixels = 0, lit = 0;
  for (const std::vector<glm::uvec2>& words : reference)
    for (const glm::uvec2& w : words) {
      ++pixels;
      lit += w.y != gpu::kRasterEmpty;
    }

  std::vector<KernelTally> tallies;
  for (gpu::RasterKind kind : computeKernels(ctx)) {
    KernelTally t{kind};
    size_t frame = 0;
    for (const RasterScene& scene : scenes) {
      useScene(points, ctx, scene);
      for (float size : scene.sizes) {
        gpu::ViewSettings view = scene.view;
        view.pointSize = size;
        renderer.run({.points = &points,
                      .cull = scene.params,
                      .view = view,
                      .raster = kind,
                      .rasterWords = true});
        compareWords(t, renderer.rasterWords(), reference[frame++], scene, size);
      }
    }
    tallies.push_back(t);
  }

  std::printf("cpu     reference (host/cpu/raster.cpp): %" PRIu64 " pixels, %" PRIu64
              " lit, %.1f%%\n",
              pixels, lit, pixels ? 100.0 * double(lit) / double(pixels) : 0.0);
  const gpu::RasterKind chosen =
      ctx.features.int64Atomics ? gpu::RasterKind::Compute : gpu::RasterKind::Compute32;
  bool all = true;
  for (const KernelTally& t : tallies) {
    all = all && t.differ == 0;
    std::printf("gpu     %s%s: %" PRIu64 " frames, %" PRIu64 " pixels\n",
                gpu::rasterKindName(t.kind), t.kind == chosen ? " (the one auto uses here)" : "",
                t.frames, t.pixels);
    std::printf("result  %s: %" PRIu64
                " pixels differ from the CPU reference (word for word: payload and depth bits)\n",
                t.differ ? "MISMATCH" : "MATCH", t.differ);
    if (t.first)
      std::printf("first   scene '%s', size %g, pixel (%u, %u): gpu %s; cpu %s\n",
                  t.first->scene.c_str(), double(t.first->pointSize), t.first->col, t.first->row,
                  describeWord(t.first->gpu).c_str(), describeWord(t.first->cpu).c_str());
  }
  return validationExitCode(ctx, all ? 0 : 1);
}

}  // namespace lookout::app

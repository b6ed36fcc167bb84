#include "app/bench/bench_soak.h"

#include "app/cli/camera_options.h"
#include "app/render/render_frame.h"
#include "math/move.h"
#include "scene/scene_source.h"
#include "vk/live_objects.h"
#include "vk/memory_blocks.h"

#include <unistd.h>

#include <cinttypes>
#include <cstdio>
#include <optional>

namespace lookout::app {

namespace {

double residentMb() {
  std::FILE* f = std::fopen("/proc/self/statm", "r");
  if (!f) return 0;
  unsigned long long size = 0, resident = 0;
  const int n = std::fscanf(f, "%llu %llu", &size, &resident);
  std::fclose(f);
  return n == 2 ? double(resident) * double(::sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0) : 0;
}

}  // namespace

SoakResult benchSoak(const DeviceArgs& device, uint64_t frames, uint32_t width, uint32_t height) {
  const scene::SceneSource source = scene::loadScene("default", "");
  gpu::Context ctx(contextOptions(device));
  gpu::Renderer renderer(ctx);
  gpu::Points points(ctx);
  std::optional<gpu::Objects> objects;
  gpu::DrawPath path = gpu::DrawPath::PerObjectFallback;
  if (source.hasObjects) {
    objects.emplace(ctx, source.meshes);
    if (objects->supports(gpu::DrawPath::IndirectCount)) path = gpu::DrawPath::IndirectCount;
  }
  points.set(source.scene.points);
  if (objects) objects->set(source.objects.spheres, source.objects.meshIds);
  const Gpu g{ctx, renderer, points, objects ? &*objects : nullptr, path, gpu::RasterKind::Pipeline,
              {}};

  gpu::ViewSettings view;
  view.width = width;
  view.height = height;
  Camera camera = makeCamera(kArticleEye, kArticleTarget, glm::dvec3(0, 1, 0));
  applyMove(camera, moveFrom(Move::Pitch, kArticlePitchDegrees));
  const Move turn = moveFrom(Move::Yaw, 0.12);

  SoakResult r{width, height, ctx.memoryBlocks->touchesMemory(), {}, {}};
  for (uint64_t i = 1; i <= kSoakWarmupFrames; ++i) {
    applyMove(camera, turn);
    renderFrame(g, frameInputs(camera, CullSettings{}, view, ObserverMode::None, source));
    if (i == 1 || i == kSoakWarmupFrames)
      r.warmup.push_back({i, residentMb(), gpu::liveVulkanObjects()});
  }
  const uint64_t every = frames >= 10 ? frames / 10 : 1;
  for (uint64_t i = 1; i <= frames; ++i) {
    applyMove(camera, turn);
    renderFrame(g, frameInputs(camera, CullSettings{}, view, ObserverMode::None, source));
    if (i != 1 && i % every != 0 && i != frames) continue;
    r.samples.push_back({i, residentMb(), gpu::liveVulkanObjects()});
    std::fprintf(stderr, "soak: frame %" PRIu64 "/%" PRIu64 "  RSS %.1f MiB\n", i, frames,
                 r.samples.back().rssMb);
  }
  return r;
}

void printSoak(const SoakResult& r) {
  const SoakSample& a = r.samples.front();
  const SoakSample& b = r.samples.back();
  std::printf("soak    %" PRIu64 " frames of the default scene at %ux%u, yaw 0.12 a frame; %s\n",
              b.frame, r.width, r.height,
              r.touched ? "device memory made resident when allocated (a CPU device)"
                        : "device memory as the driver gives it");
  const SoakSample& w0 = r.warmup.front();
  const SoakSample& w1 = r.warmup.back();
  std::printf("warm-up %" PRIu64
              " frames first: RSS %.1f MiB after the first, %.1f after the last "
              "(%+.1f MiB, once: llvmpipe's per-frame blocks at their high-water mark, which "
              "lookout's malloc thresholds keep resident, host/app/main.cpp)\n",
              w1.frame, w0.rssMb, w1.rssMb, w1.rssMb - w0.rssMb);
  for (const SoakSample& s : r.samples)
    std::printf("        frame %7" PRIu64 ": RSS %8.1f MiB, %" PRId64 " Vulkan objects\n", s.frame,
                s.rssMb, s.vkObjects);
  const double perFrame = b.frame > a.frame ? r.growthMb() * 1024.0 / double(b.frame - a.frame) : 0;
  std::printf("        RSS %.1f -> %.1f MiB from frame %" PRIu64 " to %" PRIu64
              ": growth %.2f MiB (%.3f KiB a frame), %.2f of the %.2f MiB (5 MB) allowed "
              "(target < 1)\n",
              a.rssMb, b.rssMb, a.frame, b.frame, r.growthMb(), perFrame,
              r.growthMb() / kSoakTargetMib, kSoakTargetMib);
  std::printf("        Vulkan objects %" PRId64 " -> %" PRId64 " (%+" PRId64 "; target +0)\n",
              a.vkObjects, b.vkObjects, b.vkObjects - a.vkObjects);
}

io::Json soakJson(const SoakResult& r) {
  io::Json samples = io::Json::array();
  for (const SoakSample& s : r.samples)
    samples.push_back({{"frame", s.frame}, {"rss_mb", s.rssMb}, {"vulkan_objects", s.vkObjects}});
  return {{"width", r.width},
          {"height", r.height},
          {"memory_touched_at_allocation", r.touched},
          {"warmup_frames", r.warmup.back().frame},
          {"warmup_rss_mb", {r.warmup.front().rssMb, r.warmup.back().rssMb}},
          {"samples", samples},
          {"rss_start_mb", r.samples.front().rssMb},
          {"rss_end_mb", r.samples.back().rssMb},
          {"rss_growth_mb", r.growthMb()},
          {"rss_growth_over_target", r.growthMb() / kSoakTargetMib},
          {"vulkan_objects_start", r.samples.front().vkObjects},
          {"vulkan_objects_end", r.samples.back().vkObjects},
          {"vulkan_objects_change", r.samples.back().vkObjects - r.samples.front().vkObjects}};
}

}  // namespace lookout::app

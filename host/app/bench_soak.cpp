#include "app/bench_soak.h"

#include "app/camera_options.h"
#include "app/render_frame.h"
#include "gpu/owned.h"
#include "math/move.h"
#include "scene/scene_source.h"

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
  gpu::PointRenderer renderer(ctx);
  std::optional<gpu::ObjectRenderer> objects;
  gpu::DrawPath path = gpu::DrawPath::PerObjectFallback;
  if (source.hasObjects) {
    objects.emplace(ctx, source.meshes);
    if (objects->supports(gpu::DrawPath::IndirectCount)) path = gpu::DrawPath::IndirectCount;
  }
  renderer.setPoints(source.scene.points);
  if (objects) objects->setObjects(source.objects.spheres, source.objects.meshIds);
  const Gpu g{ctx, renderer, objects ? &*objects : nullptr, path};

  gpu::ViewSettings view;
  view.width = width;
  view.height = height;
  Camera camera = makeCamera(kArticleEye, kArticleTarget, glm::dvec3(0, 1, 0));
  applyMove(camera, moveFrom(Move::Pitch, kArticlePitchDegrees));
  const Move turn = moveFrom(Move::Yaw, 0.12);

  SoakResult r{width, height, {}};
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

const SoakSample* SoakResult::afterTurn() const {
  for (const SoakSample& s : samples)
    if (s.frame >= kSoakTurnFrames && &s != &samples.back()) return &s;
  return nullptr;
}

void printSoak(const SoakResult& r) {
  const SoakSample& a = r.samples.front();
  const SoakSample& b = r.samples.back();
  std::printf("soak    %" PRIu64 " frames of the default scene at %ux%u, yaw 0.12 a frame\n",
              b.frame, r.width, r.height);
  for (const SoakSample& s : r.samples)
    std::printf("        frame %7" PRIu64 ": RSS %8.1f MiB, %" PRId64 " Vulkan objects\n", s.frame,
                s.rssMb, s.vkObjects);
  const double perFrame = b.frame > a.frame ? r.growthMb() * 1024.0 / double(b.frame - a.frame) : 0;
  std::printf("        growth %.1f MiB from frame 1 (%.2f KiB a frame), Vulkan objects %+" PRId64
              "\n",
              r.growthMb(), perFrame, b.vkObjects - a.vkObjects);
  if (const SoakSample* t = r.afterTurn())
    std::printf("        after the first whole turn (frame %" PRIu64 "): %.2f MiB in %" PRIu64
                " frames (%.3f KiB a frame), Vulkan objects %+" PRId64 "\n",
                t->frame, b.rssMb - t->rssMb, b.frame - t->frame,
                (b.rssMb - t->rssMb) * 1024.0 / double(b.frame - t->frame),
                b.vkObjects - t->vkObjects);
}

io::Json soakJson(const SoakResult& r) {
  io::Json samples = io::Json::array();
  for (const SoakSample& s : r.samples)
    samples.push_back({{"frame", s.frame}, {"rss_mb", s.rssMb}, {"vulkan_objects", s.vkObjects}});
  return {{"width", r.width},
          {"height", r.height},
          {"samples", samples},
          {"rss_growth_mb", r.growthMb()},
          {"vulkan_objects_change", r.samples.back().vkObjects - r.samples.front().vkObjects},
          {"rss_growth_after_first_turn_mb",
           r.afterTurn() ? io::Json(r.samples.back().rssMb - r.afterTurn()->rssMb) : io::Json()}};
}

}  // namespace lookout::app

// `lookout render` (and `lookout` with no arguments): the default scene from the camera, culled
// and drawn on the GPU, written as a PNG.
#include "app/camera_options.h"
#include "app/commands.h"
#include "app/gpu_session.h"
#include "app/report.h"
#include "gpu/context.h"
#include "gpu/point_renderer.h"
#include "io/atomic_file.h"
#include "io/png_write.h"
#include "scene/default_scene.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace lookout::app {

namespace {

struct RenderArgs {
  std::string scene = "default";
  std::string size = "1280x720";
  double fovDegrees = 60.0;
  double nearPlane = 0.05, farPlane = 500.0;
  double tolerance = 0.0;
  std::string mode = "behind";
  float pointSize = 2.0f;
  std::string out = "lookout.png";
  std::string stats;
  DeviceArgs device;
  CameraArgs camera;
};

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

void parseSize(const std::string& text, uint32_t& w, uint32_t& h) {
  unsigned long pw = 0, ph = 0;
  char x = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%lu%c%lu%c", &pw, &x, &ph, &extra) != 3 ||
      (x != 'x' && x != 'X') || pw == 0 || ph == 0 || pw > 16384 || ph > 16384)
    throw std::invalid_argument("--size: expected WxH with 1..16384 each (e.g. 1280x720), got '" +
                                text + "'");
  w = uint32_t(pw);
  h = uint32_t(ph);
}

void writeStatsJson(const std::string& path, const CameraSetup& cam, const gpu::FrameResult& f,
                    const std::vector<std::pair<const char*, double>>& stages) {
  io::writeAtomically(path, [&](std::FILE* out) {
    const glm::dvec3 o = lookout::out(cam.final.R);
    std::fprintf(out, "{\n  \"eye\": [%.17g, %.17g, %.17g],\n", cam.final.eye.x, cam.final.eye.y,
                 cam.final.eye.z);
    std::fprintf(out, "  \"out\": [%.17g, %.17g, %.17g],\n", o.x, o.y, o.z);
    std::fprintf(out, "  \"stats\": %s,\n", cullStatsJson(f.stats).c_str());
    if (f.gpu.valid)
      std::fprintf(out, "  \"gpu_ms\": {\"cull\": %.3f, \"draw\": %.3f, \"copy\": %.3f},\n",
                   f.gpu.cullMs, f.gpu.drawMs, f.gpu.copyMs);
    std::fprintf(out, "  \"compute_invocations\": %llu,\n  \"stages_ms\": {",
                 (unsigned long long)f.computeInvocations);
    for (size_t i = 0; i < stages.size(); ++i)
      std::fprintf(out, "%s\"%s\": %.3f", i ? ", " : "", stages[i].first, stages[i].second);
    std::fprintf(out, "}\n}\n");
  });
}

int render(const RenderArgs& args, const CameraSetup& cam) {
  const auto start = Clock::now();
  gpu::ViewSettings view;
  parseSize(args.size, view.width, view.height);
  if (!(args.fovDegrees > 0.0 && args.fovDegrees < 180.0))
    throw std::invalid_argument("--fov: expected degrees in (0, 180), got " +
                                std::to_string(args.fovDegrees));
  if (!(args.nearPlane > 0.0 && args.farPlane > args.nearPlane))
    throw std::invalid_argument("--near/--far: expected 0 < near < far, got near " +
                                std::to_string(args.nearPlane) + ", far " +
                                std::to_string(args.farPlane));
  if (!(args.pointSize >= 1.0f && args.pointSize <= 64.0f))
    throw std::invalid_argument("--point-size: expected 1..64 pixels, got " +
                                std::to_string(args.pointSize));
  parseCullMode(args.mode);  // a bad --mode fails before any work
  if (args.scene != "default")
    throw std::invalid_argument("--scene: unknown scene '" + args.scene +
                                "' (this version has: default)");
  view.fovYRadians = args.fovDegrees * 3.14159265358979323846 / 180.0;
  view.nearPlane = float(args.nearPlane);
  view.farPlane = float(args.farPlane);
  view.pointSize = args.pointSize;
  // Fail on an unwritable output before any GPU work.
  io::checkWritable(args.out);
  if (!args.stats.empty()) io::checkWritable(args.stats);

  std::vector<std::pair<const char*, double>> stages;
  auto t = Clock::now();
  const scene::PointScene scene = scene::makeDefaultScene();
  stages.emplace_back("scene", msSince(t));
  // The colour ramp spans the scene as seen from the eye; most of what is visible lies well
  // inside the farthest corner of the bounds.
  const glm::vec3 eye(cam.final.eye);
  view.depthNear = 0.0f;
  view.depthFar = 0.6f * glm::length(glm::max(glm::abs(scene.boundsMin - eye),
                                              glm::abs(scene.boundsMax - eye)));

  t = Clock::now();
  gpu::Context ctx(contextOptions(args.device));
  gpu::PointRenderer renderer(ctx);
  stages.emplace_back("vulkan_init", msSince(t));

  t = Clock::now();
  renderer.setPoints(scene.points);
  stages.emplace_back("upload", msSince(t));

  t = Clock::now();
  const gpu::CullParams params =
      parseCullMode(args.mode) == gpu::kModeFrustum
          ? gpu::makeFrustumParams(cam.final, float(std::max(args.tolerance, args.nearPlane)),
                                   float(args.farPlane), view.fovYRadians,
                                   double(view.width) / view.height)
          : gpu::makeCullParams(cam.final, float(args.tolerance));
  const gpu::FrameResult frame = renderer.render(params, view);
  stages.emplace_back("gpu_frame", msSince(t));

  t = Clock::now();
  io::writePng(args.out, renderer.pixels(), view.width, view.height);
  stages.emplace_back("png", msSince(t));

  const glm::dvec3 o = lookout::out(cam.final.R), u = lookout::up(cam.final.R),
                   r = lookout::right(cam.final.R);
  std::printf(
      "camera  eye (%.4g, %.4g, %.4g)  Out (%.4f, %.4f, %.4f)  Up (%.4f, %.4f, %.4f)  "
      "Right (%.4f, %.4f, %.4f)\n",
      cam.final.eye.x, cam.final.eye.y, cam.final.eye.z, o.x, o.y, o.z, u.x, u.y, u.z, r.x, r.y,
      r.z);
  if (cam.final.fallbackAxis)
    std::printf("note    World Up was parallel to Out; used (%g, %g, %g) instead\n",
                cam.final.fallbackAxis->x, cam.final.fallbackAxis->y, cam.final.fallbackAxis->z);
  std::printf("device  %s%s\n", ctx.info().name.c_str(),
              ctx.validationEnabled() ? " (validation: core + synchronization)" : "");
  printCullStats(stdout, frame.stats);
  std::printf("time    ");
  for (const auto& [name, ms] : stages) std::printf("%s %.1f ms  ", name, ms);
  std::printf("\n");
  printGpuTimes(stdout, frame, true);
  stages.emplace_back("total", msSince(start));
  if (!args.stats.empty()) writeStatsJson(args.stats, cam, frame, stages);
  std::printf("wrote   %s (%ux%u) in %.0f ms\n", args.out.c_str(), view.width, view.height,
              msSince(start));

  return validationExitCode(ctx, 0);
}

void addRenderOptions(CLI::App* cmd, RenderArgs& a) {
  cmd->add_option("--scene", a.scene, "Scene to draw (this version: default)")
      ->capture_default_str();
  cmd->add_option("--size", a.size, "Image size WxH in pixels")->capture_default_str();
  cmd->add_option("--fov", a.fovDegrees, "Vertical field of view, degrees")->capture_default_str();
  cmd->add_option("--near", a.nearPlane, "Near clip distance for drawing")->capture_default_str();
  cmd->add_option("--far", a.farPlane, "Far clip distance for drawing")->capture_default_str();
  cmd->add_option("--tolerance", a.tolerance,
                  "Cull tolerance t: keep a point iff (p - eye).Out > t (the article's 0 = behind "
                  "the camera)")
      ->capture_default_str();
  cmd->add_option("--mode", a.mode,
                  "Cull mode: behind (the article's test) or frustum (also the far plane and the "
                  "four sides of the view; t is at least --near)")
      ->capture_default_str();
  cmd->add_option("--point-size", a.pointSize,
                  "Point size in pixels (clamped to the device's range)")
      ->capture_default_str();
  cmd->add_option("--out", a.out, "Output PNG (written atomically)")->capture_default_str();
  cmd->add_option("--stats", a.stats, "Also write counts and per-stage times as JSON");
  addDeviceOptions(*cmd, a.device);
  addCameraOptions(*cmd, a.camera);
}

}  // namespace

void addRenderCommand(CLI::App& app, int& exitCode) {
  static RenderArgs args;
  auto* cmd = app.add_subcommand(
      "render",
      "Cull and draw the scene on the GPU from the camera and write a PNG.\n"
      "The host builds R and Tr as the article does; cull_points.comp keeps points with\n"
      "(p - eye).Out > t and writes a VkDrawIndirectCommand; the draw reads it directly.");
  addRenderOptions(cmd, args);
  cmd->callback([cmd, &exitCode] { exitCode = render(args, buildCamera(*cmd, args.camera)); });
}

int runDefaultRender() {
  // The same path as `lookout render` with every option at its default.
  CLI::App app;
  RenderArgs args;
  addRenderOptions(&app, args);
  app.parse(std::vector<std::string>{});
  try {
    return render(args, buildCamera(app, args.camera));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "lookout: %s\n", e.what());
    return 2;
  }
}

}  // namespace lookout::app

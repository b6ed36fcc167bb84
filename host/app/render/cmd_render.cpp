// `lookout render` (and `lookout` with no arguments): a scene (an embedded one, a point file or
// an OBJ mesh) culled and drawn on the GPU from the camera, written as a PNG; with --path, a
// numbered sequence of PNGs along a camera path (scene/camera_path.h). Scenes with objects
// (objects, mix, a mesh file) add their Objects, culled and drawn in the same frame as the
// points: points and meshes in one image with one depth buffer.
//
// This file is the order of the calls: the options are app/render/render_options.h, the scene
// comes from scene/scene_source.h, a frame's GPU work from app/render/render_frame.h, its files
// from app/render/frame_files.h, a sequence from app/render/render_path.h, a streamed file from
// app/render/render_stream.h, the lines and the --stats JSON from app/render/render_report.h.
//
// A sequence reuses one Context and one Renderer: the device, pipelines, buffers and
// command buffers are made once and the points uploaded once; each frame only rewrites the
// camera uniform and re-records the commands.
#include "app/cli/axes_options.h"
#include "app/cli/camera_file.h"
#include "app/cli/camera_options.h"
#include "app/cli/commands.h"
#include "app/cli/cull_options.h"
#include "app/cli/gpu_session.h"
#include "app/cli/interrupt.h"
#include "app/cli/report.h"
#include "app/cli/stopwatch.h"
#include "app/cli/usage_error.h"
#include "app/cli/view_options.h"
#include "app/render/frame_files.h"
#include "app/render/frame_outputs.h"
#include "app/render/index_scene.h"
#include "app/render/render_frame.h"
#include "app/render/render_options.h"
#include "app/render/render_path.h"
#include "app/render/render_report.h"
#include "app/render/render_stream.h"
#include "app/render/scene_view.h"
#include "app/trace/trace.h"
#include "app/trace/trace_render.h"
#include "io/atomic_file.h"
#include "scene/camera_path.h"
#include "scene/scene_source.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <stdexcept>

namespace lookout::app {

namespace {

// The points' and the objects' cull of a frame share mode, planes and tolerance; frustum mode's
// tolerance is at least --near.
CullSettings cullSettings(const RenderArgs& args, const gpu::ViewSettings& view) {
  if (!std::isfinite(args.tolerance))  // a NaN t keeps nothing: an empty image, silently
    throw UsageError("--tolerance: expected a finite number, got " +
                     std::to_string(args.tolerance));
  CullSettings s;
  s.mode = args.mode;
  s.tolerance = float(args.tolerance);
  if (s.mode == CullMode::Frustum) {
    s.tolerance = float(std::max(args.tolerance, double(view.nearPlane)));
    s.far = view.farPlane;
    s.fovY = view.fovYRadians;
    s.aspect = double(view.width) / view.height;
    s.orthoWidth = view.orthoWidth;
  }
  return s;
}

ObserverMode observerMode(const std::string& observer) {
  if (observer.empty()) return ObserverMode::None;
  return observer == "only" ? ObserverMode::Only : ObserverMode::SideBySide;  // CLI11 checked it
}

// --- one frame ---------------------------------------------------------------------------------

// The lines of a single frame: its camera (and observer), device, scene, counts and stages.
void printFrameReport(const Camera& camera, const FrameInputs& in, const scene::SceneSource& source,
                      const Gpu& g, const gpu::FrameResult& frame, const Stages& stages) {
  printCamera("camera", camera, source.axes);
  if (in.observer) {
    Camera observer = in.observer->camera;  // placed relative to the scene's origin
    observer.eye += source.scene.origin;
    printCamera("observer", observer, source.axes);
  }
  printDevice(g.ctx);
  printSceneNote(source);
  printFrameStats(source, frame);
  printStages(stages);
  printGpuTimes(stdout, frame, true);
}

// The frame's files all or none (frame_files.h), the trace after them. A stop signal during the
// frame drops it: nothing is written. `camera`: setup.final, or the camera --fit chose.
int renderOne(const RenderArgs& args, const CameraSetup& setup, const Camera& camera,
              const gpu::ViewSettings& view, const scene::SceneSource& source, const Gpu& g,
              Stages& stages, Clock::time_point start) {
  const StopOnSignal stopOnSignal;
  const ObserverMode mode = observerMode(args.observer);
  const FrameInputs in = frameInputs(camera, cullSettings(args, view), view, mode, source);
  auto t = Clock::now();
  const gpu::FrameResult frame = renderFrame(g, in);
  stages.emplace_back("gpu_frame", msSince(t));
  if (const int signal = StopOnSignal::received()) {
    std::fprintf(stderr, "lookout: stopped by %s; wrote nothing\n", signalName(signal));
    return 128 + signal;
  }

  t = Clock::now();
  std::vector<uint8_t> scratch, shaded;
  const FrameOutputs outputs = frameOutputs(args.outputs);
  const FrameData data = frameData(outputs, g.renderer, in.view);
  const OutImage image =
      shadeImage(outputs, data, outImage(mode, g.renderer, in.view, scratch), shaded);
  FrameFiles files;
  files.writeImages(args.out, image, outputs, data);
  stages.emplace_back("png", msSince(t));
  std::optional<TraceOutput> trace;
  if (!args.trace.empty()) {
    t = Clock::now();
    trace.emplace(args.trace);
    traceRenderFrame(trace->dir(), setup, camera, in, source, g);
    if (g.index) g.index->writeTrace(trace->dir());
    stages.emplace_back("trace", msSince(t));
  }

  printFrameReport(camera, in, source, g, frame, stages);
  if (g.index) g.index->printLine();
  stages.emplace_back("total", msSince(start));
  io::Json stats = frameStatsJson(fileCamera(camera, source.axes), frame, stages);
  if (g.index) stats["index"] = g.index->statsJson();
  files.writeStats(args.stats, stats);
  files.writeCamera(args.cameraFile.cameraOut,
                    cameraRecord(fileCamera(camera, source.axes), view, args.view.fovDegrees));
  files.commit();
  if (trace) trace->commit();
  std::printf("wrote   %s (%ux%u%s) in %.0f ms\n", args.out.c_str(), image.width, image.height,
              mode == ObserverMode::None   ? ""
              : mode == ObserverMode::Only ? ", the observer's view"
                                           : ", the camera's view | the observer's",
              msSince(start));
  for (const std::string& line : files.lines()) std::printf("%s\n", line.c_str());
  if (!args.trace.empty())
    std::printf(
        "trace   %s/: camera.json, points, segments, survivors, %s%simages (docs/trace.md)\n",
        args.trace.c_str(), source.hasObjects ? "objects, " : "", g.index ? "nodes.csv, " : "");
  return validationExitCode(g.ctx, 0);
}

// --- the command -----------------------------------------------------------------------------

// --draw-path: count when asked, or (auto) when the device has drawIndirectCount.
gpu::DrawPath drawPathFor(const std::string& drawPath, const gpu::Objects& objects) {
  const gpu::DrawPath path =
      drawPath == "count" || (drawPath == "auto" && objects.supports(gpu::DrawPath::IndirectCount))
          ? gpu::DrawPath::IndirectCount
          : gpu::DrawPath::PerObjectFallback;
  try {
    objects.checkPath(path);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(std::string("--draw-path count: ") + e.what() +
                             " (--draw-path per-object)");
  }
  return path;
}

// No output may replace another, an input, or be lost in the --trace directory's replacement.
void checkRenderFiles(const RenderArgs& args, bool numbered) {
  const auto frame = [&](const std::string& path) {
    return numbered && !path.empty() ? numberedName(path, 1, 4) : path;
  };
  std::error_code ec;
  const bool sceneIsFile = std::filesystem::exists(args.scene, ec);
  checkDistinctFiles({{"--out", frame(args.out)},
                      {"--stats", args.stats},
                      {"--camera-out", args.cameraFile.cameraOut},
                      {"--depth-out", frame(args.outputs.depthOut)},
                      {"--index-out", frame(args.outputs.indexOut)},
                      {"--trace", args.trace}},
                     {{"--scene", sceneIsFile ? args.scene : ""},
                      {"--mesh", args.mesh},
                      {"--path", args.path},
                      {"--camera", args.cameraFile.camera}});
}

// --path's steps, their lookats mapped into the world; none without --path.
std::vector<scene::PathStep> pathSteps(const RenderArgs& args, const CameraSetup& cam) {
  std::vector<scene::PathStep> steps;
  if (args.path.empty()) return steps;
  steps = scene::loadCameraPath(args.path);  // a parse error names file:line
  for (scene::PathStep& s : steps) {         // its lookats are in the file's coordinates
    s.eye = scene::toWorld(cam.axes, s.eye);
    s.target = scene::toWorld(cam.axes, s.target);
  }
  return steps;
}

// Every refusal that needs no scene and no device, before any work: the outputs (distinct,
// writable, an earlier killed run's temp files removed), --observer with the camera's outputs,
// the cull options and --draw-path. Returns the outputs beside the PNG.
FrameOutputs checkBeforeWork(const RenderArgs& args, const gpu::ViewSettings& view, bool numbered) {
  checkRenderFiles(args, numbered);
  // Fail on an unwritable output before any GPU work. The frames of a sequence share one
  // directory: checking the first name checks them all.
  io::checkWritable(numbered ? frameName(args.out, 1, 4) : args.out);
  if (!args.stats.empty()) io::checkWritable(args.stats);
  if (!args.cameraFile.cameraOut.empty()) io::checkWritable(args.cameraFile.cameraOut);
  if (!args.trace.empty()) prepareTraceDir(args.trace);
  const FrameOutputs outputs = frameOutputs(args.outputs);
  if (!args.observer.empty() && outputs.request().any())
    throw UsageError(
        "--observer: not with --depth-out, --index-out or --shade (they are the "
        "camera's view)");
  prepareOutputs(outputs, numbered);
  for (const std::string* out : {&args.out, &args.stats, &args.cameraFile.cameraOut})
    if (!out->empty() && (!numbered || out == &args.stats)) io::removeStaleTemps(*out);
  cullSettings(args, view);  // its refusals before any work
  if (args.drawPath != "auto" && args.drawPath != "count" && args.drawPath != "per-object")
    throw UsageError("--draw-path: expected auto, count or per-object, got '" + args.drawPath +
                     "'");
  return outputs;
}

// A large point file, one frame of it: streamed, chunk by chunk, in bounded memory.
int renderStreamedFile(const RenderArgs& args, const CameraSetup& cam,
                       const gpu::ViewSettings& view, const FrameOutputs& outputs) {
  StreamRender s{args.scene,     args.out,    args.stats, cullSettings(args, view), view, cam,
                 args.sceneView, args.raster, args.device};
  s.chunkPoints = streamChunkPoints();
  s.cameraOut = args.cameraFile.cameraOut;
  s.fovDegrees = args.view.fovDegrees;
  s.outputs = outputs;
  return renderStreamed(s);
}

// --scene DIR: a Potree 2.0 index, each frame's points its nodes chosen from that frame's camera
// (app/render/index_scene.h), drawn and written as any frame's.
int renderIndex(const RenderArgs& args, const CameraSetup& cam, gpu::ViewSettings& view,
                const std::vector<scene::PathStep>& steps, const FrameOutputs& outputs,
                Clock::time_point start) {
  if (!args.mesh.empty())
    throw UsageError("--mesh: an index is points only, got --scene '" + args.scene + "'");
  if (args.stream == StreamChoice::Always)
    throw UsageError("--stream always: an index is read node by node, not streamed");
  Stages stages;
  auto t = Clock::now();
  IndexRenderArgs indexArgs = args.index;
  indexArgs.pointSize = view.pointSize;
  if (!(indexArgs.lodPixels > 0.0f && indexArgs.lodPixels <= 64.0f))
    throw UsageError("--lod-pixels: expected more than 0 and at most 64 pixels, got " +
                     std::to_string(indexArgs.lodPixels));
  if (indexArgs.cacheMiB == 0 || indexArgs.cacheMiB > (uint64_t(1) << 24))
    throw UsageError("--cache-mb: expected 1 to 16777216, got " +
                     std::to_string(indexArgs.cacheMiB));
  IndexScene index(args.scene, indexArgs);
  scene::SceneSource source = index.source(args.sceneView.color);
  index.attach(source.scene);
  const Camera camera = prepareSceneView(source, args.sceneView, cam, view);
  view.pointSize = lodPointSize(indexArgs);
  if (!steps.empty()) checkPath(args.path, steps, camera);
  stages.emplace_back("scene", msSince(t));

  t = Clock::now();
  gpu::Context ctx(contextOptions(args.device));
  gpu::Renderer renderer(ctx);
  gpu::Points points(ctx);
  const gpu::Nodes nodes(ctx, index.spheres(), index.spacings());
  stages.emplace_back("vulkan_init", msSince(t));
  Gpu g{ctx,         renderer,         points, nullptr, gpu::DrawPath::PerObjectFallback,
        args.raster, outputs.request()};
  g.index = &index;
  g.nodes = &nodes;
  if (steps.empty()) return renderOne(args, cam, camera, view, source, g, stages, start);
  const PathRun run{
      args.path, args.out, args.stats, cullSettings(args, view), observerMode(args.observer),
      outputs};
  return renderPath(run, steps, camera, view, source, g, stages, start);
}

int render(const RenderArgs& args, const CameraSetup& cam) {
  const auto start = Clock::now();
  gpu::ViewSettings view = viewSettings(args.view);
  const std::vector<scene::PathStep> steps = pathSteps(args, cam);
  const FrameOutputs outputs = checkBeforeWork(args, view, !steps.empty());
  const bool oneFrame =
      steps.empty() && args.observer.empty() && args.mesh.empty() && args.trace.empty();
  if (isIndexScene(args.scene)) return renderIndex(args, cam, view, steps, outputs, start);
  if (oneFrame && shouldStream(args.scene, args.stream))
    return renderStreamedFile(args, cam, view, outputs);
  // A missing or unreadable file is reported by the load below, as without --stream.
  std::error_code ec;
  if (args.stream == StreamChoice::Always &&
      (!oneFrame || !isPointFileName(args.scene) || std::filesystem::exists(args.scene, ec)))
    throw UsageError(
        "--stream always: only a point file drawn as one frame (no --path, --observer, --mesh "
        "or --trace) can be streamed, got --scene '" +
        args.scene + "'");
  Stages stages;
  auto t = Clock::now();
  // The scene's "no such name" and "--mesh with a point scene" are the command line's mistakes.
  scene::SceneSource source =
      asUsage("", [&] { return scene::loadScene(args.scene, args.mesh, cam.axes); });
  const Camera camera = prepareSceneView(source, args.sceneView, cam, view);
  if (!steps.empty()) checkPath(args.path, steps, camera);  // from the camera chosen
  stages.emplace_back("scene", msSince(t));

  t = Clock::now();
  gpu::Context ctx(contextOptions(args.device));
  gpu::Renderer renderer(ctx);
  gpu::Points points(ctx);
  std::optional<gpu::Objects> objects;
  gpu::DrawPath path = gpu::DrawPath::PerObjectFallback;
  if (source.hasObjects) {
    objects.emplace(ctx, source.meshes);
    path = drawPathFor(args.drawPath, *objects);
  }
  stages.emplace_back("vulkan_init", msSince(t));

  t = Clock::now();
  try {
    points.set(source.scene.points);        // once, also for a sequence: the scene is static
    points.setColors(source.scene.colors);  // none: the depth ramp
    if (objects) objects->set(source.objects.spheres, source.objects.meshIds);
  } catch (const std::runtime_error& e) {
    // Out of device (or host) memory: say what was being stored and which option sized it.
    throw std::runtime_error("--scene " + args.scene + ": cannot upload its " +
                             std::to_string(source.scene.points.size()) + " points and " +
                             std::to_string(source.objects.spheres.size()) + " objects (" +
                             std::to_string((source.scene.points.size() * 16) >> 20) +
                             " MiB of positions): " + e.what());
  }
  stages.emplace_back("upload", msSince(t));

  const Gpu g{ctx,  renderer,    points,           objects ? &*objects : nullptr,
              path, args.raster, outputs.request()};
  if (steps.empty()) return renderOne(args, cam, camera, view, source, g, stages, start);
  const PathRun run{
      args.path, args.out, args.stats, cullSettings(args, view), observerMode(args.observer),
      outputs};
  return renderPath(run, steps, camera, view, source, g, stages, start);
}

// The scene's axes, for the camera options to be read in (a file's coordinates).
void setSceneAxes(RenderArgs& a) {
  const bool embedded = scene::isEmbeddedSceneName(a.scene);
  if (!embedded && isIndexScene(a.scene)) {
    // A Potree index is right-handed with z up, whatever its source (index/index_axes.h).
    if (!a.axes.up.empty() || !a.axes.handedness.empty())
      throw UsageError("--up/--handedness: an index is always right-handed, z up; got --scene '" +
                       a.scene + "'");
    a.camera.axes = scene::FileAxes{2, 1, true, "Potree index"};
    a.camera.fileScene = true;
    return;
  }
  a.camera.axes = resolveAxes(a.axes, a.scene, embedded);
  a.camera.fileScene = !embedded;
}

}  // namespace

void addRenderCommand(CLI::App& app, int& exitCode) {
  static RenderArgs args;
  auto* cmd = app.add_subcommand(
      "render",
      "Draw a point cloud, a mesh or a built-in scene as a picture (a PNG), seen from a camera\n"
      "you place or one fitted to the data. Example:\n"
      "  lookout render scan.las --out scan.png\n"
      "(How it works: README, \"How it is built\".)");
  addRenderOptions(cmd, args);
  static std::string file;
  cmd->add_option("FILE", file,
                  "The scene file or name to draw (the same as --scene): a point file, a mesh "
                  "file or a scene name")
      ->type_name("");
  cmd->callback([cmd, &exitCode] {
    if (!file.empty()) {
      if (cmd->count("--scene") > 0)
        throw UsageError("render: give the scene once, as FILE or as --scene, not both");
      args.scene = file;
    }
    setSceneAxes(args);
    applyCameraFile(*cmd, args.cameraFile, args.camera, args.view, args.axes);
    exitCode = render(args, buildCamera(*cmd, args.camera));
  });
}

int runDefaultRender() {
  // The same path as `lookout render` with every option at its default.
  CLI::App app;
  RenderArgs args;
  addRenderOptions(&app, args);
  app.parse(std::vector<std::string>{});
  try {
    setSceneAxes(args);
    return render(args, buildCamera(app, args.camera));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "lookout: %s\n", e.what());
    return 2;
  }
}

}  // namespace lookout::app

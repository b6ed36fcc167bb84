// `lookout render` (and `lookout` with no arguments): a scene (an embedded one, a point file or
// an OBJ mesh) culled and drawn on the GPU from the camera, written as a PNG; with --path, a
// numbered sequence of PNGs along a camera path (scene/camera_path.h). Scenes with objects
// (objects, mix, a mesh file) add their Objects, culled and drawn in the same frame as the
// points: points and meshes in one image with one depth buffer.
//
// This file is the options and the order of the calls: the scene comes from scene/scene_source.h,
// a frame's GPU work from app/render/render_frame.h, a sequence from app/render/render_path.h, the
// lines and the --stats JSON from app/render/render_report.h.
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
#include "app/render/frame_outputs.h"
#include "app/render/render_frame.h"
#include "app/render/render_path.h"
#include "app/render/render_report.h"
#include "app/render/render_stream.h"
#include "app/render/scene_view.h"
#include "app/trace/trace.h"
#include "app/trace/trace_render.h"
#include "io/atomic_file.h"
#include "io/json_out.h"
#include "io/png_write.h"
#include "scene/camera_path.h"
#include "scene/scene_source.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <optional>
#include <stdexcept>

namespace lookout::app {

namespace {

struct RenderArgs {
  std::string scene = "default";
  ViewArgs view;
  double tolerance = 0.0;
  CullMode mode = CullMode::Behind;
  std::string out = "lookout.png";
  std::string path;
  std::string stats;
  std::string trace;     // --trace DIR: every stage of the frame as files (app/trace/trace.h)
  std::string observer;  // "" = none, "only" or "side-by-side"
  std::string mesh;      // --mesh FILE: the mesh of every object of an object scene
  std::string drawPath = "auto";
  gpu::RasterKind raster = gpu::RasterKind::Auto;
  StreamChoice stream = StreamChoice::Auto;
  DeviceArgs device;
  CameraArgs camera;
  AxesArgs axes;  // --up, --handedness, --view-convention (app/cli/axes_options.h)
  CameraFileArgs cameraFile;
  SceneViewArgs sceneView;
  FrameOutputArgs outputs;  // --depth-out, --index-out, --shade (app/render/frame_outputs.h)
};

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

// The PNG and --stats succeed or fail together: both are written and closed before either is
// renamed into place. A stop signal during the frame drops it: nothing is written. `camera`:
// setup.final, or the camera --fit chose.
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
  const std::vector<uint8_t> png = io::encodePng(image.pixels, image.width, image.height);
  io::OutputFile pngFile(args.out);
  std::fwrite(png.data(), 1, png.size(), pngFile.file());
  pngFile.close();
  PendingOutputs extras = writeOutputs(outputs, data, 0, 0);
  stages.emplace_back("png", msSince(t));
  std::optional<TraceOutput> trace;
  if (!args.trace.empty()) {
    t = Clock::now();
    trace.emplace(args.trace);
    traceRenderFrame(trace->dir(), setup, camera, in, source, g);
    stages.emplace_back("trace", msSince(t));
  }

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
  stages.emplace_back("total", msSince(start));
  std::optional<io::OutputFile> statsFile;
  if (!args.stats.empty()) {
    io::Json j = io::Json::object();
    addFrameJson(j, fileCamera(camera, source.axes), frame);
    j["stages_ms"] = stagesJson(stages);
    statsFile.emplace(args.stats);
    const std::string text = io::jsonText(j, io::JsonLayout::Pretty, io::JsonDigits::Shortest);
    std::fprintf(statsFile->file(), "%s\n", text.c_str());
    statsFile->close();
  }
  const auto cameraFile =
      writeCameraOut(args.cameraFile.cameraOut,
                     cameraRecord(fileCamera(camera, source.axes), view, args.view.fovDegrees));
  pngFile.commit();
  extras.commit();
  if (statsFile) statsFile->commit();
  if (cameraFile) cameraFile->commit();
  if (trace) trace->commit();
  std::printf("wrote   %s (%ux%u%s) in %.0f ms\n", args.out.c_str(), image.width, image.height,
              mode == ObserverMode::None   ? ""
              : mode == ObserverMode::Only ? ", the observer's view"
                                           : ", the camera's view | the observer's",
              msSince(start));
  for (const std::string& line : extras.lines) std::printf("%s\n", line.c_str());
  if (!args.trace.empty())
    std::printf("trace   %s/: camera.json, points, segments, survivors, %simages (docs/trace.md)\n",
                args.trace.c_str(), source.hasObjects ? "objects, " : "");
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

int render(const RenderArgs& args, const CameraSetup& cam) {
  const auto start = Clock::now();
  gpu::ViewSettings view = viewSettings(args.view);
  std::vector<scene::PathStep> steps;
  if (!args.path.empty()) {
    steps = scene::loadCameraPath(args.path);  // a parse error names file:line
    for (scene::PathStep& s : steps) {         // its lookats are in the file's coordinates
      s.eye = scene::toWorld(cam.axes, s.eye);
      s.target = scene::toWorld(cam.axes, s.target);
    }
  }
  checkRenderFiles(args, !steps.empty());
  // Fail on an unwritable output before any GPU work. The frames of a sequence share one
  // directory: checking the first name checks them all.
  io::checkWritable(steps.empty() ? args.out : frameName(args.out, 1, 4));
  if (!args.stats.empty()) io::checkWritable(args.stats);
  if (!args.cameraFile.cameraOut.empty()) io::checkWritable(args.cameraFile.cameraOut);
  if (!args.trace.empty()) prepareTraceDir(args.trace);
  const FrameOutputs outputs = frameOutputs(args.outputs);
  if (!args.observer.empty() && outputs.request().any())
    throw UsageError(
        "--observer: not with --depth-out, --index-out or --shade (they are the "
        "camera's view)");
  prepareOutputs(outputs, !steps.empty());
  for (const std::string* out : {&args.out, &args.stats, &args.cameraFile.cameraOut})
    if (!out->empty() && (steps.empty() || out == &args.stats)) io::removeStaleTemps(*out);

  Stages stages;
  cullSettings(args, view);  // its refusals before any work
  if (args.drawPath != "auto" && args.drawPath != "count" && args.drawPath != "per-object")
    throw UsageError("--draw-path: expected auto, count or per-object, got '" + args.drawPath +
                     "'");
  // A large point file, one frame of it: streamed, chunk by chunk, in bounded memory.
  const bool oneFrame =
      steps.empty() && args.observer.empty() && args.mesh.empty() && args.trace.empty();
  if (oneFrame && shouldStream(args.scene, args.stream)) {
    StreamRender s{args.scene,
                   args.out,
                   args.stats,
                   cullSettings(args, view),
                   view,
                   cam,
                   args.sceneView.fit || cam.articleDefault || cam.fitView,
                   args.sceneView.color,
                   args.sceneView.farOption,
                   args.raster,
                   args.device};
    s.chunkPoints = streamChunkPoints();
    s.cameraOut = args.cameraFile.cameraOut;
    s.fovDegrees = args.view.fovDegrees;
    s.outputs = outputs;
    return renderStreamed(s);
  }
  // A missing or unreadable file is reported by the load below, as without --stream.
  std::error_code ec;
  if (args.stream == StreamChoice::Always &&
      (!oneFrame || !isPointFileName(args.scene) || std::filesystem::exists(args.scene, ec)))
    throw UsageError(
        "--stream always: only a point file drawn as one frame (no --path, --observer, --mesh "
        "or --trace) can be streamed, got --scene '" +
        args.scene + "'");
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

const char* const kPathFooter =
    "Path (--path FILE): one command per line, '#' starts a comment:\n"
    "  lookat ex,ey,ez tx,ty,tz       a new camera at e looking at t (World Up as given)\n"
    "  yaw D | pitch D | roll D       rotate by D degrees, as --yaw/--pitch/--roll\n"
    "  forward N | strafe N | rise N  move by N units, as --forward/--strafe/--rise\n"
    "  frames N                       the previous command N more times (1..100000;\n"
    "                                 at most 1000000 frames in all)\n"
    "The camera starts as the camera options above make it (with none: the article's\n"
    "camera, pitched 45). Every command except frames applies once and renders one frame;\n"
    "frames N renders N more (after a lookat: the same view held). The starting camera\n"
    "itself is not rendered: begin with 'forward 0' to include it. Frames go to --out with\n"
    "a number: --out walk.png writes walk_0001.png, walk_0002.png, ... (each atomically;\n"
    "existing files are replaced). --stats then holds one entry per frame.";

void addSceneOptions(CLI::App* cmd, RenderArgs& a) {
  cmd->add_option("--scene", a.scene,
                  "Scene to draw: default (a lattice of point spheres around the article's "
                  "camera with meshes at its empty corners), lattice (its points alone), grid (a "
                  "ground grid; try --pitch -20), cloud or cloud:N (N points in a "
                  "ball, 1M by default), objects or objects:N (an object field of instanced "
                  "meshes culled by their bounding spheres, 10000 by default), mix (the grid, a "
                  "point cloud and 1500 objects in one image and one depth buffer; try --pitch "
                  "-10), a point file read as `lookout cull --points` reads it (.ply .las .xyz "
                  ".csv .txt .f32), or a mesh file (.obj .ply with faces .stl .gltf .glb .off .dae "
                  ".fbx .3ds .3mf) drawn once where the file puts it, in its own colours. A "
                  "file given no camera option is framed as --fit frames it")
      ->type_name("NAME|FILE")
      ->capture_default_str();
  cmd->add_option("--mesh", a.mesh,
                  "With --scene objects, objects:N or mix: draw every object as this mesh file "
                  "(as --scene reads one, all its meshes as one), scaled so its bounding sphere "
                  "is the object's")
      ->type_name("FILE");
  cmd->add_option("--draw-path", a.drawPath,
                  "How objects are drawn: count (vkCmdDrawIndexedIndirectCount with a GPU-written "
                  "draw count; needs drawIndirectCount), per-object (one command per object, "
                  "instanceCount 0 or 1; every device), or auto (count when the device has it)")
      ->type_name("auto|count|per-object")
      ->capture_default_str();
  const std::map<std::string, gpu::RasterKind> rasters = {
      {"auto", gpu::RasterKind::Auto},
      {"pipeline", gpu::RasterKind::Pipeline},
      {"compute", gpu::RasterKind::Compute},
      {"compute32", gpu::RasterKind::Compute32}};
  addStreamOption(*cmd, a.stream,
                  "How a point file is read: auto (streamed in chunks of 4M points, in memory "
                  "bounded by a few chunks, when its header gives more than 8M points and one "
                  "frame is drawn), always, or never (loaded whole)");
  cmd->add_option("--raster", a.raster,
                  "How points are drawn: compute (a compute pass keeps the nearest point of each "
                  "pixel with one 64-bit atomicMin, then one draw resolves it; faster on a CPU "
                  "device), compute32 (its two-pass 32-bit fallback, for devices without 64-bit "
                  "atomics), pipeline (fixed-function points from vkCmdDrawIndirect), or auto "
                  "(compute when the device and the image allow it). The same pixels lit, at the "
                  "same depths; a tie of depths may show another point")
      ->transform(CLI::Validator(
          [rasters](std::string& text) -> std::string {
            const auto it = rasters.find(text);
            if (it == rasters.end())
              return "expected auto, compute, compute32 or pipeline, got '" + text + "'";
            text = std::to_string(int(it->second));
            return "";
          },
          "", ""))
      ->type_name("auto|compute|compute32|pipeline")
      ->default_str("auto");
}

void addImageAndCullOptions(CLI::App* cmd, RenderArgs& a) {
  cmd->add_option("--size", a.view.size, "Image size WxH in pixels")->capture_default_str();
  cmd->add_option("--fov", a.view.fovDegrees, "Vertical field of view, degrees")
      ->capture_default_str();
  cmd->add_option("--near", a.view.nearPlane, "Near clip distance for drawing")
      ->capture_default_str();
  cmd->add_option("--far", a.view.farPlane, "Far clip distance for drawing")->capture_default_str();
  cmd->add_option("--tolerance", a.tolerance,
                  "Cull tolerance t: keep a point iff (p - eye).Out > t (the article's 0 = behind "
                  "the camera)")
      ->capture_default_str();
  addCullModeOption(*cmd, a.mode,
                    "Cull mode: behind (the article's test) or frustum (also the far plane and "
                    "the four sides of the view; t is at least --near)");
  cmd->add_option("--point-size", a.view.pointSize,
                  "Point size in pixels (clamped to the device's range)")
      ->capture_default_str();
  cmd->add_option("--background", a.view.background,
                  "Background colour r,g,b, each 0..1 as it appears in the PNG (sRGB): 1,1,1 is "
                  "white, 0.5,0.5,0.5 mid grey (default: near-black, 0.05,0.05,0.11); transparent: "
                  "the default colour with alpha 0 wherever no point or mesh was drawn")
      ->type_name("r,g,b|transparent")
      ->check(backgroundCheck());
}

void addOutputOptions(CLI::App* cmd, RenderArgs& a) {
  cmd->add_option("--out", a.out,
                  "Output PNG (written atomically); with --path the frames' names: NAME_0001.png")
      ->capture_default_str();
  cmd->add_option("--path", a.path, "Render a numbered sequence along a camera path (see below)")
      ->type_name("FILE");
  cmd->add_option("--observer", a.observer,
                  "Write what a second camera, behind, above and beside this one, sees: every "
                  "point coloured by this camera's cull (kept orange, behind blue, other reasons "
                  "purple), every object's mesh likewise (kept orange, culled blue), and this "
                  "camera's Out vector (green), Right/Up axes, cull plane (blue) "
                  "and frustum (white) as lines: the article's Figures 8 and 9. Alone: the "
                  "observer's view only; side-by-side: the camera's view left and the observer's "
                  "right, in one image twice as wide")
      ->expected(0, 1)
      ->default_str("only")
      ->check(CLI::IsMember({"only", "side-by-side"}).description(""))
      ->type_name("[only|side-by-side]");
  cmd->add_option("--stats", a.stats,
                  "Also write counts and per-stage times as JSON (with --path: per frame)")
      ->type_name("F.json");
  cmd->add_option("--trace", a.trace,
                  "Also write every stage of the frame into DIR: camera.json, the input points, "
                  "every segment's DrawCmd and SegmentStats, the survivors with their holes, the "
                  "objects' stages, the image after each pass (docs/trace.md)")
      ->type_name("DIR")
      ->excludes("--path");
  addFrameOutputOptions(*cmd, a.outputs);
}

// In the order --help lists them.
void addRenderOptions(CLI::App* cmd, RenderArgs& a) {
  addSceneOptions(cmd, a);
  addImageAndCullOptions(cmd, a);
  addSceneViewOptions(*cmd, a.sceneView);
  addOutputOptions(cmd, a);
  addDeviceOptions(*cmd, a.device);
  addCameraOptions(*cmd, a.camera);
  addCameraFileOptions(*cmd, a.cameraFile, a.view, a.axes);
  addViewOption(*cmd, a.camera);
  addAxesOptions(*cmd, a.axes);
  cmd->footer(cmd->get_footer() + "\n\n" + kPathFooter);
}

// The scene's axes, for the camera options to be read in (a file's coordinates).
void setSceneAxes(RenderArgs& a) {
  const bool embedded = scene::isEmbeddedSceneName(a.scene);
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

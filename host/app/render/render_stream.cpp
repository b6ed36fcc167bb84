#include "app/render/render_stream.h"

#include "app/cli/axes_options.h"
#include "app/cli/camera_file.h"
#include "app/cli/interrupt.h"
#include "app/cli/progress.h"
#include "app/cli/report.h"
#include "app/cli/stopwatch.h"
#include "app/cli/usage_error.h"
#include "app/render/frame_files.h"
#include "app/render/point_stream.h"
#include "app/render/render_frame.h"
#include "app/render/render_report.h"
#include "app/render/scene_view.h"
#include "io/json_out.h"
#include "scene/color_mode.h"
#include "scene/fit.h"
#include "scene/mesh_file.h"
#include "scene/object_scenes.h"
#include "scene/point_cloud.h"
#include "scene/procedural.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>

namespace lookout::app {

namespace {

bool isEmbeddedName(const std::string& s) {
  for (const char* name : {"default", "lattice", "grid", "cloud", "objects", "mix"})
    if (s == name || s.rfind(std::string(name) + ":", 0) == 0) return true;
  return false;
}

// The colour a streamed chunk is drawn in: the file's, a solid one, or the depth ramp (none).
// The ramps over the whole file (height, intensity) would need the whole file first.
scene::ColorMode streamColorMode(const std::string& color, bool fileHasColors) {
  scene::ColorMode mode = color.empty() ? scene::ColorMode{}
                                        : asUsage("", [&] { return scene::parseColorMode(color); });
  if (mode.kind == scene::ColorKind::Auto)
    mode.kind = fileHasColors ? scene::ColorKind::File : scene::ColorKind::Depth;
  if (mode.kind == scene::ColorKind::File && !fileHasColors)
    throw UsageError("--color file: the file has no colours (try --color depth)");
  if (mode.kind != scene::ColorKind::File && mode.kind != scene::ColorKind::Depth &&
      mode.kind != scene::ColorKind::Solid)
    throw UsageError("--color " + color +
                     ": a streamed file is drawn with file, depth or solid colours "
                     "(--stream never loads it whole, if it fits in memory)");
  return mode;
}

void addStats(gpu::FrameResult& sum, const gpu::FrameResult& f) {
  sum.stats += f.stats;
  sum.segments += f.segments;
  sum.chunks += f.chunks;
  sum.computeInvocations += f.computeInvocations;
  sum.gpu.valid = f.gpu.valid;
  sum.gpu.cullMs += f.gpu.cullMs;
  sum.gpu.drawMs += f.gpu.drawMs;
  sum.gpu.copyMs += f.gpu.copyMs;
  sum.submitToFenceMs += f.submitToFenceMs;
  sum.raster = f.raster;
}

// The file read twice (bounds, then draw) must be the same file both times: one cut or grown
// meanwhile would draw part of it, or another one, and say nothing.
void checkReadWhole(const std::string& file, std::uintmax_t sizeBefore, uint64_t pointsBefore,
                    uint64_t pointsDrawn) {
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(file, ec);
  if (pointsDrawn != pointsBefore || ec || size != sizeBefore)
    throw std::runtime_error(file + ": changed while it was read (" + std::to_string(sizeBefore) +
                             " bytes and " + std::to_string(pointsBefore) +
                             " points in the first pass; " +
                             (ec ? "gone" : std::to_string(size) + " bytes") + " and " +
                             std::to_string(pointsDrawn) + " points drawn); wrote nothing");
}

// What the first pass over the file (positions only) gives the draw: the file as it was
// (checked again after the draw), its colour mode, bounds and origin, and the scene as the
// frame sees it (no points; its bounds).
struct FirstPass {
  std::uintmax_t fileSize = 0;
  scene::PointFileInfo info;
  scene::ColorMode mode;
  scene::FileBounds bounds;
  glm::dvec3 fileOrigin{0.0};
  scene::SceneSource source;
};

FirstPass readFirstPass(const StreamRender& r) {
  FirstPass p;
  std::error_code ec;
  p.fileSize = std::filesystem::file_size(r.file, ec);
  scene::PointReader first = scene::PointReader::open(r.file);
  for (const std::string& w : first.warnings())
    std::fprintf(stderr, "lookout: warning: %s\n", w.c_str());
  p.info = first.info();
  p.mode = streamColorMode(r.sceneView.color, p.info.hasColors);
  p.bounds = scene::scanBounds(first);

  scene::SceneSource& source = p.source;
  source.fromFile = true;
  source.fileFormat = p.info.description;
  source.scene.name = r.file;
  source.axes = r.cam.axes;
  p.fileOrigin = scene::chooseOrigin(p.bounds.all);
  source.scene.origin = scene::toWorld(source.axes, p.fileOrigin);
  const scene::Bounds all = scene::toWorld(source.axes, p.bounds.all);
  source.scene.boundsMin = glm::vec3(all.min - source.scene.origin);
  source.scene.boundsMax = glm::vec3(all.max - source.scene.origin);
  return p;
}

void printFirstPass(const StreamRender& r, const FirstPass& p) {
  std::printf("points  %s: %s, %llu points, streamed in chunks of %zu\n", r.file.c_str(),
              p.info.description.c_str(), (unsigned long long)p.bounds.points, r.chunkPoints);
  printAxes(p.source.axes);
  std::printf("color   %s\n", scene::colorModeName(p.mode).c_str());
}

// The camera options' camera, or the one that frames the first pass's 1st-99th percentile box.
Camera streamCamera(const StreamRender& r, const FirstPass& p, gpu::ViewSettings& view) {
  if (!fitsCamera(r.sceneView, r.cam, true) || p.bounds.finite == 0) return r.cam.final;
  const scene::Fit fit =
      scene::fitCamera(scene::toWorld(p.source.axes, p.bounds.robust), r.cam.final,
                       view.fovYRadians, double(view.width) / double(view.height));
  return fitView(fit, r.sceneView, p.source.axes, view);
}

uint64_t chunkCount(const StreamRender& r, const FirstPass& p) {
  return (p.bounds.points + r.chunkPoints - 1) / r.chunkPoints;
}

// The chunks drawn so far, as one frame.
struct StreamedFrame {
  gpu::FrameResult total;
  uint64_t chunks = 0;      // drawn
  uint64_t points = 0;      // read, the next chunk's first input index
  StreamedIndices indices;  // --index-out: global input indices across the chunks
};

// Every chunk of the file in turn uploaded, culled and drawn over the last one, until the file
// ends or a stop signal comes (StopOnSignal, made by the caller).
StreamedFrame drawChunks(const StreamRender& r, const FirstPass& p, const Gpu& g, FrameInputs in) {
  scene::PointReader reader = scene::PointReader::open(r.file);
  reader.setOrigin(p.fileOrigin);
  PointStream stream(std::move(reader), r.chunkPoints, p.source.axes);
  Progress progress(std::max<uint64_t>(chunkCount(r, p), 1), "chunk");
  StreamedFrame s;
  std::vector<uint32_t> solid;
  gpu::Renderer& renderer = g.renderer;
  const bool unorm24 = renderer.depthFormat() != VK_FORMAT_D32_SFLOAT;
  for (const scene::PointChunk* c; (c = stream.next()) != nullptr;) {
    if (StopOnSignal::received()) break;
    const auto chunkStart = Clock::now();
    g.points.set(c->points);
    if (p.mode.kind == scene::ColorKind::File) {
      g.points.setColors(c->colors);
    } else if (p.mode.kind == scene::ColorKind::Solid) {
      solid.assign(c->size(), p.mode.solid);
      g.points.setColors(solid);
    }
    in.overLast = s.chunks > 0;
    addStats(s.total, renderFrame(g, in));
    if (r.outputs.request().index)
      s.indices.add(renderer.pixelIndices(), renderer.depthTexels(), unorm24, s.points);
    s.points += c->size();
    ++s.chunks;
    progress.item(s.chunks, std::to_string(s.total.stats.pointsIn) + " points",
                  msSince(chunkStart));
  }
  progress.end();
  return s;
}

void printStreamReport(const Camera& camera, const FirstPass& p, const gpu::Context& ctx,
                       const StreamedFrame& s, const Stages& stages, double streamMs) {
  printCamera("camera", camera, p.source.axes);
  printDevice(ctx);
  printFrameStats(p.source, s.total);
  printStages(stages);
  printGpuTimes(stdout, s.total, true);
  std::printf("stream  %llu chunks, %.3g M points/s, peak RSS %.0f MiB\n",
              (unsigned long long)s.chunks, double(s.total.stats.pointsIn) / (streamMs * 1e3),
              peakRssMib());
}

}  // namespace

void addStreamOption(CLI::App& cmd, StreamChoice& choice, const std::string& help) {
  const std::map<std::string, StreamChoice> choices = {{"auto", StreamChoice::Auto},
                                                       {"always", StreamChoice::Always},
                                                       {"never", StreamChoice::Never}};
  cmd.add_option("--stream", choice, help)
      // No description: the help shows the values as the type name, not CLI11's mapping text.
      ->transform(CLI::CheckedTransformer(choices, CLI::ignore_case).description(""))
      ->type_name("auto|always|never")
      ->default_str("auto");
}

size_t streamChunkPoints() {
  const char* c = std::getenv("LOOKOUT_STREAM_CHUNK_POINTS");
  return c ? std::max<size_t>(std::strtoull(c, nullptr, 10), 1) : kStreamChunkPoints;
}

double peakRssMib() {
  std::ifstream status("/proc/self/status");
  std::string key;
  while (status >> key) {
    if (key == "VmHWM:") {
      double kib = 0;
      status >> kib;
      return kib / 1024.0;
    }
    status.ignore(1 << 12, '\n');
  }
  return 0;
}

bool isPointFileName(const std::string& scene) {
  return !isEmbeddedName(scene) && !scene::isMeshFile(scene);
}

bool shouldStream(const std::string& scene, StreamChoice choice) {
  if (choice == StreamChoice::Never || !isPointFileName(scene)) return false;
  // Streaming reads the file twice; a FIFO or another stream can be read once, and opening one
  // here would take its data from the load that follows (which then waits for a writer).
  std::error_code ec;
  if (!std::filesystem::is_regular_file(scene, ec)) return false;
  // Asked to stream, the file's own error (truncated, no x) is the answer.
  if (choice == StreamChoice::Always) return (void)scene::PointReader::open(scene), true;
  try {
    const scene::PointReader reader = scene::PointReader::open(scene);
    return reader.info().checkedCount > kStreamAbovePoints;
  } catch (const std::exception&) {
    return false;  // the whole-file path reports it
  }
}

int renderStreamed(const StreamRender& r) {
  const auto start = Clock::now();
  Stages stages;
  auto t = Clock::now();
  const FirstPass first = readFirstPass(r);
  stages.emplace_back("bounds_pass", msSince(t));
  printFirstPass(r, first);
  const scene::SceneSource& source = first.source;
  gpu::ViewSettings view = r.view;
  const Camera camera = streamCamera(r, first, view);

  t = Clock::now();
  gpu::Context ctx(contextOptions(r.device));
  gpu::Renderer renderer(ctx);
  gpu::Points points(ctx);
  stages.emplace_back("vulkan_init", msSince(t));

  // The 32-bit compute fallback cannot draw over the last frame: auto takes the pipeline there.
  const gpu::RasterKind raster = r.raster == gpu::RasterKind::Auto && !ctx.features.int64Atomics
                                     ? gpu::RasterKind::Pipeline
                                     : r.raster;
  const Gpu g{ctx,    renderer,           points, nullptr, gpu::DrawPath::PerObjectFallback,
              raster, r.outputs.request()};
  const FrameInputs in = frameInputs(camera, r.cull, view, ObserverMode::None, source);
  t = Clock::now();
  // Until here a signal ends the process with nothing written; from here the chunk in flight
  // finishes and the run stops with nothing written either.
  const StopOnSignal stopOnSignal;
  const StreamedFrame streamed = drawChunks(r, first, g, in);
  if (const int signal = StopOnSignal::received()) {
    std::fprintf(stderr, "lookout: stopped by %s after %llu of %llu chunks; wrote nothing\n",
                 signalName(signal), (unsigned long long)streamed.chunks,
                 (unsigned long long)chunkCount(r, first));
    return 128 + signal;
  }
  checkReadWhole(r.file, first.fileSize, first.bounds.points, streamed.points);
  const double streamMs = msSince(t);
  stages.emplace_back("stream", streamMs);
  if (streamed.chunks == 0) renderFrame(g, in);  // an empty file: the background

  t = Clock::now();
  FrameData data = frameData(r.outputs, renderer, view);
  if (!streamed.indices.indices.empty()) data.indices = streamed.indices.indices;
  std::vector<uint8_t> shaded;
  const OutImage image =
      shadeImage(r.outputs, data, {renderer.pixels(), view.width, view.height}, shaded);
  FrameFiles files;
  files.writeImages(r.out, image, r.outputs, data);
  stages.emplace_back("png", msSince(t));

  printStreamReport(camera, first, ctx, streamed, stages, streamMs);
  stages.emplace_back("total", msSince(start));
  io::Json stats = frameStatsJson(fileCamera(camera, source.axes), streamed.total, stages);
  stats["stream"] = {
      {"chunks", streamed.chunks}, {"chunk_points", r.chunkPoints}, {"peak_rss_mib", peakRssMib()}};
  files.writeStats(r.stats, stats);
  files.writeCamera(r.cameraOut, cameraRecord(fileCamera(camera, source.axes), view, r.fovDegrees));
  files.commit();
  std::printf("wrote   %s (%ux%u) in %.0f ms\n", r.out.c_str(), view.width, view.height,
              msSince(start));
  for (const std::string& line : files.lines()) std::printf("%s\n", line.c_str());
  return validationExitCode(ctx, 0);
}

}  // namespace lookout::app

#include "app/render/render_stream.h"

#include "app/cli/axes_options.h"
#include "app/cli/camera_file.h"
#include "app/cli/interrupt.h"
#include "app/cli/progress.h"
#include "app/cli/report.h"
#include "app/cli/stopwatch.h"
#include "app/cli/usage_error.h"
#include "app/render/point_stream.h"
#include "app/render/render_frame.h"
#include "app/render/render_report.h"
#include "app/render/scene_view.h"
#include "io/atomic_file.h"
#include "io/json_out.h"
#include "io/png_write.h"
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
#include <optional>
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
  // The first pass: positions only, for the origin and the fitted camera's bounds.
  std::error_code ec;
  const std::uintmax_t fileSize = std::filesystem::file_size(r.file, ec);
  scene::PointReader first = scene::PointReader::open(r.file);
  for (const std::string& w : first.warnings())
    std::fprintf(stderr, "lookout: warning: %s\n", w.c_str());
  const scene::PointFileInfo info = first.info();
  const scene::ColorMode mode = streamColorMode(r.color, info.hasColors);
  const scene::FileBounds bounds = scene::scanBounds(first);
  stages.emplace_back("bounds_pass", msSince(t));

  scene::SceneSource source;  // what the frame needs of the scene: no points, its bounds
  source.fromFile = true;
  source.fileFormat = info.description;
  source.scene.name = r.file;
  source.axes = r.cam.axes;
  const glm::dvec3 fileOrigin = scene::chooseOrigin(bounds.all);
  source.scene.origin = scene::toWorld(source.axes, fileOrigin);
  const scene::Bounds all = scene::toWorld(source.axes, bounds.all);
  source.scene.boundsMin = glm::vec3(all.min - source.scene.origin);
  source.scene.boundsMax = glm::vec3(all.max - source.scene.origin);
  std::printf("points  %s: %s, %llu points, streamed in chunks of %zu\n", r.file.c_str(),
              info.description.c_str(), (unsigned long long)bounds.points, r.chunkPoints);
  printAxes(source.axes);
  std::printf("color   %s\n", scene::colorModeName(mode).c_str());

  gpu::ViewSettings view = r.view;
  Camera camera = r.cam.final;
  if (r.fit && bounds.finite > 0) {
    scene::Fit fit = scene::fitCamera(scene::toWorld(source.axes, bounds.robust), r.cam.final,
                                      view.fovYRadians, double(view.width) / double(view.height));
    const double reach = 1.05 * (fit.distance + fit.radius);
    if ((!r.farOption || r.farOption->count() == 0) && !(reach < 3.4e38))
      throw std::runtime_error("the scene is too large to frame: its far plane would be past " +
                               std::string("3.4e38, where float ends; give --far"));
    if ((!r.farOption || r.farOption->count() == 0) && reach > view.farPlane)
      view.farPlane = float(reach);
    camera = fit.camera;
    printFit(fit, source.axes, view);
  }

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
  FrameInputs in = frameInputs(camera, r.cull, view, ObserverMode::None, source);
  scene::PointReader reader = scene::PointReader::open(r.file);
  reader.setOrigin(fileOrigin);
  PointStream stream(std::move(reader), r.chunkPoints, source.axes);
  const uint64_t chunks = (bounds.points + r.chunkPoints - 1) / r.chunkPoints;
  Progress progress(std::max<uint64_t>(chunks, 1), "chunk");
  gpu::FrameResult total;
  std::vector<uint32_t> solid;
  t = Clock::now();
  uint64_t k = 0, base = 0;
  StreamedIndices indices;  // --index-out: global input indices across the chunks
  const bool unorm24 = renderer.depthFormat() != VK_FORMAT_D32_SFLOAT;
  // Until here a signal ends the process with nothing written; from here the chunk in flight
  // finishes and the run stops with nothing written either.
  const StopOnSignal stopOnSignal;
  for (const scene::PointChunk* c; (c = stream.next()) != nullptr;) {
    if (StopOnSignal::received()) break;
    const auto chunkStart = Clock::now();
    points.set(c->points);
    if (mode.kind == scene::ColorKind::File) {
      points.setColors(c->colors);
    } else if (mode.kind == scene::ColorKind::Solid) {
      solid.assign(c->size(), mode.solid);
      points.setColors(solid);
    }
    in.overLast = k > 0;
    addStats(total, renderFrame(g, in));
    if (r.outputs.request().index)
      indices.add(renderer.pixelIndices(), renderer.depthTexels(), unorm24, base);
    base += c->size();
    ++k;
    progress.item(k, std::to_string(total.stats.pointsIn) + " points", msSince(chunkStart));
  }
  progress.end();
  if (const int signal = StopOnSignal::received()) {
    std::fprintf(stderr, "lookout: stopped by %s after %llu of %llu chunks; wrote nothing\n",
                 signalName(signal), (unsigned long long)k, (unsigned long long)chunks);
    return 128 + signal;
  }
  checkReadWhole(r.file, fileSize, bounds.points, base);
  const double streamMs = msSince(t);
  stages.emplace_back("stream", streamMs);
  if (k == 0) renderFrame(g, in);  // an empty file: the background

  // The PNG and --stats succeed or fail together, as a whole-file render's do.
  t = Clock::now();
  FrameData data = frameData(r.outputs, renderer, view);
  if (!indices.indices.empty()) data.indices = indices.indices;
  std::vector<uint8_t> shaded;
  const OutImage image =
      shadeImage(r.outputs, data, {renderer.pixels(), view.width, view.height}, shaded);
  const std::vector<uint8_t> png = io::encodePng(image.pixels, image.width, image.height);
  io::OutputFile pngFile(r.out);
  std::fwrite(png.data(), 1, png.size(), pngFile.file());
  pngFile.close();
  PendingOutputs extras = writeOutputs(r.outputs, data, 0, 0);
  stages.emplace_back("png", msSince(t));

  printCamera("camera", camera, source.axes);
  printDevice(ctx);
  printFrameStats(source, total);
  printStages(stages);
  printGpuTimes(stdout, total, true);
  std::printf("stream  %llu chunks, %.3g M points/s, peak RSS %.0f MiB\n", (unsigned long long)k,
              double(total.stats.pointsIn) / (streamMs * 1e3), peakRssMib());
  stages.emplace_back("total", msSince(start));
  std::optional<io::OutputFile> statsFile;
  if (!r.stats.empty()) {
    io::Json j = io::Json::object();
    addFrameJson(j, fileCamera(camera, source.axes), total);
    j["stages_ms"] = stagesJson(stages);
    j["stream"] = {{"chunks", k}, {"chunk_points", r.chunkPoints}, {"peak_rss_mib", peakRssMib()}};
    statsFile.emplace(r.stats);
    const std::string text = io::jsonText(j, io::JsonLayout::Pretty, io::JsonDigits::Shortest);
    std::fprintf(statsFile->file(), "%s\n", text.c_str());
    statsFile->close();
  }
  const std::unique_ptr<io::OutputFile> cameraFile = writeCameraOut(
      r.cameraOut, cameraRecord(fileCamera(camera, source.axes), view, r.fovDegrees));
  pngFile.commit();
  extras.commit();
  if (statsFile) statsFile->commit();
  if (cameraFile) cameraFile->commit();
  std::printf("wrote   %s (%ux%u) in %.0f ms\n", r.out.c_str(), view.width, view.height,
              msSince(start));
  for (const std::string& line : extras.lines) std::printf("%s\n", line.c_str());
  return validationExitCode(ctx, 0);
}

}  // namespace lookout::app

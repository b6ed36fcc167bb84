// `lookout cull`: cull a point file from the camera, on the GPU or with the CPU reference, and
// write the survivors (input index and view-space position, in input order) as CSV.
#include "app/cli/axes_options.h"
#include "app/cli/camera_options.h"
#include "app/cli/commands.h"
#include "app/cli/cull_options.h"
#include "app/cli/gpu_session.h"
#include "app/cli/interrupt.h"
#include "app/cli/report.h"
#include "app/cli/stopwatch.h"
#include "app/cli/usage_error.h"
#include "app/render/frame_outputs.h"
#include "app/render/point_stream.h"
#include "app/render/render_stream.h"
#include "app/trace/trace.h"
#include "cpu/cull.h"
#include "cpu/cull_objects.h"
#include "gpu/renderer.h"
#include "io/atomic_file.h"
#include "io/json_out.h"
#include "scene/fit.h"
#include "scene/point_cloud.h"
#include "scene/point_file.h"

#include <algorithm>
#include <cinttypes>
#include <cstdio>
#include <map>
#include <optional>
#include <span>

namespace lookout::app {

namespace {

struct CullCmdArgs {
  std::string points;
  std::string backend = "gpu";
  std::string out;
  std::string stats;
  std::string trace;  // --trace DIR (app/trace/trace.h)
  bool objects = false;
  bool attributes = false;
  StreamChoice stream = StreamChoice::Auto;
  CameraArgs camera;
  AxesArgs axes;  // --up, --handedness (app/cli/axes_options.h)
  CullArgs cull;
  DeviceArgs device;
};

// The attribute columns of --attributes, each empty when the file has no such attribute (or
// --attributes is not given), else indexed by the rows' input indices (minus `base`).
struct CsvAttributes {
  std::span<const uint32_t> colors;  // r,g,b (0-255, sRGB as stored)
  std::span<const float> intensity;
  std::span<const uint8_t> classification;
};

CsvAttributes csvAttributes(const scene::PointScene* s) {
  if (!s) return {};
  return {s->fileColors, s->intensity, s->classification};
}

void writeCsvHeader(std::FILE* f, const CsvAttributes& a) {
  std::fprintf(f, "index,x,y,z%s%s%s\n", a.colors.empty() ? "" : ",r,g,b",
               a.intensity.empty() ? "" : ",intensity",
               a.classification.empty() ? "" : ",classification");
}

// Rows of the kept points: input index (local index + base), view-space x, y, z, attributes.
void writeCsvRows(std::FILE* f, const std::vector<uint32_t>& indices,
                  const std::vector<glm::vec4>& view, const CsvAttributes& a, uint64_t base = 0) {
  for (size_t i = 0; i < indices.size(); ++i) {
    if (i % 65536 == 0) throwIfStopped();  // a long CSV stops within a few milliseconds
    const uint32_t k = indices[i];
    std::fprintf(f, "%" PRIu64 ",%.9g,%.9g,%.9g", base + k, view[i].x, view[i].y, view[i].z);
    if (!a.colors.empty()) {
      const uint32_t c = a.colors[k];
      std::fprintf(f, ",%u,%u,%u", c & 255, c >> 8 & 255, c >> 16 & 255);
    }
    if (!a.intensity.empty()) std::fprintf(f, ",%.9g", a.intensity[k]);
    if (!a.classification.empty()) std::fprintf(f, ",%u", unsigned(a.classification[k]));
    std::fputc('\n', f);
  }
}

// --out and --stats succeed or fail together, and only after the cull did: both are written to
// their temp files (or streams) and closed before either is renamed into place.
void writeOutputs(const CullCmdArgs& args, const std::vector<uint32_t>& indices,
                  const std::vector<glm::vec4>& view, const io::Json& stats,
                  const scene::PointScene* attributes = nullptr) {
  std::optional<io::OutputFile> csv, json;
  if (!args.out.empty()) {
    csv.emplace(args.out);
    writeCsvHeader(csv->file(), csvAttributes(attributes));
    writeCsvRows(csv->file(), indices, view, csvAttributes(attributes));
  }
  if (!args.stats.empty()) {
    json.emplace(args.stats);
    const std::string text = io::jsonText(stats, io::JsonLayout::Pretty, io::JsonDigits::Shortest);
    std::fprintf(json->file(), "%s\n", text.c_str());
  }
  throwIfStopped();  // the last point before anything is renamed into place
  if (csv) csv->close();
  if (json) json->close();
  if (csv) csv->commit();
  if (json) json->commit();
}

void checkOutputs(const CullCmdArgs& args) {
  checkDistinctFiles({{"--out", args.out}, {"--stats", args.stats}, {"--trace", args.trace}},
                     {{"--points", args.points}});
  for (const std::string* out : {&args.out, &args.stats}) {
    if (out->empty()) continue;
    io::checkWritable(*out);
    io::removeStaleTemps(*out);
  }
}

std::string csvColumns(const scene::PointScene& s, bool attributes) {
  std::string c = "index,x,y,z";
  if (!attributes) return c;
  if (!s.fileColors.empty()) c += ",r,g,b";
  if (!s.intensity.empty()) c += ",intensity";
  if (!s.classification.empty()) c += ",classification";
  return c;
}

// The trace is of the GPU's buffers (the CPU reference has no DrawCmds or tiles). Its directory
// is made before any work, so a bad DIR fails first.
void requireGpuForTrace(const CullCmdArgs& args) {
  if (args.trace.empty()) return;
  if (args.backend != "gpu")
    throw UsageError("--trace: traces the GPU's buffers; it needs --backend gpu, got '" +
                     args.backend + "'");
  prepareTraceDir(args.trace);
}

// A point file too large to load whole (render_stream.h's rule): a first pass for the origin,
// then chunks on a reader thread, each culled on the GPU and its rows appended to the CSV, so
// memory is the ring's, not the file's. The rows are those of the file loaded whole.
int cullPointsStreamed(const CullCmdArgs& args, const CameraSetup& cam) {
  const auto start = Clock::now();
  scene::PointReader first = scene::PointReader::open(args.points);
  for (const std::string& w : first.warnings())
    std::fprintf(stderr, "lookout: warning: %s\n", w.c_str());
  const scene::PointFileInfo info = first.info();
  const glm::dvec3 origin = scene::chooseOrigin(scene::scanBounds(first).all);
  printAxes(cam.axes);
  Camera camera = cam.final;
  camera.eye -= scene::toWorld(cam.axes, origin);
  const gpu::CullParams params = makeParams(camera, args.cull);
  gpu::Context ctx(contextOptions(args.device));
  gpu::Renderer renderer(ctx);
  gpu::Points gpuPoints(ctx);
  scene::PointReader reader = scene::PointReader::open(args.points);
  reader.setOrigin(origin);
  PointStream stream(std::move(reader), streamChunkPoints(), cam.axes);
  std::optional<io::OutputFile> csv;
  if (!args.out.empty()) csv.emplace(args.out);
  CullStats stats;
  uint64_t base = 0, chunks = 0;
  bool header = false;
  for (const scene::PointChunk* c; (c = stream.next()) != nullptr; ++chunks) {
    throwIfStopped();
    gpuPoints.set(c->points);
    gpu::CullOutput out;
    stats += renderer.run({.points = &gpuPoints, .cull = params, .survivors = &out}).stats;
    if (csv) {
      const CsvAttributes a = args.attributes
                                  ? CsvAttributes{c->colors, c->intensity, c->classification}
                                  : CsvAttributes{};
      if (!header) writeCsvHeader(csv->file(), a);
      header = true;
      writeCsvRows(csv->file(), out.indices, out.survivors, a, base);
    }
    base += c->size();
  }
  if (csv && !header) writeCsvHeader(csv->file(), {});
  throwIfStopped();
  std::printf("backend gpu, device %s; %s streamed in %llu chunks\n", ctx.info().name.c_str(),
              info.description.c_str(), (unsigned long long)chunks);
  printCullStats(stdout, stats);
  std::printf("time    %.1f ms, peak RSS %.0f MiB\n", msSince(start), peakRssMib());
  std::optional<io::OutputFile> json;
  if (!args.stats.empty()) {
    json.emplace(args.stats);
    const io::Json j = {{"backend", "gpu"}, {"stats", cullStatsJson(stats)}, {"chunks", chunks}};
    std::fprintf(json->file(), "%s\n",
                 io::jsonText(j, io::JsonLayout::Pretty, io::JsonDigits::Shortest).c_str());
  }
  if (csv) csv->close();
  if (json) json->close();
  if (csv) csv->commit();
  if (json) json->commit();
  if (csv)
    std::printf("wrote   %s (%" PRIu64 " rows; input order)\n", args.out.c_str(), stats.kept);
  if (json) std::printf("wrote   %s\n", args.stats.c_str());
  return validationExitCode(ctx, 0);
}

// What a backend's cull gives the outputs: the survivors, in input order, and the stats.
struct CullRun {
  std::vector<uint32_t> indices;
  std::vector<glm::vec4> view;
  CullStats stats;
  io::Json statsJson;
  int code = 0;
};

CullRun cullOnCpu(const std::vector<glm::vec4>& points, const gpu::CullParams& params) {
  cpu::CullResult r = cpu::cullPoints(points, params);
  CullRun run{std::move(r.keptIndices), std::move(r.survivors), r.stats, {}, 0};
  std::printf("backend cpu (the reference: the shader's decision, term by term)\n");
  printCullStats(stdout, run.stats);
  run.statsJson = {{"backend", "cpu"}, {"stats", cullStatsJson(run.stats)}};
  return run;
}

// The indirect commands as the draw would read them: one per segment, in input order.
void printDrawCmds(const std::vector<gpu::DrawCmd>& drawCmds, uint64_t kept) {
  std::printf(
      "draw    vkCmdDrawIndirect of %zu VkDrawIndirectCommands (one per %u-point "
      "segment); vertexCount sums to %" PRIu64 "\n",
      drawCmds.size(), gpu::kPointsPerSegment, kept);
  for (size_t i = 0; i < std::min<size_t>(drawCmds.size(), 4); ++i) {
    const gpu::DrawCmd& c = drawCmds[i];
    std::printf(
        "        [%zu] {vertexCount %u, instanceCount %u, firstVertex %u, firstInstance %u}\n", i,
        c.vertexCount, c.instanceCount, c.firstVertex, c.firstInstance);
  }
  if (drawCmds.size() > 4) std::printf("        ...\n");
}

CullRun cullOnGpu(const CullCmdArgs& args, const CameraSetup& cam,
                  const std::vector<glm::vec4>& points, const gpu::CullParams& params) {
  gpu::Context ctx(contextOptions(args.device));
  gpu::Renderer renderer(ctx);
  gpu::Points gpuPoints(ctx);
  gpuPoints.set(points);
  gpu::CullOutput out;
  const gpu::FrameResult f =
      renderer.run({.points = &gpuPoints, .cull = params, .survivors = &out});
  if (!args.trace.empty()) {  // one output, complete before the CSV is written
    TraceOutput trace(args.trace);
    writeTraceCamera(trace.dir(), cam, cam.final, params);
    writeTracePoints(trace.dir(), points, out);
    trace.commit();
  }
  CullRun run{std::move(out.indices), std::move(out.survivors), f.stats, {}, 0};
  std::printf("backend gpu, device %s\n", ctx.info().name.c_str());
  printCullStats(stdout, run.stats);
  printDrawCmds(out.drawCmds, run.stats.kept);
  printGpuTimes(stdout, f, false);
  run.statsJson = {{"backend", "gpu"},
                   {"stats", cullStatsJson(run.stats)},
                   {"segments", f.segments},
                   {"dispatches", f.chunks},
                   {"compute_invocations", f.computeInvocations},
                   {"gpu_ms", {{"cull", f.gpu.cullMs}, {"copy", f.gpu.copyMs}}}};
  run.code = validationExitCode(ctx, 0);
  return run;
}

int cullPointsCommand(const CullCmdArgs& args, const CameraSetup& cam) {
  if (args.backend != "gpu" && args.backend != "cpu")
    throw UsageError("--backend: expected gpu or cpu, got '" + args.backend + "'");
  requireGpuForTrace(args);
  makeParams(cam.final, args.cull);  // a bad camera or cull option fails before the load
  checkOutputs(args);
  if (args.backend == "gpu" && args.trace.empty() && shouldStream(args.points, args.stream))
    return cullPointsStreamed(args, cam);

  auto t = Clock::now();
  scene::LoadedPoints loaded = scene::loadPointScene(args.points);
  const glm::dvec3 fileOrigin = loaded.scene.origin;
  scene::toWorld(cam.axes, loaded.scene);  // the one mapping, as render's load applies it
  const std::vector<glm::vec4>& points = loaded.scene.points;
  const double loadMs = msSince(t);
  throwIfStopped();
  for (const std::string& w : loaded.warnings)
    std::fprintf(stderr, "lookout: warning: %s\n", w.c_str());
  // The camera options are in the file's coordinates; the points relative to its origin.
  printAxes(cam.axes);
  Camera camera = cam.final;
  camera.eye -= loaded.scene.origin;
  const gpu::CullParams params = makeParams(camera, args.cull);
  if (fileOrigin != glm::dvec3(0.0))
    std::printf(
        "origin  (%.17g, %.17g, %.17g): the file's large coordinates are kept relative to it\n",
        fileOrigin.x, fileOrigin.y, fileOrigin.z);

  t = Clock::now();
  const CullRun run =
      args.backend == "cpu" ? cullOnCpu(points, params) : cullOnGpu(args, cam, points, params);
  const double cullMs = msSince(t);
  std::printf("time    load %.1f ms  cull %.1f ms\n", loadMs, cullMs);
  writeOutputs(args, run.indices, run.view, run.statsJson,
               args.attributes ? &loaded.scene : nullptr);
  if (!args.out.empty())
    std::printf("wrote   %s (%zu rows: %s; x,y,z in view space; input order)\n", args.out.c_str(),
                run.indices.size(), csvColumns(loaded.scene, args.attributes).c_str());
  if (!args.stats.empty()) std::printf("wrote   %s\n", args.stats.c_str());
  return run.code;
}

// --objects: rows are bounding spheres; the objects cull keeps (c - eye).Out > t - r.
int cullObjectsCommand(const CullCmdArgs& args, const CameraSetup& cam) {
  if (args.backend != "gpu" && args.backend != "cpu")
    throw UsageError("--backend: expected gpu or cpu, got '" + args.backend + "'");
  requireGpuForTrace(args);
  checkOutputs(args);
  auto t = Clock::now();
  const std::vector<glm::vec4> spheres = scene::loadSpheres(args.points);
  const double loadMs = msSince(t);
  throwIfStopped();
  const gpu::ObjectCameraParams params = makeObjectParams(cam.final, args.cull);

  std::vector<uint32_t> kept;
  io::Json statsJson;
  int code = 0;
  t = Clock::now();
  if (args.backend == "cpu") {
    const cpu::ObjectCullResult r = cpu::cullObjects(spheres, gpu::objectCullParams(params));
    kept = r.keptIndices;
    statsJson = {{"backend", "cpu"}, {"stats", objectCountsJson(r.stats)}};
    std::printf("backend cpu (the reference)\n");
    printObjectCounts(stdout, r.stats);
    std::printf("\n");
  } else {
    gpu::Context ctx(contextOptions(args.device));
    gpu::Objects objects(ctx, scene::makeMeshLibrary());
    gpu::Renderer renderer(ctx);
    const std::vector<uint32_t> meshIds(spheres.size(), 0);
    objects.set(spheres, meshIds);
    const gpu::DrawPath path = objects.supports(gpu::DrawPath::IndirectCount)
                                   ? gpu::DrawPath::IndirectCount
                                   : gpu::DrawPath::PerObjectFallback;
    std::vector<gpu::DrawIndexedCmd> commands;
    const gpu::FrameResult frame = renderer.run(
        {.objects = &objects, .objectCull = params, .path = path, .commands = &commands});
    const gpu::ObjectResult& f = *frame.objects;
    if (!args.trace.empty()) {  // one output, complete before the CSV is written
      TraceOutput trace(args.trace);
      writeTraceCamera(trace.dir(), cam, cam.final, makeParams(cam.final, args.cull));
      writeTraceObjects(trace.dir(), spheres, meshIds, params, path, commands);
      trace.commit();
    }
    for (uint32_t i = 0; i < commands.size(); ++i)
      if (commands[i].instanceCount == 1)
        kept.push_back(path == gpu::DrawPath::IndirectCount ? commands[i].firstInstance : i);
    std::printf("backend gpu, device %s, draw path %s\n", ctx.info().name.c_str(),
                gpu::drawPathName(path));
    printObjectCounts(stdout, f.stats);
    std::printf("\n");
    statsJson = {{"backend", "gpu"},
                 {"stats", objectCountsJson(f.stats)},
                 {"draw_path", gpu::drawPathName(path)}};
    std::printf("draw    %s: %u VkDrawIndexedIndirectCommands, draw count %u\n",
                path == gpu::DrawPath::IndirectCount ? "vkCmdDrawIndexedIndirectCount"
                                                     : "vkCmdDrawIndexedIndirect",
                uint32_t(commands.size()), f.drawCount);
    for (size_t i = 0; i < std::min<size_t>(commands.size(), 4); ++i) {
      const gpu::DrawIndexedCmd& c = commands[i];
      std::printf(
          "        [%zu] {indexCount %u, instanceCount %u, firstIndex %u, vertexOffset %d, "
          "firstInstance %u}\n",
          i, c.indexCount, c.instanceCount, c.firstIndex, c.vertexOffset, c.firstInstance);
    }
    if (frame.gpu.valid) std::printf("gpu     cull %.2f ms (timestamps)\n", frame.gpu.cullMs);
    code = validationExitCode(ctx, 0);
  }
  std::printf("time    load %.1f ms  cull %.1f ms\n", loadMs, msSince(t));
  // View-space centres from the same float Tr on both backends, so their rows are identical.
  std::vector<glm::vec4> view;
  for (uint32_t i : kept) view.push_back(params.Tr * glm::vec4(glm::vec3(spheres[i]), 1.0f));
  writeOutputs(args, kept, view, statsJson);
  if (!args.out.empty())
    std::printf("wrote   %s (%zu rows: index,x,y,z of the kept spheres' centres in view space)\n",
                args.out.c_str(), kept.size());
  if (!args.stats.empty()) std::printf("wrote   %s\n", args.stats.c_str());
  return code;
}

}  // namespace

void addCullCommand(CLI::App& app, int& exitCode) {
  static CullCmdArgs args;
  auto* cmd = app.add_subcommand(
      "cull",
      "Cull a point file from the camera: keep p iff (p - eye).Out > t (the article's \"An\n"
      "Optimization\"), transform the survivors by Tr, and write them as CSV\n"
      "(index,x,y,z: input index, view-space position, input order, %.9g).\n"
      "Files: text 'x y z' or 'x,y,z' per line (# comments; optional intensity and r g b\n"
      "columns), PLY (ascii or binary, either byte order), .f32 (raw little-endian xyz),\n"
      "LAS 1.0-1.4 (uncompressed). Camera options are in the file's coordinates.\n"
      "--backend cpu runs the CPU reference; both write the same rows.");
  cmd->add_option("--points", args.points, "Point file to cull")->required();
  cmd->add_option("--backend", args.backend, "gpu or cpu")->capture_default_str();
  cmd->add_option("--out", args.out, "Write the survivors as CSV (atomically)");
  cmd->add_option("--stats", args.stats,
                  "Write the counts (and, on the GPU, compute invocations and dispatch time) as "
                  "JSON");
  cmd->add_flag("--objects", args.objects,
                "Rows are bounding spheres 'x y z r' or 'x,y,z,r': keep an object unless its "
                "centre is more than r behind the plane, (c - eye).Out > t - r");
  cmd->add_flag("--attributes", args.attributes,
                "Add the columns of the attributes the file has to the CSV: r,g,b (0-255, sRGB as "
                "stored), intensity, classification");
  addStreamOption(*cmd, args.stream,
                  "How the file is read (GPU backend): auto (streamed in chunks of 4M points, "
                  "the CSV appended chunk by chunk, in memory bounded by a few chunks, when its "
                  "header gives more than 8M points), always, or never (loaded whole)");
  cmd->add_option("--trace", args.trace,
                  "Also write the cull's inputs and outputs into DIR: camera.json, the input "
                  "points, every DrawCmd and SegmentStats, the survivors with their holes (with "
                  "--objects: each object's verdict, the tiles, the commands; docs/trace.md)")
      ->type_name("DIR");
  addCullOptions(*cmd, args.cull);
  addDeviceOptions(*cmd, args.device);
  addCameraOptions(*cmd, args.camera);
  addAxesOptions(*cmd, args.axes);
  cmd->callback([cmd, &exitCode] {
    // --objects reads spheres in the article's world (lookout's own format).
    args.camera.axes =
        args.objects ? scene::worldAxes() : resolveAxes(args.axes, args.points, false);
    const CameraSetup cam = buildCamera(*cmd, args.camera);
    // SIGINT/SIGTERM: the load, the cull and the rows stop at the next check; --out and --stats
    // are written together or not at all, so a stop writes nothing (app/cli/interrupt.h).
    exitCode = runStoppable("wrote nothing", [&] {
      return args.objects ? cullObjectsCommand(args, cam) : cullPointsCommand(args, cam);
    });
  });
}

}  // namespace lookout::app

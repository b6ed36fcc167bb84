// `lookout cull`: cull a point file from the camera, on the GPU or with the CPU reference, and
// write the survivors (input index and view-space position, in input order) as CSV.
#include "app/camera_options.h"
#include "app/commands.h"
#include "app/cull_options.h"
#include "app/gpu_session.h"
#include "app/report.h"
#include "cpu/cull.h"
#include "gpu/point_renderer.h"
#include "io/atomic_file.h"
#include "scene/point_file.h"

#include <algorithm>
#include <chrono>
#include <cinttypes>
#include <cstdio>

namespace lookout::app {

namespace {

struct CullCmdArgs {
  std::string points;
  std::string backend = "gpu";
  std::string out;
  bool objects = false;
  CameraArgs camera;
  CullArgs cull;
  DeviceArgs device;
};

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

void writeCsv(const std::string& path, const std::vector<uint32_t>& indices,
              const std::vector<glm::vec4>& view) {
  io::writeAtomically(path, [&](std::FILE* f) {
    std::fprintf(f, "index,x,y,z\n");
    for (size_t i = 0; i < indices.size(); ++i)
      std::fprintf(f, "%u,%.9g,%.9g,%.9g\n", indices[i], view[i].x, view[i].y, view[i].z);
  });
}

int cullPointsCommand(const CullCmdArgs& args, const CameraSetup& cam) {
  if (args.backend != "gpu" && args.backend != "cpu")
    throw std::invalid_argument("--backend: expected gpu or cpu, got '" + args.backend + "'");
  const gpu::CullParams params = makeParams(cam.final, args.cull);
  if (!args.out.empty()) io::checkWritable(args.out);

  auto t = Clock::now();
  const std::vector<glm::vec4> points = scene::loadPoints(args.points);
  const double loadMs = msSince(t);

  std::vector<uint32_t> indices;
  std::vector<glm::vec4> view;
  CullStats stats;
  int code = 0;
  t = Clock::now();
  if (args.backend == "cpu") {
    cpu::CullResult r = cpu::cullPoints(points, params);
    indices = std::move(r.keptIndices);
    view = std::move(r.survivors);
    stats = r.stats;
    std::printf("backend cpu (the reference: the shader's decision, term by term)\n");
    printCullStats(stdout, stats);
  } else {
    gpu::Context ctx(contextOptions(args.device));
    gpu::PointRenderer renderer(ctx);
    renderer.setPoints(points);
    gpu::CullOutput out;
    const gpu::FrameResult f = renderer.cull(params, &out);
    indices = std::move(out.indices);
    view = std::move(out.survivors);
    stats = f.stats;
    std::printf("backend gpu, device %s\n", ctx.info().name.c_str());
    printCullStats(stdout, stats);
    // The indirect commands as the draw would read them: one per segment, in input order.
    std::printf(
        "draw    vkCmdDrawIndirect of %zu VkDrawIndirectCommands (one per %u-point "
        "segment); vertexCount sums to %" PRIu64 "\n",
        out.drawCmds.size(), gpu::kPointsPerSegment, stats.kept);
    for (size_t i = 0; i < std::min<size_t>(out.drawCmds.size(), 4); ++i) {
      const gpu::DrawCmd& c = out.drawCmds[i];
      std::printf(
          "        [%zu] {vertexCount %u, instanceCount %u, firstVertex %u, firstInstance %u}\n", i,
          c.vertexCount, c.instanceCount, c.firstVertex, c.firstInstance);
    }
    if (out.drawCmds.size() > 4) std::printf("        ...\n");
    printGpuTimes(stdout, f, false);
    code = validationExitCode(ctx, 0);
  }
  const double cullMs = msSince(t);
  std::printf("time    load %.1f ms  cull %.1f ms\n", loadMs, cullMs);
  if (!args.out.empty()) {
    writeCsv(args.out, indices, view);
    std::printf("wrote   %s (%zu rows: index,x,y,z in view space, input order)\n", args.out.c_str(),
                indices.size());
  }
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
      "Files: text 'x y z' or 'x,y,z' per line (# comments), PLY (ascii or\n"
      "binary_little_endian; vertex x/y/z float or double), .f32 (raw little-endian xyz).\n"
      "--backend cpu runs the CPU reference; both write the same rows.");
  cmd->add_option("--points", args.points, "Point file to cull")->required();
  cmd->add_option("--backend", args.backend, "gpu or cpu")->capture_default_str();
  cmd->add_option("--out", args.out, "Write the survivors as CSV (atomically)");
  addCullOptions(*cmd, args.cull);
  addDeviceOptions(*cmd, args.device);
  addCameraOptions(*cmd, args.camera);
  cmd->callback(
      [cmd, &exitCode] { exitCode = cullPointsCommand(args, buildCamera(*cmd, args.camera)); });
}

}  // namespace lookout::app

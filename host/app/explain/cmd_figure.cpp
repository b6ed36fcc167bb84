// `lookout figure NAME --out F.png`: a figure (scene/figures.h), drawn by
// the observer's pass (gpu/observer_pass.h): its lines over its points, the points coloured by
// the article's camera's cull, seen by the figure's world-fixed observer.
#include "app/cli/camera_options.h"
#include "app/cli/commands.h"
#include "app/cli/gpu_session.h"
#include "app/cli/usage_error.h"
#include "gpu/cull_params.h"
#include "gpu/frame.h"
#include "gpu/observer_pass.h"
#include "io/atomic_file.h"
#include "io/png_write.h"
#include "scene/figures.h"

#include <cstdio>
#include <optional>
#include <stdexcept>

namespace lookout::app {

namespace {

struct FigureArgs {
  std::string name;
  std::string out;
  std::string size = "800x500";
  DeviceArgs device;
  CameraArgs camera;
};

void parseSize(const std::string& text, uint32_t& w, uint32_t& h) {
  unsigned long a = 0, b = 0;
  char x = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%lu%c%lu%c", &a, &x, &b, &extra) != 3 || x != 'x' || a < 64 ||
      b < 64 || a > 8192 || b > 8192)
    throw UsageError("--size: expected WxH with 64..8192 each, got '" + text + "'");
  w = uint32_t(a);
  h = uint32_t(b);
}

int drawFigure(const CLI::App& cmd, const FigureArgs& args) {
  uint32_t w = 0, h = 0;
  parseSize(args.size, w, h);
  // No camera option: each figure's own view of the article's camera.
  const CameraSetup setup = buildCamera(cmd, args.camera);
  const std::optional<Camera> camera =
      setup.articleDefault ? std::nullopt : std::optional<Camera>(setup.final);
  scene::FigureScene fig;
  try {
    fig = scene::makeFigure(args.name, double(w) / h, camera);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("figure: ") + e.what());
  }
  if (fig.lines.size() > gpu::ObserverPass::kMaxLineVertices)
    throw std::logic_error("figure " + fig.name + " has " + std::to_string(fig.lines.size()) +
                           " line vertices, more than the observer draws");
  io::checkWritable(args.out);
  io::removeStaleTemps(args.out);

  gpu::Context ctx(contextOptions(args.device));
  gpu::Submitter submitter(ctx);
  gpu::ObserverView observer;
  observer.camera = fig.observer;
  observer.view.width = w;
  observer.view.height = h;
  observer.view.fovYRadians = fig.fovYDegrees * kPi / 180.0;
  observer.view.nearPlane = 0.05f;
  observer.view.farPlane = 100.0f;
  observer.view.pointSize = 3.0f;
  observer.lines = fig.lines;
  // A vertex buffer of one point at least (a buffer cannot be empty); count 0 draws none.
  gpu::Buffer points(ctx, std::max<size_t>(fig.points.size(), 1) * sizeof(glm::vec4),
                     VK_BUFFER_USAGE_VERTEX_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                     gpu::MemoryUse::DeviceLocal);
  if (!fig.points.empty())
    gpu::upload(ctx, submitter, points, std::as_bytes(std::span(fig.points)));
  gpu::ObserverPass pass(ctx, w, h);
  pass.set(points, uint32_t(fig.points.size()), gpu::makeCullParams(fig.camera, 0.0f), observer);
  gpu::Frame({&pass}).run(submitter);

  const std::vector<uint8_t> png = io::encodePng(pass.pixels(), w, h);
  io::OutputFile file(args.out);
  std::fwrite(png.data(), 1, png.size(), file.file());
  file.commit();
  std::printf("figure  %s: %s\n", fig.name.c_str(), fig.caption.c_str());
  std::printf("drawn   %zu lines, %zu points, %ux%u, device %s\n", fig.lines.size() / 2,
              fig.points.size(), w, h, ctx.info().name.c_str());
  std::printf("wrote   %s\n", args.out.c_str());
  return validationExitCode(ctx, 0);
}

}  // namespace

void addFigureCommand(CLI::App& app, int& exitCode) {
  static FigureArgs args;
  std::string names;
  for (const std::string& n : scene::figureNames()) names += (names.empty() ? "" : ", ") + n;
  auto* cmd = app.add_subcommand(
      "figure",
      "Draw a figure with lookout's renderer: vectors, planes and labels as lines, built with\n"
      "lookout's own math from the article's camera (eye -1,0,1, target -2,0,2; axes, views,\n"
      "rotations and example before its pitch 45, the others after it), seen by a world-fixed\n"
      "observer. The article's Figs 1-2 (axes), 3 (look-up), 4 (views), 5 (new-axes), 6-7\n"
      "(up), 8-9 (distance), 10 (example), 11 (verified); rotations and sphere are lookout's\n"
      "own, and buffers is a diagram of a frame. The camera options replace the article's camera, "
      "to\n"
      "turn a figure around (not the diagram). Names: " +
          names + ".\nThe walkthrough (docs/walkthrough.md) shows each beside its text.");
  cmd->add_option("name", args.name, "Which figure: " + names)->required();
  cmd->add_option("--out", args.out, "The PNG to write (atomically)")->required();
  cmd->add_option("--size", args.size, "Image size WxH")->capture_default_str();
  addDeviceOptions(*cmd, args.device);
  addCameraOptions(*cmd, args.camera);
  cmd->callback([&exitCode, cmd] { exitCode = drawFigure(*cmd, args); });
}

}  // namespace lookout::app

// `lookout verify`: the GPU cull against the CPU reference on generated data, chunk by chunk, so
// any count fits in memory. Exit 1 on any difference in what was kept, in the order, in the
// counts, or in a value beyond the stated tolerance. `--raster` checks the compute rasterizer
// instead (app/verify/verify_raster.h).
#include "app/cli/camera_options.h"
#include "app/cli/commands.h"
#include "app/cli/cull_options.h"
#include "app/cli/gpu_session.h"
#include "app/cli/interrupt.h"
#include "app/cli/report.h"
#include "app/cli/usage_error.h"
#include "app/verify/verify_index.h"
#include "app/verify/verify_raster.h"
#include "cpu/cull.h"
#include "cpu/cull_objects.h"
#include "gpu/renderer.h"
#include "scene/meshes.h"

#include <unistd.h>

#include <algorithm>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>

namespace lookout::app {

namespace {

constexpr double kValueTolerance = kSurvivorTolerance;

struct VerifyArgs {
  uint64_t count = 1000000;
  uint32_t seed = 1;
  uint64_t chunk = uint64_t(1) << 22;
  bool objects = false;
  bool raster = false;
  std::string scene;  // --scene DIR: an index's node decisions instead
  std::string kernel = "both";
  CameraArgs camera;
  CullArgs cull;
  DeviceArgs device;
};

// Points for one chunk: mostly uniform around the eye, plus the cases that break careless
// culls: points within an ulp or two of each plane the mode tests, and NaN / Inf coordinates.
std::vector<glm::vec4> makeChunk(uint64_t n, uint32_t seed, const Camera& cam,
                                 const gpu::CullParams& params) {
  std::mt19937 rng(seed);
  auto unit = [&] { return double(rng() >> 5) * (1.0 / 134217728.0); };  // [0, 1)
  const glm::dvec3 eye = cam.eye, o = out(cam.R), r = right(cam.R), u = up(cam.R);
  const double t = params.Out.w;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  std::vector<glm::vec4> points(n);
  for (auto& p : points) {
    const uint32_t kind = rng() % 100;
    glm::dvec3 q;
    if (kind < 6) {
      // On the plane d == t, give or take the rounding to float.
      q = eye + (t + (unit() - 0.5) * 1e-6) * o + (unit() - 0.5) * 40 * r + (unit() - 0.5) * 40 * u;
    } else if (kind < 9 && params.cullMode == gpu::kCullModeFrustum) {
      // On a side plane: (p - eye).n == 0 for one of the four normals.
      const glm::dvec3 n4 = glm::dvec3(params.sides[rng() % 4]);
      glm::dvec3 a = (unit() - 0.5) * 40 * r + (unit() - 0.5) * 40 * u + unit() * 30 * o;
      q = eye + a - (glm::dot(a, n4) / glm::dot(n4, n4)) * n4;
    } else if (kind < 10 && params.cullMode == gpu::kCullModeFrustum) {
      q = eye + double(params.farPlane.x) * o + (unit() - 0.5) * 4 * r;  // on the far plane
    } else {
      q = eye + glm::dvec3(unit() - 0.5, unit() - 0.5, unit() - 0.5) * 40.0;
    }
    p = glm::vec4(glm::vec3(q), 1.0f);
    if (kind == 99) p[rng() % 3] = (rng() % 3 == 0) ? nan : (rng() % 2 ? inf : -inf);
  }
  return points;
}

// Spheres for one chunk: uniform, plus spheres straddling the plane (centre behind it by less
// than the radius: kept), exactly at d == t - r give or take float rounding, and NaN / Inf.
std::vector<glm::vec4> makeSphereChunk(uint64_t n, uint32_t seed, const Camera& cam,
                                       const gpu::ObjectCameraParams& params) {
  const double t = params.Out.w;
  const bool frustum = params.cullMode == gpu::kCullModeFrustum;
  std::mt19937 rng(seed);
  auto unit = [&] { return double(rng() >> 5) * (1.0 / 134217728.0); };
  const glm::dvec3 eye = cam.eye, o = out(cam.R), r = right(cam.R), u = up(cam.R);
  std::vector<glm::vec4> spheres(n);
  for (auto& s : spheres) {
    const uint32_t kind = rng() % 100;
    const double radius = 0.05 + unit();
    glm::dvec3 c;
    if (kind < 10)  // straddling: d in (t - r, t)
      c = eye + (t - unit() * radius) * o + (unit() - 0.5) * 40 * r + (unit() - 0.5) * 40 * u;
    else if (kind < 16)  // on the limit d == t - r
      c = eye + (t - radius + (unit() - 0.5) * 1e-6) * o + (unit() - 0.5) * 40 * r;
    else if (kind < 24 && frustum) {  // a side plane's limit: distance == -r
      const glm::dvec3 nk = glm::dvec3(params.sides[rng() % 4]);
      const glm::dvec3 a = (unit() - 0.5) * 40 * r + (unit() - 0.5) * 40 * u + unit() * 30 * o;
      c = eye + a - (glm::dot(a, nk) + radius + (unit() - 0.5) * 1e-6) * nk;
    } else if (kind < 28 && frustum)  // the far plane's limit: d == far + r
      c = eye + (double(params.eye.w) + radius + (unit() - 0.5) * 1e-6) * o +
          (unit() - 0.5) * 4 * r;
    else
      c = eye + glm::dvec3(unit() - 0.5, unit() - 0.5, unit() - 0.5) * 40.0;
    s = glm::vec4(glm::vec3(c), float(radius));
    if (kind == 99)
      s[rng() % 4] = rng() % 2 ? std::numeric_limits<float>::quiet_NaN()
                               : std::numeric_limits<float>::infinity();
  }
  return spheres;
}

// A stop signal between two chunks: what was compared so far, and whether it matched. Nothing
// is written by verify, so there is nothing to remove.
struct VerifyStopped {
  std::string where;  // "after 3 of 10 chunks of the points (... compared, ...)"
};

VerifyStopped stoppedAt(const char* what, uint64_t done, uint64_t chunks, uint64_t compared,
                        uint64_t mismatches) {
  return {"after " + std::to_string(done) + " of " + std::to_string(chunks) + " chunks of the " +
          what + " (" + std::to_string(compared) + " compared, " +
          (mismatches ? "some differ" : "all matched") + ")"};
}

// Totals over the chunks, reason by reason (a point cull's CullStats add up with +=).
void addStats(gpu::ObjectStats& total, const gpu::ObjectStats& s) {
  total.objectsIn += s.objectsIn;
  total.kept += s.kept;
  total.culled += s.culled;
  total.nonFinite += s.nonFinite;
  total.behind += s.behind;
  total.beyondFar += s.beyondFar;
  total.outsideSides += s.outsideSides;
}

int verifyObjects(const VerifyArgs& args, const CameraSetup& cam) {
  const gpu::ObjectCameraParams params = makeObjectParams(cam.final, args.cull);
  gpu::Context ctx(contextOptions(args.device));
  const scene::MeshLibrary meshes = scene::makeMeshLibrary();
  const std::vector<gpu::MeshRange> ranges = gpu::meshRanges(meshes);
  gpu::Objects objects(ctx, meshes);
  gpu::Renderer renderer(ctx);
  const uint64_t chunk = std::min<uint64_t>(args.chunk, uint64_t(1) << 20);
  const uint64_t chunks = (args.count + chunk - 1) / chunk;
  uint64_t mismatches = 0;
  gpu::ObjectStats cpuTotal{};  // 2^32 objects at most, as for points
  std::vector<gpu::DrawPath> paths = {gpu::DrawPath::PerObjectFallback};
  if (objects.supports(gpu::DrawPath::IndirectCount)) paths.push_back(gpu::DrawPath::IndirectCount);
  for (uint64_t c = 0; c < chunks; ++c) {
    if (StopOnSignal::received()) throw stoppedAt("objects", c, chunks, c * chunk, mismatches);
    const uint64_t n = std::min(chunk, args.count - c * chunk);
    const auto spheres = makeSphereChunk(n, args.seed * 7919u + uint32_t(c), cam.final, params);
    std::vector<uint32_t> meshIds(n);
    for (uint64_t i = 0; i < n; ++i) meshIds[i] = uint32_t(i % ranges.size());
    objects.set(spheres, meshIds);
    const cpu::ObjectCullResult ref = cpu::cullObjects(spheres, gpu::objectCullParams(params));
    addStats(cpuTotal, ref.stats);
    for (gpu::DrawPath path : paths) {
      std::vector<gpu::DrawIndexedCmd> gpuCmds;
      const gpu::ObjectResult f =
          *renderer
               .run({.objects = &objects, .objectCull = params, .path = path, .commands = &gpuCmds})
               .objects;
      const auto cpuCmds =
          cpu::objectCommands(ref, meshIds, ranges, path == gpu::DrawPath::IndirectCount);
      const bool same = gpuCmds.size() == cpuCmds.size() &&
                        std::memcmp(gpuCmds.data(), cpuCmds.data(),
                                    cpuCmds.size() * sizeof(gpu::DrawIndexedCmd)) == 0 &&
                        sameObjectCounts(f.stats, ref.stats);
      mismatches += !same;
    }
  }
  std::printf("verify  %" PRIu64 " objects in %" PRIu64 " chunk%s, seed %u, draw paths:",
              args.count, chunks, chunks == 1 ? "" : "s", args.seed);
  for (gpu::DrawPath p : paths) std::printf(" %s", gpu::drawPathName(p));
  std::printf("\ncpu     ");
  printObjectCounts(stdout, cpuTotal);
  std::printf("\n");
  std::printf("result  %s: %" PRIu64
              " chunk/path comparisons differ from the CPU's commands "
              "(byte for byte)\n",
              mismatches ? "MISMATCH" : "MATCH", mismatches);
  return validationExitCode(ctx, mismatches ? 1 : 0);
}

// The stable point kernels --kernel asks for: both work splits, or one.
std::vector<gpu::CullKernel> kernelsToVerify(const std::string& name) {
  if (name == "both") return {gpu::CullKernel::StableLanes, gpu::CullKernel::StableSubgroups};
  if (name == "lanes") return {gpu::CullKernel::StableLanes};
  if (name == "subgroups") return {gpu::CullKernel::StableSubgroups};
  throw UsageError("--kernel: expected both, lanes or subgroups, got '" + name + "'");
}

// One stable kernel's comparison with the CPU, over all chunks.
struct KernelTally {
  gpu::CullKernel kernel;
  CullStats gpu;
  uint64_t indexMismatches = 0, valueMismatches = 0;
  double worst = 0;
  bool matches(const CullStats& cpu) const {
    return gpu == cpu && indexMismatches == 0 && valueMismatches == 0;
  }
};

void compare(KernelTally& t, const gpu::CullOutput& gpu, const cpu::CullResult& ref) {
  // Indices: position by position (order matters), plus any length difference.
  const size_t common = std::min(gpu.indices.size(), ref.keptIndices.size());
  uint64_t bad = std::max(gpu.indices.size(), ref.keptIndices.size()) - common;
  for (size_t i = 0; i < common; ++i) bad += gpu.indices[i] != ref.keptIndices[i];
  t.indexMismatches += bad;
  if (bad == 0)
    for (size_t i = 0; i < common; ++i)
      for (int k = 0; k < 4; ++k) {
        const double e = std::abs(double(gpu.survivors[i][k]) - double(ref.survivors[i][k]));
        t.worst = std::max(t.worst, e);
        t.valueMismatches += e > kValueTolerance * (1.0 + std::abs(double(ref.survivors[i][k])));
      }
}

// Before any work, for the points and the objects alike: a count of 0 would compare nothing and
// print MATCH, a chunk of 0 would divide by zero.
void checkCounts(const VerifyArgs& args) {
  if (args.count < 1 || args.count > uint64_t(1) << 32)
    throw UsageError("--count: expected 1..4294967296, got " + std::to_string(args.count));
  if (args.chunk < 1024 || args.chunk > (uint64_t(1) << 26))
    throw UsageError("--chunk: expected 1024..67108864 points, got " + std::to_string(args.chunk));
}

int verifyPoints(const VerifyArgs& args, const CameraSetup& cam) {
  std::vector<KernelTally> tallies;
  for (gpu::CullKernel k : kernelsToVerify(args.kernel)) tallies.push_back({k});
  const gpu::CullParams params = makeParams(cam.final, args.cull);
  gpu::Context ctx(contextOptions(args.device));
  gpu::Renderer renderer(ctx);
  gpu::Points gpuPoints(ctx);
  const bool tty = isatty(STDERR_FILENO);

  CullStats cpuTotal;
  const uint64_t chunks = (args.count + args.chunk - 1) / args.chunk;
  for (uint64_t c = 0; c < chunks; ++c) {
    if (StopOnSignal::received()) {
      uint64_t bad = 0;
      for (const KernelTally& t : tallies) bad += t.indexMismatches + t.valueMismatches;
      throw stoppedAt("points", c, chunks, c * args.chunk, bad);
    }
    const uint64_t n = std::min(args.chunk, args.count - c * args.chunk);
    const std::vector<glm::vec4> points =
        makeChunk(n, args.seed * 7919u + uint32_t(c), cam.final, params);
    gpuPoints.set(points);
    const cpu::CullResult ref = cpu::cullPoints(points, params);
    cpuTotal += ref.stats;
    for (KernelTally& t : tallies) {
      gpu::CullOutput gpu;
      t.gpu +=
          renderer
              .run({.points = &gpuPoints, .cull = params, .kernel = t.kernel, .survivors = &gpu})
              .stats;
      compare(t, gpu, ref);
    }
    if (tty)
      std::fprintf(stderr, "\rverify: chunk %" PRIu64 "/%" PRIu64 " (%" PRIu64 " points)%s", c + 1,
                   chunks, (c + 1) * args.chunk > args.count ? args.count : (c + 1) * args.chunk,
                   c + 1 == chunks ? "\n" : "");
  }

  const gpu::CullKernel chosen = gpu::stableKernelFor(ctx);
  std::printf("verify  %" PRIu64 " points in %" PRIu64 " chunk%s, seed %u, mode %s, device %s\n",
              args.count, chunks, chunks == 1 ? "" : "s", args.seed, cullModeName(args.cull.mode),
              ctx.info().name.c_str());
  std::printf("cpu     ");
  printCullStats(stdout, cpuTotal);
  bool all = true;
  for (const KernelTally& t : tallies) {
    const bool ok = t.matches(cpuTotal);
    all = all && ok;
    std::printf("gpu     %s%s: ", gpu::kernelName(t.kernel),
                t.kernel == chosen ? " (the one this device uses)" : "");
    printCullStats(stdout, t.gpu);
    std::printf("result  %s: %" PRIu64 " kept-list mismatches, %" PRIu64
                " values beyond tolerance, max |GPU - CPU| %.3g (tolerance %.0e x (1 + |v|))\n",
                ok ? "MATCH" : "MISMATCH", t.indexMismatches, t.valueMismatches, t.worst,
                kValueTolerance);
  }
  return validationExitCode(ctx, all ? 0 : 1);
}

// Points, then spheres, in the same mode, then the rasterizer: one run checks every kernel.
int verifyAll(const VerifyArgs& args, const CameraSetup& cam) {
  if (args.raster) return verifyRaster(args.seed, cam.final, args.device);
  if (!args.scene.empty())
    return verifyIndex(args.scene, args.seed, cam, cullSettings(args.cull), args.device);
  checkCounts(args);
  if (args.objects) return verifyObjects(args, cam);
  const int points = verifyPoints(args, cam);
  VerifyArgs spheres = args;
  spheres.count = std::min<uint64_t>(args.count, uint64_t(1) << 20);
  const int objects = verifyObjects(spheres, cam);
  if (StopOnSignal::received())
    throw VerifyStopped{std::string("before the rasterizer, the points and objects ") +
                        (std::max(points, objects) == 0 ? "matched" : "differed")};
  return std::max({points, objects, verifyRaster(args.seed, cam.final, args.device)});
}

// SIGINT/SIGTERM stop the comparison between chunks (a chunk in flight is finished): one line
// says how far it got, what it found, and the exit code is 128 + the signal (app/cli/interrupt.h).
int verify(const VerifyArgs& args, const CameraSetup& cam) {
  const StopOnSignal stopOnSignal;
  try {
    return verifyAll(args, cam);
  } catch (const VerifyStopped& s) {
    std::fflush(stdout);
    const int signal = StopOnSignal::received();
    std::fprintf(stderr, "lookout: stopped by %s %s; wrote nothing\n", signalName(signal),
                 s.where.c_str());
    return 128 + signal;
  }
}

}  // namespace

void addVerifyCommand(CLI::App& app, int& exitCode) {
  static VerifyArgs args;
  auto* cmd = app.add_subcommand(
      "verify",
      "Run the GPU cull and the CPU reference on generated points (uniform, plus points within\n"
      "an ulp of each plane and NaN/Inf coordinates) and compare: the kept lists must be equal\n"
      "in content and order, the counts equal, and each survivor coordinate within 1e-5 x\n"
      "(1 + |v|). Works chunk by chunk, so --count may be 100M or more. Then the objects cull\n"
      "on spheres (straddling the plane, on the limit d == t - r, NaN/Inf), every draw path,\n"
      "commands compared byte for byte. Then the compute rasterizer (see --raster), since every\n"
      "image lookout renders goes through it: on lavapipe (2 cores) it adds 0.7 s with the\n"
      "shader caches warm, about 10 s on a first run while llvmpipe compiles its kernels.\n"
      "Exit 1 on any mismatch.");
  cmd->add_option("--count", args.count, "Points to generate (1..2^32)")
      ->check(wholeNumber())
      ->capture_default_str();
  cmd->add_option("--seed", args.seed, "Seed of the generator")->capture_default_str();
  cmd->add_option("--chunk", args.chunk, "Points generated and compared at a time (1024..2^26)")
      ->check(wholeNumber())
      ->capture_default_str();
  cmd->add_flag(
      "--objects", args.objects,
      "Verify only the objects cull: spheres (uniform, straddling the plane, on the limit "
      "d == t - r, NaN/Inf), every draw path, commands compared byte for byte. Without "
      "it, verify runs the points, then up to 1M spheres, then the rasterizer");
  auto* raster = cmd->add_flag(
      "--raster", args.raster,
      "Verify only the compute rasterizer, the pixels the cull's survivors land on: six "
      "generated scenes (sparse; dense with duplicated "
      "points, equal depths only the slot orders; points on pixel corners and edges and half a "
      "subpixel off them; depths at the near and far planes and between the eye and the near "
      "plane; NaN, Inf and overflowing coordinates; the frustum cull in chunks of three "
      "segments), at point sizes 1 to 8, drawn by every compute kernel the device has "
      "(compute needs 64-bit buffer atomics, compute32 runs anywhere) and by the CPU reference "
      "(host/cpu/raster.cpp), compared word for word: each pixel's slot (which point won) and "
      "depth bits. The scenes fix their own counts, sizes and cull modes, so only --seed and "
      "the camera options apply (the others are refused with it; without it, they shape the "
      "cull's check and the rasterizer's scenes stay these)");
  auto* scene = cmd->add_option(
      "--scene", args.scene,
      "Verify only an index's node decisions (a directory `lookout index` or PotreeConverter "
      "2.x wrote, or its metadata.json): every node's sphere and level-of-detail test on the "
      "GPU against the CPU reference, bit for bit, then the drawn nodes, from the camera `render "
      "--scene "
      "DIR` would use with the same options (given, or fitted to the index) and 24 random "
      "cameras around the index (both cull modes, some with a point budget); then the points "
      "render's camera draws, through the GPU cull and the CPU reference, compared as the "
      "points are");
  cmd->add_option("--kernel", args.kernel,
                  "Which stable point kernels to compare: both, lanes (a segment per invocation, "
                  "what CPU devices use) or subgroups (a segment per subgroup, what GPUs use)")
      ->capture_default_str();
  addCullOptions(*cmd, args.cull);
  addDeviceOptions(*cmd, args.device);
  addCameraOptions(*cmd, args.camera);
  for (const char* name : {"--objects", "--count", "--chunk", "--kernel", "--mode", "--tolerance",
                           "--fov", "--aspect", "--far"})
    raster->excludes(cmd->get_option(name));
  for (const char* name : {"--objects", "--raster", "--count", "--chunk", "--kernel"})
    scene->excludes(cmd->get_option(name));
  cmd->callback([cmd, &exitCode] { exitCode = verify(args, buildCamera(*cmd, args.camera)); });
}

}  // namespace lookout::app

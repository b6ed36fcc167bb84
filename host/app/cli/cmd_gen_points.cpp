// `lookout gen-points`: a test cloud of any size written in a stream (bounded memory), so that
// anyone can make the files the README's figures and the bench's streaming rows use.
//
// The cloud is a torus (ring radius 20, tube radius 6, centred on --offset, its axis tilted so
// no view of it is edge-on), each point with a colour (hue by its angle around the ring, shaded
// by the angle around the tube), an intensity (bright on the tube's outside) and a class (one of
// six sectors around the ring, classes 1-6), so every --color mode draws something different.
#include "app/bench/bench_util.h"
#include "app/cli/camera_options.h"
#include "app/cli/commands.h"
#include "app/cli/stopwatch.h"
#include "io/atomic_file.h"
#include "scene/point_writer.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <stdexcept>
#include <vector>

namespace lookout::app {

namespace {

struct GenArgs {
  uint64_t count = 1000000;
  std::string out;
  uint64_t seed = 1;
  bool colors = false;
  std::string offset;
};

constexpr double kTwoPi = 6.283185307179586;

uint32_t hueColor(double hue, double shade) {
  // Hue (0..1) around the colour wheel at full saturation, then scaled by shade (0..1).
  const double h = 6.0 * (hue - std::floor(hue));
  const double x = 1.0 - std::fabs(std::fmod(h, 2.0) - 1.0);
  double rgb[3] = {0, 0, 0};
  const int sector = int(h) % 6;
  const int order[6][3] = {{0, 1, 2}, {1, 0, 2}, {2, 0, 1}, {2, 1, 0}, {1, 2, 0}, {0, 2, 1}};
  rgb[order[sector][0]] = 1.0;
  rgb[order[sector][1]] = x;
  uint32_t c = 0;
  for (int k = 0; k < 3; ++k) c |= uint32_t(std::lround(255.0 * rgb[k] * shade)) << (8 * k);
  return c | 0xff000000u;
}

scene::WrittenPoint torusPoint(Pcg32& rng, const glm::dvec3& centre) {
  const double u = rng.unit(), v = rng.unit();
  const double a = kTwoPi * u, b = kTwoPi * v;
  const double ring = 20.0, tube = 6.0 * (0.97 + 0.03 * rng.unit());
  const glm::dvec3 flat((ring + tube * std::cos(b)) * std::cos(a), tube * std::sin(b),
                        (ring + tube * std::cos(b)) * std::sin(a));
  // Tilted 30 degrees about x.
  const double c = std::cos(0.5235987755982988), s = std::sin(0.5235987755982988);
  const glm::dvec3 p(flat.x, c * flat.y - s * flat.z, s * flat.y + c * flat.z);
  scene::WrittenPoint w;
  w.position = centre + p;
  w.color = hueColor(u, 0.55 + 0.45 * (0.5 + 0.5 * std::cos(b)));
  w.intensity = uint16_t(std::lround(65535.0 * (0.5 + 0.5 * std::cos(b))));
  w.classification = uint8_t(1 + int(6.0 * u) % 6);
  return w;
}

int genPoints(const GenArgs& args) {
  const scene::WriteFormat format = scene::writeFormatFor(args.out);
  const glm::dvec3 centre =
      args.offset.empty() ? glm::dvec3(0.0) : parseVec3("--offset", args.offset);
  const bool large = glm::any(glm::greaterThan(glm::abs(centre), glm::dvec3(65536.0)));
  if (format == scene::WriteFormat::F32 && large)
    std::fprintf(stderr,
                 "lookout: warning: --offset: float32 keeps about %g units of detail there; "
                 ".las or .ply keep more\n",
                 std::ldexp(1.0, std::ilogb(glm::length(centre)) - 23));
  if (format == scene::WriteFormat::Las && args.count > UINT32_MAX)
    throw std::invalid_argument("--count: LAS 1.2 holds at most 4294967295 points; use .f32");
  io::checkWritable(args.out);
  const auto start = Clock::now();
  auto lastReport = start;
  constexpr size_t kChunk = size_t(1) << 20;
  io::writeAtomically(args.out, [&](std::FILE* f) {
    scene::PointWriter writer(
        f, format, args.count, args.colors, large,
        format == scene::WriteFormat::Las ? glm::round(centre) : glm::dvec3(0.0));
    Pcg32 rng(args.seed);
    std::vector<scene::WrittenPoint> chunk;
    chunk.reserve(kChunk);
    for (uint64_t done = 0; done < args.count;) {
      chunk.clear();
      const uint64_t n = std::min<uint64_t>(kChunk, args.count - done);
      for (uint64_t i = 0; i < n; ++i) chunk.push_back(torusPoint(rng, centre));
      writer.write(chunk);
      done += n;
      if (msSince(lastReport) > 5000.0) {
        lastReport = Clock::now();
        std::printf("gen     %llu / %llu points (%.0f%%)\n", (unsigned long long)done,
                    (unsigned long long)args.count, 100.0 * double(done) / double(args.count));
        std::fflush(stdout);
      }
    }
    writer.finish();
  });
  std::printf("wrote   %s: %llu points (torus, seed %llu%s) in %.0f ms\n", args.out.c_str(),
              (unsigned long long)args.count, (unsigned long long)args.seed,
              args.colors ? ", with colours" : "", msSince(start));
  return 0;
}

}  // namespace

void addGenPointsCommand(CLI::App& app, int& exitCode) {
  static GenArgs args;
  auto* cmd = app.add_subcommand(
      "gen-points",
      "Write a test point cloud of any size (a tilted torus, deterministic from --seed) as .f32,\n"
      "binary PLY or LAS 1.2, streamed: memory use does not grow with --count. The file is\n"
      "written atomically. Every point has an intensity and a class (LAS) and, with --colors,\n"
      "a colour (PLY, LAS).");
  cmd->add_option("--count", args.count, "Number of points")
      ->capture_default_str()
      ->check(CLI::Range(uint64_t(1), uint64_t(1) << 40));
  cmd->add_option("--out", args.out, "Output file: F.f32, F.ply or F.las")->required();
  cmd->add_option("--seed", args.seed, "Seed of the generator (same seed, same file)")
      ->capture_default_str();
  cmd->add_flag("--colors", args.colors, "Give each point a colour (PLY and LAS)");
  cmd->add_option("--offset", args.offset,
                  "Centre the torus here (e.g. 500000,4200000,30 for georeferenced-size "
                  "coordinates)")
      ->type_name("x,y,z")
      ->check(vec3Check());
  cmd->callback([&exitCode] { exitCode = genPoints(args); });
}

}  // namespace lookout::app

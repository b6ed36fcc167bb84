// `lookout index FILE --out DIR`: an octree of a point file in Potree 2.0's format
// (index/potree_format.h), for viewers that draw what the camera sees and, later, for lookout's
// own level-of-detail rendering. The index keeps the file's coordinates and records its axes.
#include "app/cli/axes_options.h"
#include "app/cli/commands.h"
#include "app/cli/interrupt.h"
#include "app/cli/progress.h"
#include "app/cli/stopwatch.h"
#include "index/index_axes.h"
#include "index/index_dir.h"
#include "index/octree_build.h"
#include "index/potree_write.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <span>
#include <string>

namespace lookout::app {

namespace {

struct IndexArgs {
  std::string file, out;
  AxesArgs axes;
  uint32_t maxLeafPoints = 20000;
  uint64_t maxChunkPoints = 0;  // 0: from the memory available
};

// On a terminal, stderr's bar redrawn per phase (app/cli/progress.h, as a path's frames are);
// in a log or a pipe, a line per phase every 5 s. On stderr, so stdout stays the report.
class PhaseProgress {
 public:
  void operator()(index::BuildPhase phase, uint64_t done, uint64_t total) {
    throwIfStopped();
    const bool newPhase = phase != phase_;
    if (!newPhase && msSince(last_) < (out_.terminal() ? 200.0 : 5000.0)) return;
    if (newPhase) finish();
    phase_ = phase;
    total_ = total;
    last_ = Clock::now();
    draw(done);
  }
  // The bar of the last phase drawn full, its line ended (a terminal only).
  void end() { finish(); }

 private:
  void draw(uint64_t done) {
    static const char* const names[] = {"counting", "cells", "storing", "nodes"};
    const char* what = names[int(phase_)];
    char text[160];
    if (total_ && out_.terminal()) {
      std::snprintf(text, sizeof text, "%-8s ", what);
      std::string bar = text + progressBar(done, total_);
      std::snprintf(text, sizeof text, " %llu/%llu points  ", (unsigned long long)done,
                    (unsigned long long)total_);
      out_.redraw(bar + text);
    } else if (total_) {
      std::snprintf(text, sizeof text, "index   %s %llu/%llu points (%.0f%%)", what,
                    (unsigned long long)done, (unsigned long long)total_,
                    100.0 * double(done) / double(total_));
      out_.line(text);
    } else {
      std::snprintf(text, sizeof text, "index   %s %llu points", what, (unsigned long long)done);
      if (out_.terminal())
        out_.redraw(std::string(text) + "  ");
      else
        out_.line(text);
    }
    shown_ = true;
  }
  void finish() {
    if (!out_.terminal() || !shown_) return;
    if (total_) draw(total_);
    out_.endLine();
    shown_ = false;
  }
  ProgressStream out_{stderr};
  bool shown_ = false;
  index::BuildPhase phase_ = index::BuildPhase::Counting;
  uint64_t total_ = 0;
  Clock::time_point last_ = Clock::now() - std::chrono::seconds(10);
};

// MemAvailable (/proc/meminfo) in bytes, or 0 where it is not known.
uint64_t memoryAvailable() {
  std::FILE* f = std::fopen("/proc/meminfo", "r");
  if (!f) return 0;
  char line[256];
  unsigned long long kib = 0;
  while (std::fgets(line, sizeof line, f))
    if (std::sscanf(line, "MemAvailable: %llu kB", &kib) == 1) break;
  std::fclose(f);
  return uint64_t(kib) * 1024;
}

// A chunk of 2^24 points (320 MiB in memory), fewer if a quarter of the available memory is less.
uint64_t chunkPoints() {
  const uint64_t available = memoryAvailable();
  const uint64_t most = uint64_t(1) << 24;
  if (available == 0) return most;
  return std::clamp<uint64_t>(available / 4 / sizeof(index::IndexPoint), 1u << 20, most);
}

std::string describeScale(const index::Quantization& q) {
  char s[160];
  if (q.scale.x == q.scale.y && q.scale.y == q.scale.z)
    std::snprintf(s, sizeof s, "%g", q.scale.x);
  else
    std::snprintf(s, sizeof s, "%g,%g,%g", q.scale.x, q.scale.y, q.scale.z);
  return s;
}

int indexCommand(const IndexArgs& args) {
  const auto start = Clock::now();
  const scene::FileAxes axes = resolveAxes(args.axes, args.file, false);
  index::IndexDirectory out(args.out);  // refuses a bad DIR before the file is read
  index::BuildOptions options;
  options.maxLeafPoints = args.maxLeafPoints;
  options.maxChunkPoints = args.maxChunkPoints ? args.maxChunkPoints : chunkPoints();
  options.scratchDir = out.temp() + "/chunks";
  options.sourceAxes = axes;
  PhaseProgress progress;
  index::NodeWriter nodes(out.temp());
  index::Octree tree =
      index::buildOctree([&] { return scene::PointReader::open(args.file); }, options,
                         [&](const index::Octree& t, index::OctreeNode& n,
                             std::span<const index::IndexPoint> p) { nodes.write(t, n, p); },
                         [&](index::BuildPhase phase, uint64_t done, uint64_t total) {
                           progress(phase, done, total);
                         });
  progress.end();
  nodes.close();
  tree.name = std::filesystem::path(args.file).stem().string();
  throwIfStopped();
  index::writeMetadata(tree, out.temp(),
                       index::writeHierarchy(tree, out.temp(), index::kHierarchyStepSize));
  out.commit();
  const index::Quantization& q = tree.quantization;
  std::printf("read    %s: %llu points\n", args.file.c_str(), (unsigned long long)tree.totalPoints);
  const index::AxisMap map = index::axisMap(axes);
  if (map.identity)
    std::printf("axes    %s: the index keeps the file's coordinates\n",
                scene::describe(axes).c_str());
  else
    std::printf("axes    %s, into the index's right-handed z up: %s\n",
                scene::describe(axes).c_str(), index::describe(map).c_str());
  if (q.exact)
    std::printf("scale   %s, the LAS's own: every point exact\n", describeScale(q).c_str());
  else
    std::printf("scale   %s (chosen from the extent): a point moves at most %g per axis\n",
                describeScale(q).c_str(), std::max({q.scale.x, q.scale.y, q.scale.z}) / 2);
  std::printf("nodes   %zu, depth %d, root spacing %g\n", tree.nodes.size(), tree.depth,
              tree.spacing);
  std::printf("wrote   %s (Potree 2.0, DEFAULT) in %.0f ms\n", args.out.c_str(), msSince(start));
  return 0;
}

}  // namespace

void addIndexCommand(CLI::App& app, int& exitCode) {
  static IndexArgs args;
  auto* cmd = app.add_subcommand(
      "index",
      "Build an octree of any point file lookout reads as a Potree 2.0 index\n"
      "(metadata.json, hierarchy.bin, octree.bin; DEFAULT encoding) in DIR, written atomically.\n"
      "The index is right-handed with z up, as Potree's viewers expect: a LAS or text file\n"
      "keeps its coordinates, another's axes are permuted into these (exactly) and recorded.\n"
      "Out of core: a file larger than memory is cut into chunks built one at a time.\n"
      "lookout render --scene DIR draws it at a level of detail; Potree's viewers open it.");
  cmd->add_option("FILE", args.file, "The point file")->required();
  cmd->add_option("--out", args.out, "The index directory (replaced if it holds an index)")
      ->required();
  cmd->add_option("--max-leaf-points", args.maxLeafPoints,
                  "A node of at most this many points is a leaf")
      ->capture_default_str()
      ->check(CLI::Range(uint32_t(1), uint32_t(10000000)));
  cmd->add_option("--chunk-points", args.maxChunkPoints,
                  "Points built in memory at once (default: 2^24, fewer on a small machine);\n"
                  "a larger file is cut into chunks through temp files in the index's temp\n"
                  "directory")
      ->check(CLI::Range(uint64_t(1), uint64_t(1) << 32));
  addAxesOptions(*cmd, args.axes);
  cmd->callback([&exitCode] {
    exitCode = runStoppable("wrote no index", [] { return indexCommand(args); });
  });
}

}  // namespace lookout::app

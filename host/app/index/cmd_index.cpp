// `lookout index FILE --out DIR`: an octree of a point file in Potree 2.0's format
// (index/potree_format.h), for viewers that draw what the camera sees and, later, for lookout's
// own level-of-detail rendering. The index keeps the file's coordinates and records its axes.
#include "app/cli/axes_options.h"
#include "app/cli/commands.h"
#include "app/cli/interrupt.h"
#include "app/cli/stopwatch.h"
#include "index/index_dir.h"
#include "index/octree_build.h"
#include "index/potree_write.h"

#include <unistd.h>
#include <algorithm>

#include <cstdio>
#include <filesystem>
#include <string>

namespace lookout::app {

namespace {

struct IndexArgs {
  std::string file, out;
  AxesArgs axes;
  uint32_t maxLeafPoints = 20000;
};

// A line per pass every 5 s in a log or a pipe; on a terminal, one line redrawn.
class PassProgress {
 public:
  void operator()(int pass, uint64_t done, uint64_t total) {
    throwIfStopped();
    if (msSince(last_) < (tty_ ? 200.0 : 5000.0)) return;
    last_ = Clock::now();
    const char* what = pass == 1 ? "counting" : "storing";
    if (total)
      std::printf("%sindex   %s %llu / %llu points (%.0f%%)%s", tty_ ? "\r" : "", what,
                  (unsigned long long)done, (unsigned long long)total,
                  100.0 * double(done) / double(total), tty_ ? "  " : "\n");
    else
      std::printf("%sindex   %s %llu points%s", tty_ ? "\r" : "", what, (unsigned long long)done,
                  tty_ ? "  " : "\n");
    std::fflush(stdout);
    shown_ = true;
  }
  void end() {
    if (tty_ && shown_) std::printf("\n");
  }

 private:
  bool tty_ = ::isatty(STDOUT_FILENO) == 1;
  bool shown_ = false;
  Clock::time_point last_ = Clock::now();
};

// 80% of MemAvailable (/proc/meminfo), or 0 (no limit) where it is not known.
uint64_t memoryBudget() {
  std::FILE* f = std::fopen("/proc/meminfo", "r");
  if (!f) return 0;
  char line[256];
  unsigned long long kib = 0;
  while (std::fgets(line, sizeof line, f))
    if (std::sscanf(line, "MemAvailable: %llu kB", &kib) == 1) break;
  std::fclose(f);
  return uint64_t(kib) * 1024 / 5 * 4;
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
  options.memoryBudgetBytes = memoryBudget();
  PassProgress progress;
  index::Octree tree = index::buildOctree(
      [&] { return scene::PointReader::open(args.file); }, options,
      [&](int pass, uint64_t done, uint64_t total) { progress(pass, done, total); });
  progress.end();
  tree.axes = axes;
  tree.name = std::filesystem::path(args.file).stem().string();
  index::assignByteRanges(tree);
  throwIfStopped();
  index::writePotree(tree, out.temp());
  out.commit();
  const index::Quantization& q = tree.quantization;
  std::printf("read    %s: %llu points\n", args.file.c_str(), (unsigned long long)tree.totalPoints);
  std::printf("axes    %s (recorded in the index; the index keeps the file's coordinates)\n",
              scene::describe(axes).c_str());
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
      "The index keeps the file's coordinates and attributes and records its axes. lookout\n"
      "does not render an index yet; Potree's viewers open it.");
  cmd->add_option("FILE", args.file, "The point file")->required();
  cmd->add_option("--out", args.out, "The index directory (replaced if it holds an index)")
      ->required();
  cmd->add_option("--max-leaf-points", args.maxLeafPoints,
                  "A node of at most this many points is a leaf")
      ->capture_default_str()
      ->check(CLI::Range(uint32_t(1), uint32_t(10000000)));
  addAxesOptions(*cmd, args.axes);
  cmd->callback([&exitCode] {
    const StopOnSignal stopOnSignal;
    try {
      exitCode = indexCommand(args);
    } catch (const StopRequested& stop) {
      std::fflush(stdout);
      std::fprintf(stderr, "lookout: stopped by %s; wrote no index\n", signalName(stop.signal));
      exitCode = 128 + stop.signal;
    }
  });
}

}  // namespace lookout::app

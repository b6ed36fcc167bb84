#include "app/render/index_scene.h"

#include "app/cli/usage_error.h"
#include "gpu/node_tests.h"
#include "io/atomic_file.h"
#include "scene/file_axes.h"
#include "scene/point_cloud.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>

namespace lookout::app {

namespace fs = std::filesystem;

namespace {

// The index's directory; a directory that holds no index is the --scene's mistake, said so.
std::string indexDir(const std::string& scene) {
  const fs::path p(scene);
  if (p.filename() == "metadata.json") return p.has_parent_path() ? p.parent_path().string() : ".";
  std::error_code ec;
  if (!fs::exists(p / "metadata.json", ec))
    throw std::runtime_error("--scene: '" + scene +
                             "' is a directory, not a scene or a file, nor a Potree index (it has "
                             "no metadata.json)");
  return scene;
}

const char* verdictName(const index::NodeVerdict v, const index::NodeTest& t) {
  switch (v) {
    case index::NodeVerdict::Drawn:
      return "drawn";
    case index::NodeVerdict::Culled:
      switch (t.verdict) {
        case cpu::Verdict::NonFinite:
          return "culled_non_finite";
        case cpu::Verdict::BeyondFar:
          return "culled_beyond_far";
        case cpu::Verdict::OutsideSides:
          return "culled_outside_sides";
        default:
          return "culled_behind";
      }
    case index::NodeVerdict::Coarser:
      return "coarser";
    case index::NodeVerdict::OverBudget:
      return "over_budget";
    case index::NodeVerdict::Unvisited:
      break;
  }
  return "unvisited";
}

// The first levels, whole, until they hold this many points: what the fit and the colour line
// see of an index before its first frame.
constexpr uint64_t kSamplePoints = 1u << 18;

}  // namespace

bool isIndexScene(const std::string& scene) {
  std::error_code ec;
  return fs::is_directory(scene, ec) || fs::path(scene).filename() == "metadata.json";
}

std::vector<index::NodeTest> cpuNodeTests(const std::vector<glm::vec4>& spheres,
                                          const std::vector<float>& spacings,
                                          const index::LodParams& p) {
  std::vector<index::NodeTest> tests(spheres.size());
  for (size_t i = 0; i < spheres.size(); ++i)
    tests[i] = index::testNode(spheres[i], spacings[i], p);
  return tests;
}

float lodPointSize(const IndexRenderArgs& args) {
  return args.lod ? std::max(args.pointSize, args.lodPixels) : args.pointSize;
}

IndexScene::IndexScene(const std::string& scene, const IndexRenderArgs& args)
    : dir_(indexDir(scene)),
      args_(args),
      index_(index::openPotree(dir_)),
      cache_(args.cacheMiB << 20, [this](size_t i) { return index::readNodePoints(index_, i); }) {
  const index::Octree& t = index_.tree;
  // As a point file's: an origin where the coordinates are large, chosen from the points' box
  // in the file's coordinates, then the whole mapped into the world.
  origin_ = scene::toWorld(t.axes, scene::chooseOrigin(scene::Bounds{t.tight.min, t.tight.max}));
  spheres_ = index::nodeSpheres(t, origin_);
  spacings_ = index::nodeSpacings(t);
}

IndexScene::~IndexScene() {
  if (ahead_.valid()) ahead_.wait();
}

scene::SceneSource IndexScene::source(const std::string& colorMode) {
  const index::Octree& t = index_.tree;
  if (!colorMode.empty() && colorMode != "file" && colorMode != "depth")
    throw UsageError("--color " + colorMode +
                     ": an index is drawn in its own colours (file) or the depth ramp (depth)");
  if (colorMode == "file" && !t.hasColors)
    throw UsageError("--color file: the index '" + dir_ + "' has no colours");
  colors_ = t.hasColors && colorMode != "depth";
  scene::SceneSource s;
  s.fromFile = true;
  s.axes = t.axes;
  s.axesFixed = true;
  s.scene.name = fs::path(dir_).filename().string();
  if (s.scene.name.empty()) s.scene.name = dir_;
  s.scene.origin = origin_;
  const scene::Bounds world = scene::toWorld(t.axes, scene::Bounds{t.tight.min, t.tight.max});
  s.scene.boundsMin = glm::vec3(world.min - origin_);
  s.scene.boundsMax = glm::vec3(world.max - origin_);
  uint64_t taken = 0;
  int level = 0;
  for (size_t i = 0; i < t.nodes.size(); ++i) {
    const index::OctreeNode& n = t.nodes[i];
    if (n.level > level && taken >= kSamplePoints) break;  // breadth first: whole levels
    level = n.level;
    for (const index::IndexPoint& p : index::readNodePoints(index_, i)) {
      const glm::dvec3 w = scene::toWorld(t.axes, index::decode(t.quantization, p)) - origin_;
      s.scene.points.emplace_back(glm::vec3(w), 1.0f);
      if (t.hasColors) s.scene.fileColors.push_back(p.color);
    }
    taken += n.count;
  }
  char format[160];
  std::snprintf(format, sizeof format,
                "Potree 2.0 index (%s) of %llu points in %zu nodes, depth %d; its top %d levels",
                index_.encoding.c_str(), (unsigned long long)t.totalPoints, t.nodes.size(), t.depth,
                level + 1);
  s.fileFormat = format;
  return s;
}

index::LodParams IndexScene::lodParams(const FrameInputs& in) const {
  index::LodParams p;
  p.cull = gpu::objectCullParams(in.objects);
  p.focalPixels = float(double(in.view.height) / (2.0 * std::tan(in.view.fovYRadians / 2.0)));
  p.lodPixels = args_.lodPixels;
  p.pointBudget = args_.pointBudget;
  return p;
}

index::NodeSelection IndexScene::select(const index::LodParams& p,
                                        const std::vector<index::NodeTest>& tests) const {
  if (args_.lod) return index::selectNodes(index_.tree, tests, p);
  index::NodeSelection all;  // --lod off: every node, every point
  all.verdicts.assign(index_.tree.nodes.size(), index::NodeVerdict::Drawn);
  for (uint32_t i = 0; i < index_.tree.nodes.size(); ++i) {
    all.drawn.push_back(i);
    all.points += index_.tree.nodes[i].count;
  }
  return all;
}

void IndexScene::prepare(const FrameInputs& in, gpu::Renderer& renderer, const gpu::Nodes& nodes,
                         gpu::Points& points) {
  scene::PointScene& into = *frame_;
  if (ahead_.valid()) ahead_.get();  // its error, if any, is this frame's
  const index::LodParams lod = lodParams(in);
  tests_ = gpu::gpuNodeTests(renderer, nodes, lod);
  selection_ = select(lod, tests_);
  // In the index's order (breadth first), not the order taken: the same nodes give the same
  // buffer whatever the camera ranked first.
  std::vector<uint32_t> drawn = selection_.drawn;
  std::sort(drawn.begin(), drawn.end());
  const index::Octree& t = index_.tree;
  into.points.clear();
  into.colors.clear();
  into.points.reserve(size_t(selection_.points));
  if (colors_) into.colors.reserve(size_t(selection_.points));
  for (const uint32_t node : drawn) {
    const index::NodePoints nodePoints = cache_.get(node);
    for (const index::IndexPoint& p : *nodePoints) {
      const glm::dvec3 w = scene::toWorld(t.axes, index::decode(t.quantization, p)) - origin_;
      into.points.emplace_back(glm::vec3(w), 1.0f);
      if (colors_) into.colors.push_back(p.color);
    }
  }
  points.set(into.points);
  points.setColors(into.colors);
}

void IndexScene::prefetch(const FrameInputs& next) {
  if (ahead_.valid()) ahead_.get();
  const index::LodParams p = lodParams(next);
  ahead_ = std::async(std::launch::async, [this, p] {
    for (const uint32_t node : select(p, cpuNodeTests(spheres_, spacings_, p)).drawn)
      cache_.get(node);
  });
}

io::Json IndexScene::statsJson() const {
  const index::NodeCacheStats& c = cache_.stats();
  return {{"dir", dir_},
          {"nodes", index_.tree.nodes.size()},
          {"points", index_.tree.totalPoints},
          {"lod", args_.lod},
          {"lod_pixels", args_.lodPixels},
          {"point_budget", args_.pointBudget},
          {"point_size", lodPointSize(args_)},
          {"drawn_nodes", selection_.drawn.size()},
          {"drawn_points", selection_.points},
          {"cache",
           {{"budget_bytes", args_.cacheMiB << 20},
            {"resident_bytes", c.residentBytes},
            {"hits", c.hits},
            {"loads", c.loads},
            {"evictions", c.evictions}}}};
}

void IndexScene::printLine() const {
  std::printf("index   %s: %zu nodes, depth %d, %llu points; drawn %zu nodes, %llu points (",
              dir_.c_str(), index_.tree.nodes.size(), index_.tree.depth,
              (unsigned long long)index_.tree.totalPoints, selection_.drawn.size(),
              (unsigned long long)selection_.points);
  if (args_.lod)
    std::printf("LOD %g px, point budget %llu, points drawn %g px)\n", double(args_.lodPixels),
                (unsigned long long)args_.pointBudget, double(lodPointSize(args_)));
  else
    std::printf("--lod off: every node)\n");
}

void IndexScene::writeTrace(const std::string& dir) const {
  std::ofstream f(fs::path(dir) / "nodes.csv");
  f << "node,verdict,level,points,pixels\n";
  for (size_t i = 0; i < index_.tree.nodes.size(); ++i) {
    const index::OctreeNode& n = index_.tree.nodes[i];
    const index::NodeTest& test = tests_[i];
    char pixels[32];
    std::snprintf(pixels, sizeof pixels, "%.9g", double(test.pixels));
    f << n.name << ',' << verdictName(selection_.verdicts[i], test) << ',' << n.level << ','
      << n.count << ',' << (std::isinf(test.pixels) ? "inf" : pixels) << '\n';
  }
  if (!f)
    throw std::runtime_error("--trace: cannot write " + (fs::path(dir) / "nodes.csv").string());
}

}  // namespace lookout::app

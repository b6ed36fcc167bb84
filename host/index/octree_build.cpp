#include "index/octree_build.h"

#include "index/chunk_files.h"
#include "index/chunk_plan.h"
#include "index/index_axes.h"
#include "index/node_build.h"
#include "index/quantize.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

namespace lookout::index {

namespace {

scene::Bounds emptyBounds() {
  return {glm::dvec3(std::numeric_limits<double>::infinity()),
          glm::dvec3(-std::numeric_limits<double>::infinity())};
}

struct Pass1 {
  uint64_t count = 0;
  scene::Bounds bounds = emptyBounds();
};

Pass1 countAndBound(scene::PointReader r, const BuildOptions& o, const AxisMap& axes,
                    const BuildProgress& progress) {
  Pass1 p;
  r.keepFilePositions(true);
  const uint64_t total = r.info().count.value_or(0);
  for (scene::PointChunk c; r.next(c, o.chunkPoints);) {
    for (const glm::dvec3& f : c.filePositions) {
      if (!std::isfinite(f.x) || !std::isfinite(f.y) || !std::isfinite(f.z))
        throw std::runtime_error("point " + std::to_string(p.count) +
                                 " is not finite; an index holds only finite positions");
      const glm::dvec3 v = toIndex(axes, f);
      p.bounds.min = glm::min(p.bounds.min, v);
      p.bounds.max = glm::max(p.bounds.max, v);
      ++p.count;
    }
    if (progress) progress(BuildPhase::Counting, p.count, total);
  }
  return p;
}

// Reads the file once more, each point quantized with its attributes, into `take`; the tree's
// attribute flags, ranges and tight bounds follow the points.
template <class Take>
void readPoints(scene::PointReader r, const BuildOptions& o, const AxisMap& axes, Octree& t,
                BuildPhase phase, const BuildProgress& progress, Take&& take) {
  r.keepFilePositions(true);
  const scene::PointFileInfo& info = r.info();
  t.hasColors = info.hasColors;
  t.hasIntensity = info.hasIntensity;
  t.hasClassification = info.hasClassification;
  scene::Bounds tight = emptyBounds();
  uint64_t seen = 0;
  for (scene::PointChunk c; r.next(c, o.chunkPoints);) {
    // Text learns its columns from its first chunk.
    t.hasColors = !c.colors.empty();
    t.hasIntensity = !c.intensity.empty();
    t.hasClassification = !c.classification.empty();
    if (seen + c.size() > t.totalPoints)
      throw std::runtime_error("the file gave more points on a later reading than its first");
    for (size_t i = 0; i < c.size(); ++i) {
      IndexPoint p;
      const glm::dvec3 v = toIndex(axes, c.filePositions[i]);
      p.x = quantize(t.quantization, 0, v.x);
      p.y = quantize(t.quantization, 1, v.y);
      p.z = quantize(t.quantization, 2, v.z);
      p.color = c.colors.empty() ? 0xffffffffu : c.colors[i];
      if (!c.intensity.empty()) {
        const float f = c.intensity[i];
        p.intensity = uint16_t(f >= 65535.0f ? 65535 : f > 0.0f ? std::lround(f) : 0);
      }
      if (!c.classification.empty()) p.classification = c.classification[i];
      widen(t.ranges, p);
      const glm::dvec3 d = decode(t.quantization, p);
      tight.min = glm::min(tight.min, d);
      tight.max = glm::max(tight.max, d);
      take(p);
    }
    seen += c.size();
    if (progress) progress(phase, seen, t.totalPoints);
  }
  if (seen != t.totalPoints)
    throw std::runtime_error("the file gave fewer points on a later reading than its first");
  t.tight = Box{tight.min, tight.max};
}

CellCounts countCells(scene::PointReader r, const BuildOptions& o, const AxisMap& axes,
                      const Octree& t, const BuildProgress& progress) {
  CellCounts cells(t.cube);
  r.keepFilePositions(true);
  uint64_t seen = 0;
  for (scene::PointChunk c; r.next(c, o.chunkPoints);) {
    for (const glm::dvec3& f : c.filePositions) {
      // The cell of the stored point, as the later passes see it.
      const glm::dvec3 v = toIndex(axes, f);
      IndexPoint p;
      p.x = quantize(t.quantization, 0, v.x);
      p.y = quantize(t.quantization, 1, v.y);
      p.z = quantize(t.quantization, 2, v.z);
      cells.add(decode(t.quantization, p));
    }
    seen += c.size();
    if (progress) progress(BuildPhase::Cells, seen, t.totalPoints);
  }
  return cells;
}

// Builds the subtree of `root` over `points` and hands each node to the sink; appends the nodes.
void buildChunk(Octree& t, std::vector<IndexPoint>& points, const OctreeNode& root,
                const BuildOptions& o, const NodeSink& sink, uint64_t& done,
                const BuildProgress& progress) {
  const uint64_t before = done;
  std::vector<OctreeNode> nodes =
      buildSubtree(points, t.quantization, root, o.maxLeafPoints, o.maxDepth, [&](uint64_t n) {
        if (progress) progress(BuildPhase::Nodes, before + n, t.totalPoints);
      });
  for (OctreeNode& n : nodes) {
    sink(t, n, std::span<const IndexPoint>(points.data() + n.first, n.count));
    t.nodes.push_back(std::move(n));
  }
  done = before + points.size();
}

void buildInChunks(const std::function<scene::PointReader()>& open, const BuildOptions& o,
                   const AxisMap& axes, Octree& t, const NodeSink& sink,
                   const BuildProgress& progress) {
  if (o.scratchDir.empty())
    throw std::logic_error("index: more points than one chunk and no scratch directory");
  const ChunkPlan plan = planChunks(countCells(open(), o, axes, t, progress), o.maxChunkPoints);
  UpperSampler upper(plan, t.quantization);
  ChunkFiles files(o.scratchDir, plan.chunks.size(), o.bufferBytes);
  std::vector<uint64_t> inChunk(plan.chunks.size(), 0);
  readPoints(open(), o, axes, t, BuildPhase::Storing, progress, [&](const IndexPoint& p) {
    const int32_t c = upper.route(p);
    if (c < 0) return;
    files.add(size_t(c), p);
    ++inChunk[size_t(c)];
  });
  files.flushAll();
  // A child slot holds points once stored: the upper nodes' samples may have taken all of a
  // chunk's (a small chunk under a sparse parent), and such a node is left out.
  std::vector<int8_t> liveUpper(plan.upper.size(), -1);
  const std::function<bool(int32_t)> live = [&](int32_t slot) -> bool {
    if (slot == -1) return false;
    if (slot <= -2) return inChunk[size_t(-slot - 2)] > 0;
    int8_t& known = liveUpper[size_t(slot)];
    if (known < 0) {
      bool any = !upper.points(size_t(slot)).empty();
      for (int32_t child : plan.upper[size_t(slot)].child) any = live(child) || any;
      known = any;
    }
    return known;
  };
  uint64_t done = 0;
  for (size_t u = 0; u < plan.upper.size(); ++u) {
    if (!live(int32_t(u))) continue;
    OctreeNode n = plan.upper[u].node;
    std::vector<IndexPoint>& points = upper.points(u);
    n.count = points.size();
    for (int c = 0; c < 8; ++c)
      if (live(plan.upper[u].child[size_t(c)])) n.childMask |= uint8_t(1u << c);
    n.type = n.childMask ? NodeType::Normal : NodeType::Leaf;
    sink(t, n, points);
    done += points.size();
    std::vector<IndexPoint>().swap(points);
    t.nodes.push_back(std::move(n));
  }
  for (size_t c = 0; c < plan.chunks.size(); ++c) {
    if (inChunk[c] == 0) continue;
    std::vector<IndexPoint> points = files.take(c, inChunk[c]);
    buildChunk(t, points, plan.chunks[c], o, sink, done, progress);
  }
}

}  // namespace

void widen(AttributeRanges& r, const IndexPoint& p) {
  r.intensityMin = std::min(r.intensityMin, p.intensity);
  r.intensityMax = std::max(r.intensityMax, p.intensity);
  r.classMin = std::min(r.classMin, p.classification);
  r.classMax = std::max(r.classMax, p.classification);
  const glm::uvec3 c(p.color & 0xff, p.color >> 8 & 0xff, p.color >> 16 & 0xff);
  r.rgbMin = glm::min(r.rgbMin, c);
  r.rgbMax = glm::max(r.rgbMax, c);
}

void sortBreadthFirst(std::vector<OctreeNode>& nodes) {
  std::sort(nodes.begin(), nodes.end(), [](const OctreeNode& a, const OctreeNode& b) {
    return a.name.size() != b.name.size() ? a.name.size() < b.name.size() : a.name < b.name;
  });
}

Octree buildOctree(const std::function<scene::PointReader()>& open, const BuildOptions& options,
                   const NodeSink& sink, const BuildProgress& progress) {
  Octree t;
  t.axes = indexAxes();
  t.sourceAxes = options.sourceAxes;
  const AxisMap axes = axisMap(options.sourceAxes);
  scene::PointReader first = open();
  std::optional<glm::dvec3> lasScale = first.info().lasScale;
  std::optional<glm::dvec3> lasOffset = first.info().lasOffset;
  if (lasScale && lasOffset) {
    // The LAS's own integers, permuted as the axes are: still exact.
    const glm::dvec3 s = *lasScale, f = *lasOffset;
    for (int i = 0; i < 3; ++i) {
      (*lasScale)[i] = s[axes.from[size_t(i)]];
      (*lasOffset)[i] = axes.sign[size_t(i)] * f[axes.from[size_t(i)]];
    }
  }
  const Pass1 p1 = countAndBound(std::move(first), options, axes, progress);
  if (p1.count == 0) throw std::runtime_error("the file has no points to index");
  t.totalPoints = p1.count;
  t.quantization = chooseQuantization(p1.bounds, lasScale, lasOffset);
  t.cube = rootCube(p1.bounds, t.quantization);
  t.spacing = (t.cube.max.x - t.cube.min.x) / double(kGrid);
  if (p1.count <= options.maxChunkPoints) {
    std::vector<IndexPoint> points;
    points.reserve(p1.count);
    readPoints(open(), options, axes, t, BuildPhase::Storing, progress,
               [&](const IndexPoint& p) { points.push_back(p); });
    OctreeNode root;
    root.name = "r";
    root.box = t.cube;
    uint64_t done = 0;
    buildChunk(t, points, root, options, sink, done, progress);
  } else {
    buildInChunks(open, options, axes, t, sink, progress);
  }
  sortBreadthFirst(t.nodes);
  for (const OctreeNode& n : t.nodes) t.depth = std::max(t.depth, n.level);
  return t;
}

Octree buildOctree(const std::function<scene::PointReader()>& open, const BuildOptions& options,
                   const BuildProgress& progress) {
  std::vector<IndexPoint> kept;
  Octree t = buildOctree(
      open, options,
      [&](const Octree&, OctreeNode& n, std::span<const IndexPoint> points) {
        n.first = kept.size();
        kept.insert(kept.end(), points.begin(), points.end());
      },
      progress);
  t.points = std::move(kept);
  return t;
}

size_t bytesPerPoint(const Octree& t) {
  return 12 + (t.hasIntensity ? 2 : 0) + (t.hasClassification ? 1 : 0) + (t.hasColors ? 6 : 0);
}

}  // namespace lookout::index

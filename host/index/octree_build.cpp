#include "index/octree_build.h"

#include "index/quantize.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <stdexcept>
#include <utility>

namespace lookout::index {

namespace {

constexpr uint32_t kGrid = 128;

struct Pass1 {
  uint64_t count = 0;
  scene::Bounds bounds{glm::dvec3(std::numeric_limits<double>::infinity()),
                       glm::dvec3(-std::numeric_limits<double>::infinity())};
};

Pass1 countAndBound(scene::PointReader r, const BuildOptions& o, const BuildProgress& progress) {
  Pass1 p;
  r.keepFilePositions(true);
  const uint64_t total = r.info().count.value_or(0);
  for (scene::PointChunk c; r.next(c, o.chunkPoints);) {
    for (const glm::dvec3& v : c.filePositions) {
      if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z))
        throw std::runtime_error("point " + std::to_string(p.count) +
                                 " is not finite; an index holds only finite positions");
      p.bounds.min = glm::min(p.bounds.min, v);
      p.bounds.max = glm::max(p.bounds.max, v);
      ++p.count;
    }
    if (progress) progress(1, p.count, total);
  }
  return p;
}

void storePoints(scene::PointReader r, const BuildOptions& o, Octree& t,
                 const BuildProgress& progress) {
  r.keepFilePositions(true);
  const scene::PointFileInfo& info = r.info();
  t.hasColors = info.hasColors;
  t.hasIntensity = info.hasIntensity;
  t.hasClassification = info.hasClassification;
  t.points.reserve(t.totalPoints);
  for (scene::PointChunk c; r.next(c, o.chunkPoints);) {
    // Text learns its columns from its first chunk.
    t.hasColors = !c.colors.empty();
    t.hasIntensity = !c.intensity.empty();
    t.hasClassification = !c.classification.empty();
    for (size_t i = 0; i < c.size(); ++i) {
      if (t.points.size() == t.totalPoints)
        throw std::runtime_error("the file gave more points on its second reading than its first");
      IndexPoint p;
      const glm::dvec3& v = c.filePositions[i];
      p.x = quantize(t.quantization, 0, v.x);
      p.y = quantize(t.quantization, 1, v.y);
      p.z = quantize(t.quantization, 2, v.z);
      p.color = c.colors.empty() ? 0xffffffffu : c.colors[i];
      if (!c.intensity.empty()) {
        const float f = c.intensity[i];
        p.intensity = uint16_t(f >= 65535.0f ? 65535 : f > 0.0f ? std::lround(f) : 0);
      }
      if (!c.classification.empty()) p.classification = c.classification[i];
      t.points.push_back(p);
    }
    if (progress) progress(2, t.points.size(), t.totalPoints);
  }
  if (t.points.size() != t.totalPoints)
    throw std::runtime_error("the file gave fewer points on its second reading than its first");
}

int childIndex(const Box& box, const glm::dvec3& p) {
  const Box upper = childBox(box, 7);  // its min is the box's middle
  return (p.x >= upper.min.x) << 2 | (p.y >= upper.min.y) << 1 | (p.z >= upper.min.z);
}

// Moves the points of [first, last) that take a cell of `box` to the front; returns how many.
uint64_t sampleToFront(Octree& t, const Box& box, uint64_t first, uint64_t last,
                       std::vector<uint64_t>& taken, std::vector<uint32_t>& touched) {
  uint64_t kept = first;
  for (uint64_t i = first; i < last; ++i) {
    const uint32_t cell = gridCell(box, decode(t.quantization, t.points[i]));
    uint64_t& word = taken[cell >> 6];
    const uint64_t bit = uint64_t(1) << (cell & 63);
    if (word & bit) continue;
    word |= bit;
    touched.push_back(cell);
    std::swap(t.points[kept++], t.points[i]);
  }
  for (uint32_t cell : touched) taken[cell >> 6] = 0;
  touched.clear();
  return kept - first;
}

// Sorts [first, last) by child index in place (an American flag sort); counts[8] out.
void partitionByChild(Octree& t, const Box& box, uint64_t first, uint64_t last,
                      uint64_t counts[8]) {
  for (int c = 0; c < 8; ++c) counts[c] = 0;
  for (uint64_t i = first; i < last; ++i)
    ++counts[childIndex(box, decode(t.quantization, t.points[i]))];
  uint64_t next[8], end[8];
  uint64_t at = first;
  for (int c = 0; c < 8; ++c) {
    next[c] = at;
    at += counts[c];
    end[c] = at;
  }
  for (int c = 0; c < 8; ++c) {
    while (next[c] < end[c]) {
      const int d = childIndex(box, decode(t.quantization, t.points[next[c]]));
      if (d == c)
        ++next[c];
      else
        std::swap(t.points[next[c]], t.points[next[d]++]);
    }
  }
}

struct Pending {
  size_t node;
  uint64_t first, last;
};

void buildNodes(Octree& t, const BuildOptions& o) {
  std::vector<uint64_t> taken(kGrid * kGrid * kGrid / 64, 0);
  std::vector<uint32_t> touched;
  OctreeNode root;
  root.name = "r";
  root.box = t.cube;
  t.nodes.push_back(root);
  std::deque<Pending> queue{{0, 0, uint64_t(t.points.size())}};
  while (!queue.empty()) {
    const Pending p = queue.front();
    queue.pop_front();
    const uint64_t n = p.last - p.first;
    t.nodes[p.node].first = p.first;
    t.depth = std::max(t.depth, t.nodes[p.node].level);
    if (n <= o.maxLeafPoints || t.nodes[p.node].level >= o.maxDepth) {
      t.nodes[p.node].count = n;
      t.nodes[p.node].type = NodeType::Leaf;
      continue;
    }
    const Box box = t.nodes[p.node].box;
    const uint64_t kept = sampleToFront(t, box, p.first, p.last, taken, touched);
    t.nodes[p.node].count = kept;
    uint64_t counts[8];
    partitionByChild(t, box, p.first + kept, p.last, counts);
    uint64_t at = p.first + kept;
    uint8_t mask = 0;
    for (int c = 0; c < 8; ++c) {
      if (counts[c] == 0) continue;
      mask |= uint8_t(1u << c);
      OctreeNode child;
      child.name = t.nodes[p.node].name + char('0' + c);
      child.level = t.nodes[p.node].level + 1;
      child.box = childBox(box, c);
      t.nodes.push_back(child);
      queue.push_back({t.nodes.size() - 1, at, at + counts[c]});
      at += counts[c];
    }
    t.nodes[p.node].childMask = mask;
    t.nodes[p.node].type = mask ? NodeType::Normal : NodeType::Leaf;
  }
}

}  // namespace

uint32_t gridCell(const Box& box, const glm::dvec3& p) {
  uint32_t cell = 0;
  for (int a = 0; a < 3; ++a) {
    const double f = (p[a] - box.min[a]) / (box.max[a] - box.min[a]) * double(kGrid);
    const uint32_t i = f <= 0.0 ? 0 : f >= double(kGrid - 1) ? kGrid - 1 : uint32_t(f);
    cell = cell * kGrid + i;
  }
  return cell;
}

Octree buildOctree(const std::function<scene::PointReader()>& open, const BuildOptions& options,
                   const BuildProgress& progress) {
  Octree t;
  scene::PointReader first = open();
  const std::optional<glm::dvec3> lasScale = first.info().lasScale;
  const std::optional<glm::dvec3> lasOffset = first.info().lasOffset;
  const Pass1 p1 = countAndBound(std::move(first), options, progress);
  if (p1.count == 0) throw std::runtime_error("the file has no points to index");
  t.totalPoints = p1.count;
  const uint64_t need = p1.count * sizeof(IndexPoint);
  if (options.memoryBudgetBytes && need > options.memoryBudgetBytes)
    throw std::runtime_error(std::to_string(p1.count) + " points need " +
                             std::to_string(need >> 20) +
                             " MiB to index in memory, more than the " +
                             std::to_string(options.memoryBudgetBytes >> 20) +
                             " MiB available (lookout cannot index out of core yet)");
  t.quantization = chooseQuantization(p1.bounds, lasScale, lasOffset);
  t.cube = rootCube(p1.bounds, t.quantization);
  t.spacing = (t.cube.max.x - t.cube.min.x) / double(kGrid);
  storePoints(open(), options, t, progress);
  t.tight = Box{glm::dvec3(std::numeric_limits<double>::infinity()),
                glm::dvec3(-std::numeric_limits<double>::infinity())};
  for (const IndexPoint& p : t.points) {
    const glm::dvec3 v = decode(t.quantization, p);
    t.tight.min = glm::min(t.tight.min, v);
    t.tight.max = glm::max(t.tight.max, v);
  }
  buildNodes(t, options);
  return t;
}

size_t bytesPerPoint(const Octree& t) {
  return 12 + (t.hasIntensity ? 2 : 0) + (t.hasClassification ? 1 : 0) + (t.hasColors ? 6 : 0);
}

}  // namespace lookout::index

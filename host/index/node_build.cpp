#include "index/node_build.h"

#include <algorithm>
#include <deque>
#include <utility>

namespace lookout::index {

namespace {

// Moves the points of [first, last) that take a cell of `box` to the front; returns how many.
uint64_t sampleToFront(std::vector<IndexPoint>& points, const Quantization& q, const Box& box,
                       uint64_t first, uint64_t last, std::vector<uint64_t>& taken,
                       std::vector<uint32_t>& touched) {
  uint64_t kept = first;
  for (uint64_t i = first; i < last; ++i) {
    const uint32_t cell = gridCell(box, decode(q, points[i]));
    uint64_t& word = taken[cell >> 6];
    const uint64_t bit = uint64_t(1) << (cell & 63);
    if (word & bit) continue;
    word |= bit;
    touched.push_back(cell);
    std::swap(points[kept++], points[i]);
  }
  for (uint32_t cell : touched) taken[cell >> 6] = 0;
  touched.clear();
  return kept - first;
}

// Sorts [first, last) by child index in place (an American flag sort); counts[8] out.
void partitionByChild(std::vector<IndexPoint>& points, const Quantization& q, const Box& box,
                      uint64_t first, uint64_t last, uint64_t counts[8]) {
  for (int c = 0; c < 8; ++c) counts[c] = 0;
  for (uint64_t i = first; i < last; ++i) ++counts[childIndex(box, decode(q, points[i]))];
  uint64_t next[8], end[8];
  uint64_t at = first;
  for (int c = 0; c < 8; ++c) {
    next[c] = at;
    at += counts[c];
    end[c] = at;
  }
  for (int c = 0; c < 8; ++c) {
    while (next[c] < end[c]) {
      const int d = childIndex(box, decode(q, points[next[c]]));
      if (d == c)
        ++next[c];
      else
        std::swap(points[next[c]], points[next[d]++]);
    }
  }
}

struct Pending {
  size_t node;
  uint64_t first, last;
};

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

int childIndex(const Box& box, const glm::dvec3& p) {
  const Box upper = childBox(box, 7);  // its min is the box's middle
  return (p.x >= upper.min.x) << 2 | (p.y >= upper.min.y) << 1 | (p.z >= upper.min.z);
}

std::vector<OctreeNode> buildSubtree(std::vector<IndexPoint>& points, const Quantization& q,
                                     const OctreeNode& root, uint32_t maxLeafPoints, int maxDepth,
                                     const std::function<void(uint64_t)>& settled) {
  std::vector<uint64_t> taken(kGrid * kGrid * kGrid / 64, 0);
  std::vector<uint32_t> touched;
  std::vector<OctreeNode> nodes{root};
  std::deque<Pending> queue{{0, 0, uint64_t(points.size())}};
  uint64_t done = 0;
  while (!queue.empty()) {
    const Pending p = queue.front();
    queue.pop_front();
    const uint64_t n = p.last - p.first;
    OctreeNode& node = nodes[p.node];
    node.first = p.first;
    if (n <= maxLeafPoints || node.level >= maxDepth) {
      node.count = n;
      node.type = NodeType::Leaf;
      node.childMask = 0;
      done += n;
      if (settled) settled(done);
      continue;
    }
    const Box box = node.box;
    const uint64_t kept = sampleToFront(points, q, box, p.first, p.last, taken, touched);
    node.count = kept;
    done += kept;
    uint64_t counts[8];
    partitionByChild(points, q, box, p.first + kept, p.last, counts);
    uint64_t at = p.first + kept;
    uint8_t mask = 0;
    for (int c = 0; c < 8; ++c) {
      if (counts[c] == 0) continue;
      mask |= uint8_t(1u << c);
      OctreeNode child;
      child.name = nodes[p.node].name + char('0' + c);
      child.level = nodes[p.node].level + 1;
      child.box = childBox(box, c);
      nodes.push_back(child);  // `node` is not used past here
      queue.push_back({nodes.size() - 1, at, at + counts[c]});
      at += counts[c];
    }
    nodes[p.node].childMask = mask;
    nodes[p.node].type = mask ? NodeType::Normal : NodeType::Leaf;
    if (settled) settled(done);
  }
  return nodes;
}

}  // namespace lookout::index

#include "index/chunk_plan.h"

#include "index/node_build.h"

#include <algorithm>
#include <stdexcept>

namespace lookout::index {

namespace {

constexpr uint32_t kCells = 1u << kChunkGridLevel;

// The boundaries of [lo, hi) halved `levels` times, each middle computed as childBox computes it
// from its parent's ends, so a point's cell here is the cell the octree's descent gives it.
void split(double lo, double hi, int levels, std::vector<double>& out) {
  if (levels == 0) return;
  const double mid = lo + (hi - lo) * 0.5;
  split(lo, mid, levels - 1, out);
  out.push_back(mid);
  split(mid, hi, levels - 1, out);
}

uint64_t countAt(const std::vector<std::vector<uint64_t>>& pyramid, int level, uint32_t x,
                 uint32_t y, uint32_t z) {
  const uint32_t side = 1u << level;
  return pyramid[level][(size_t(x) * side + y) * side + z];
}

struct Planner {
  const std::vector<std::vector<uint64_t>>& pyramid;
  uint64_t maxChunkPoints;
  ChunkPlan plan;

  // Returns the child slot value for the node at (level, x, y, z).
  int32_t visit(const OctreeNode& node, uint32_t x, uint32_t y, uint32_t z) {
    const uint64_t n = countAt(pyramid, node.level, x, y, z);
    if (n == 0) return -1;
    if (n <= maxChunkPoints || node.level == kChunkGridLevel) {
      plan.chunks.push_back(node);
      plan.chunkCounts.push_back(n);
      return -int32_t(plan.chunks.size()) - 1;
    }
    const int32_t self = int32_t(plan.upper.size());
    plan.upper.push_back({node, {}});
    for (int c = 0; c < 8; ++c) {
      OctreeNode child;
      child.name = node.name + char('0' + c);
      child.level = node.level + 1;
      child.box = childBox(node.box, c);
      const int32_t slot =
          visit(child, 2 * x + (c >> 2 & 1), 2 * y + (c >> 1 & 1), 2 * z + (c & 1));
      plan.upper[self].child[c] = slot;
    }
    return self;
  }
};

}  // namespace

CellCounts::CellCounts(const Box& cube) : cube_(cube), counts_(size_t(kCells) * kCells * kCells) {
  for (int a = 0; a < 3; ++a) split(cube.min[a], cube.max[a], kChunkGridLevel, splits_[a]);
}

uint32_t CellCounts::cellOf(const glm::dvec3& p) const {
  uint32_t cell = 0;
  for (int a = 0; a < 3; ++a) {
    const std::vector<double>& s = splits_[a];
    // The descent goes to the upper half when p >= the middle: the cell is the count of
    // boundaries <= p. Guessed by arithmetic, then moved to agree with the boundaries (a binary
    // search mispredicts its every branch).
    const double f = (p[a] - cube_.min[a]) / (cube_.max[a] - cube_.min[a]) * double(kCells);
    uint32_t i = f <= 0.0 ? 0 : f >= double(kCells - 1) ? kCells - 1 : uint32_t(f);
    while (i < kCells - 1 && p[a] >= s[i]) ++i;
    while (i > 0 && p[a] < s[i - 1]) --i;
    cell = cell * kCells + i;
  }
  return cell;
}

ChunkPlan planChunks(const CellCounts& counts, uint64_t maxChunkPoints) {
  std::vector<std::vector<uint64_t>> pyramid(kChunkGridLevel + 1);
  pyramid[kChunkGridLevel] = counts.counts();
  for (int level = kChunkGridLevel - 1; level >= 0; --level) {
    const uint32_t side = 1u << level;
    pyramid[level].assign(size_t(side) * side * side, 0);
    const std::vector<uint64_t>& below = pyramid[level + 1];
    for (uint32_t x = 0; x < 2 * side; ++x)
      for (uint32_t y = 0; y < 2 * side; ++y)
        for (uint32_t z = 0; z < 2 * side; ++z)
          pyramid[level][(size_t(x / 2) * side + y / 2) * side + z / 2] +=
              below[(size_t(x) * 2 * side + y) * 2 * side + z];
  }
  Planner planner{pyramid, std::max<uint64_t>(maxChunkPoints, 1), {}};
  OctreeNode root;
  root.name = "r";
  root.box = counts.cube();
  planner.visit(root, 0, 0, 0);
  return std::move(planner.plan);
}

UpperSampler::UpperSampler(const ChunkPlan& plan, const Quantization& q)
    : plan_(plan),
      q_(q),
      taken_(plan.upper.size(), std::vector<uint64_t>(kGrid * kGrid * kGrid / 64, 0)),
      points_(plan.upper.size()) {}

int32_t UpperSampler::route(const IndexPoint& p) {
  if (plan_.upper.empty()) return 0;
  const glm::dvec3 v = decode(q_, p);
  int32_t at = 0;
  for (;;) {
    const ChunkPlan::Upper& u = plan_.upper[size_t(at)];
    const uint32_t cell = gridCell(u.node.box, v);
    uint64_t& word = taken_[size_t(at)][cell >> 6];
    const uint64_t bit = uint64_t(1) << (cell & 63);
    if (!(word & bit)) {
      word |= bit;
      points_[size_t(at)].push_back(p);
      return -1;
    }
    const int32_t next = u.child[size_t(childIndex(u.node.box, v))];
    if (next <= -2) return -next - 2;
    // The counts put every point under a child that exists; -1 would be a bug in the plan.
    if (next == -1) throw std::logic_error("index: a point reached no node under " + u.node.name);
    at = next;
  }
}

}  // namespace lookout::index

// How an index too large for memory is cut (PotreeConverter's way, written anew): a pass over the
// file counts the points in each of the root cube's 128³ cells (the octree's level 7, the cells
// split exactly as childBox splits a box); the octree's nodes are then read off these counts top
// down, a node of at most maxChunkPoints points (or a level-7 cell) becoming a chunk, built later
// in memory on its own, and a larger one an upper node. In the pass that stores the points, each
// point walks down the upper nodes, staying in the first whose grid cell is free (the grid rule
// of index/node_build.h), else reaching its chunk.
#pragma once

#include "index/octree.h"

#include <array>
#include <cstdint>
#include <vector>

namespace lookout::index {

inline constexpr int kChunkGridLevel = 7;

class CellCounts {
 public:
  explicit CellCounts(const Box& cube);
  void add(const glm::dvec3& p) { ++counts_[cellOf(p)]; }
  // The level-7 cell of `p` (x bits high, then y, then z), as the octree's descent finds it.
  uint32_t cellOf(const glm::dvec3& p) const;
  const std::vector<uint64_t>& counts() const { return counts_; }
  const Box& cube() const { return cube_; }

 private:
  Box cube_;
  std::array<std::vector<double>, 3> splits_;  // each axis's 127 inner cell boundaries
  std::vector<uint64_t> counts_;
};

struct ChunkPlan {
  struct Upper {
    OctreeNode node;
    // >= 0 an upper node, -1 no child, <= -2 chunk -(c + 2).
    std::array<int32_t, 8> child{-1, -1, -1, -1, -1, -1, -1, -1};
  };
  std::vector<Upper> upper;        // upper[0] the root, if the root is not a chunk
  std::vector<OctreeNode> chunks;  // each chunk's root: name, level, box
  std::vector<uint64_t> chunkCounts;
};

ChunkPlan planChunks(const CellCounts& counts, uint64_t maxChunkPoints);

// The upper nodes' samples while the points are stored: 128³ bits an upper node.
class UpperSampler {
 public:
  UpperSampler(const ChunkPlan& plan, const Quantization& q);
  // Keeps `p` in an upper node and returns -1, or returns the chunk it goes to.
  int32_t route(const IndexPoint& p);
  std::vector<IndexPoint>& points(size_t upper) { return points_[upper]; }

 private:
  const ChunkPlan& plan_;
  const Quantization& q_;
  std::vector<std::vector<uint64_t>> taken_;
  std::vector<std::vector<IndexPoint>> points_;
};

}  // namespace lookout::index

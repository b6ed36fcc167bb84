// Builds an octree from a point file in memory: a first pass over the file for the count and the
// bounds (which choose the quantization and the cube), a second that stores every point, then
// the nodes breadth first. Each inner node keeps a subsample by Potree's grid rule: of the
// points reaching it, the first in each of the 128³ cells of its box (a cell's side is the
// node's spacing); the others go down to the child whose box holds them. A node of at most
// maxLeafPoints points, or at maxDepth, is a leaf and keeps all of them. Every point of the file
// ends in exactly one node.
//
// Memory: the points (20 bytes each) and one chunk of the reader; nodes are sorted in place.
#pragma once

#include "index/octree.h"
#include "scene/point_reader.h"

#include <functional>

namespace lookout::index {

struct BuildOptions {
  uint32_t maxLeafPoints = 20000;
  int maxDepth = 20;
  size_t chunkPoints = size_t(1) << 20;
  // The points are held in memory (sizeof(IndexPoint) each): more than this is refused after the
  // first pass, before any is stored (0: no limit).
  uint64_t memoryBudgetBytes = 0;
};

// Reports the points read so far in a pass (1 or 2) and the file's count.
using BuildProgress = std::function<void(int pass, uint64_t done, uint64_t total)>;

// `open` gives a fresh reader on the source for each pass. Throws std::runtime_error for a file
// with no points or with a non-finite position (an index holds only finite ones), and whatever
// the reader throws (scene::PointFileError) for a bad file.
Octree buildOctree(const std::function<scene::PointReader()>& open, const BuildOptions& options,
                   const BuildProgress& progress = {});

// The grid cell of `p` in `box`, 0 to 128³ - 1.
uint32_t gridCell(const Box& box, const glm::dvec3& p);

}  // namespace lookout::index

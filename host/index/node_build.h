// The nodes of one subtree built in memory (Potree's grid rule): of the points reaching a node,
// the first in each of the 128³ cells of its box (a cell's side is the node's spacing) stays in
// it; the others go down to the child whose box holds them. A node of at most maxLeafPoints
// points, or at maxDepth, is a leaf and keeps all of them. Every point ends in exactly one node.
// The points are sorted in place, so the subtree needs no memory beyond them.
#pragma once

#include "index/octree.h"

#include <functional>
#include <vector>

namespace lookout::index {

inline constexpr uint32_t kGrid = 128;  // cells per axis of a node's sampling grid

// The grid cell of `p` in `box`, 0 to 128³ - 1.
uint32_t gridCell(const Box& box, const glm::dvec3& p);

// The child of `box` (0-7, childBox's numbering) whose half holds `p`.
int childIndex(const Box& box, const glm::dvec3& p);

// The subtree under `root` (its name, level and box set) of all `points`, breadth first, root
// first; each node's points are points[first, first + count) after the call. `settled` is told
// how many points have found their node so far.
std::vector<OctreeNode> buildSubtree(std::vector<IndexPoint>& points, const Quantization& q,
                                     const OctreeNode& root, uint32_t maxLeafPoints, int maxDepth,
                                     const std::function<void(uint64_t settled)>& settled = {});

}  // namespace lookout::index

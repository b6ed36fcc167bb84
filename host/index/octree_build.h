// Builds an octree from a point file in bounded memory, in passes over the file:
//   1. count and bound the points (which choose the quantization and the root cube);
//   2. if they are more than maxChunkPoints: count them in the root cube's 128³ cells and cut
//      the tree into chunks and upper nodes (index/chunk_plan.h);
//   3. store every point: into memory if it is one chunk, else into the upper nodes' samples
//      and the chunks' files (index/chunk_files.h);
//   4. build each chunk's subtree in memory (index/node_build.h) and hand its nodes' points to
//      the sink (which writes octree.bin), one chunk at a time.
// Every inner node keeps Potree's grid sample (the first point reaching it in each of its 128³
// cells), every point ends in exactly one node, and the nodes come out breadth first.
//
// Memory: one chunk (maxChunkPoints x 20 bytes, except a level-7 cell holding more, which is
// built whole), the upper nodes' samples (256 KiB of occupancy and 20 bytes a sampled point
// each), the cell counts (19 MiB), the chunk buffers (bufferBytes) and the node list.
#pragma once

#include "index/octree.h"
#include "scene/file_axes.h"
#include "scene/point_reader.h"

#include <functional>
#include <span>

namespace lookout::index {

struct BuildOptions {
  uint32_t maxLeafPoints = 20000;
  int maxDepth = 20;
  size_t chunkPoints = size_t(1) << 20;  // a reader's chunk
  uint64_t maxChunkPoints = uint64_t(1) << 24;
  size_t bufferBytes = size_t(64) << 20;           // the chunk files' buffers, together
  std::string scratchDir;                          // for the chunk files; needed past one chunk
  scene::FileAxes sourceAxes{2, 1, true, "text"};  // mapped into the index's (index_axes.h)
};

enum class BuildPhase { Counting, Cells, Storing, Nodes };
// Points done in a phase out of its total (0 if not known).
using BuildProgress = std::function<void(BuildPhase, uint64_t done, uint64_t total)>;
// A finished node and its points, once each, before the build returns: write them, set the
// node's byteOffset and byteSize (or `first`). The tree's attributes and flags are final.
using NodeSink = std::function<void(const Octree&, OctreeNode&, std::span<const IndexPoint>)>;

// `open` gives a fresh reader on the source for each pass. Throws std::runtime_error for a file
// with no points or with a non-finite position (an index holds only finite ones), and whatever
// the reader (scene::PointFileError) or the sink throws.
Octree buildOctree(const std::function<scene::PointReader()>& open, const BuildOptions& options,
                   const NodeSink& sink, const BuildProgress& progress = {});

// The same, with every node's points kept in the returned tree's `points` (tests, small files).
Octree buildOctree(const std::function<scene::PointReader()>& open, const BuildOptions& options,
                   const BuildProgress& progress = {});

}  // namespace lookout::index

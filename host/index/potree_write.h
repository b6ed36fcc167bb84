// Writes an octree as a Potree 2.0 index (index/potree_format.h) into an existing directory:
// octree.bin (DEFAULT encoding: position int32 x 3, then intensity uint16, classification uint8
// and rgb uint16 x 3 where the source has them), streamed node by node as the build finishes
// them; hierarchy.bin in chunks of stepSize levels (Potree's hierarchyStepSize: an inner node
// stepSize levels below a chunk's root is a proxy there and the root of a chunk of its own, so a
// viewer reads the top of the tree first); metadata.json, with the index's and the source's axes
// under "lookout" (Potree's loaders ignore the key).
#pragma once

#include "index/octree.h"

#include <memory>
#include <span>
#include <string>
#include <vector>

namespace lookout::index {

inline constexpr int kHierarchyStepSize = 4;  // PotreeConverter's

// octree.bin, appended one node at a time. Throws std::runtime_error "cannot write '<file>':
// <reason>" (a full disk: "No space left on device").
class NodeWriter {
 public:
  explicit NodeWriter(const std::string& dir);
  ~NodeWriter();
  // Appends the node's points and sets its byteOffset and byteSize.
  void write(const Octree& t, OctreeNode& node, std::span<const IndexPoint> points);
  void close();

 private:
  struct File;
  std::unique_ptr<File> file_;
  std::vector<unsigned char> buffer_;
  uint64_t at_ = 0;
};

struct HierarchyLayout {
  uint64_t firstChunkBytes = 0;
  int stepSize = kHierarchyStepSize;
};

// The chunks of hierarchy.bin, root chunk first: each a list of t.nodes indices, breadth first
// from the chunk's root. Precondition: t.nodes breadth first (sortBreadthFirst).
struct HierarchyChunk {
  std::vector<size_t> nodes;
};
std::vector<HierarchyChunk> hierarchyChunks(const Octree& t, int stepSize);

HierarchyLayout writeHierarchy(const Octree& t, const std::string& dir, int stepSize);
void writeMetadata(const Octree& t, const std::string& dir, const HierarchyLayout& h);

// All three for a tree whose points are in memory (t.points, each node's `first`); sets the byte
// ranges.
void writePotree(Octree& t, const std::string& dir, int stepSize = kHierarchyStepSize);

// The point's DEFAULT record (bytesPerPoint(t) bytes) into `out`.
void encodePoint(const Octree& t, const IndexPoint& p, unsigned char* out);

}  // namespace lookout::index

// Potree 2.0's layout, as its loader (potree's OctreeLoader.js) and PotreeConverter 2.x read and
// write it; what lookout's writer and reader share. An index is a directory of three files:
//   metadata.json  points, scale, offset, spacing, the cube (boundingBox), encoding, attributes
//   hierarchy.bin  22 bytes a node, breadth first, children in index order: u8 type, u8 child
//                  mask, u32 points, u64 byte offset, u64 byte size (little-endian). A proxy's
//                  offset/size name the next chunk of hierarchy.bin, whose first record is the
//                  proxy node itself.
//   octree.bin     the nodes' points; DEFAULT: each point's attributes in metadata order,
//                  interleaved, a position int32 x 3, stored = (x - offset) / scale.
// A node's box is its parent's cube halved: child index bit 2 is x's upper half, bit 1 y's,
// bit 0 z's; a node's name is "r" followed by the child indices from the root. The spacing of a
// level is the root's (metadata "spacing") halved per level.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <string>

namespace lookout::index {

inline constexpr const char* kMetadataFile = "metadata.json";
inline constexpr const char* kHierarchyFile = "hierarchy.bin";
inline constexpr const char* kOctreeFile = "octree.bin";
inline constexpr size_t kHierarchyRecordBytes = 22;

enum class NodeType : uint8_t { Normal = 0, Leaf = 1, Proxy = 2 };

struct Box {
  glm::dvec3 min{0.0}, max{0.0};
};

// The child `index` (0-7) of `parent`: its half along x (bit 2), y (bit 1), z (bit 0).
inline Box childBox(const Box& parent, int index) {
  // Both halves meet at min + half, computed once, so a point lies in exactly one child.
  Box b = parent;
  for (int axis = 0; axis < 3; ++axis) {
    const double mid = parent.min[axis] + (parent.max[axis] - parent.min[axis]) * 0.5;
    if (index >> (2 - axis) & 1)
      b.min[axis] = mid;
    else
      b.max[axis] = mid;
  }
  return b;
}

// One hierarchy record, decoded.
struct HierarchyRecord {
  NodeType type = NodeType::Leaf;
  uint8_t childMask = 0;
  uint32_t numPoints = 0;
  uint64_t byteOffset = 0, byteSize = 0;
};

void encodeRecord(const HierarchyRecord& r, unsigned char out[kHierarchyRecordBytes]);
HierarchyRecord decodeRecord(const unsigned char in[kHierarchyRecordBytes]);

}  // namespace lookout::index

// An octree of points in memory: what `lookout index` builds (index/octree_build.h) and writes
// (index/potree_write.h), and what the reader of a Potree 2.0 index gives (index/potree_read.h).
// Positions are the stored integers; the file's coordinates are stored * scale + offset.
#pragma once

#include "index/potree_format.h"
#include "scene/file_axes.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace lookout::index {

struct IndexPoint {
  int32_t x = 0, y = 0, z = 0;
  uint32_t color = 0;  // RGBA8 sRGB as in scene::PointChunk (A = 255)
  uint16_t intensity = 0;
  uint8_t classification = 0;
};

struct Quantization {
  glm::dvec3 scale{0.001}, offset{0.0};
  // A LAS keeps its own scale and offset: every point decodes to the double the LAS reader gives.
  bool exact = false;
  std::string source;  // "the LAS's own", "chosen from the extent"
};

inline glm::dvec3 decode(const Quantization& q, const IndexPoint& p) {
  return glm::dvec3(double(p.x), double(p.y), double(p.z)) * q.scale + q.offset;
}

struct OctreeNode {
  std::string name;  // "r", "r0", "r07", ...
  int level = 0;
  NodeType type = NodeType::Leaf;
  uint8_t childMask = 0;
  Box box;
  uint64_t first = 0;  // this node's points: points[first, first + count)
  uint64_t count = 0;
  uint64_t byteOffset = 0, byteSize = 0;  // in octree.bin
};

// The attributes' ranges over every point (metadata.json's "min" and "max").
struct AttributeRanges {
  uint16_t intensityMin = 65535, intensityMax = 0;
  uint8_t classMin = 255, classMax = 0;
  glm::uvec3 rgbMin{255}, rgbMax{0};  // 8-bit
};
void widen(AttributeRanges& r, const IndexPoint& p);

struct Octree {
  Quantization quantization;
  Box cube;              // the root's box (metadata boundingBox)
  Box tight;             // the points' bounds (metadata: position's min and max)
  double spacing = 0.0;  // the root's; a level's is this / 2^level
  bool hasColors = false, hasIntensity = false, hasClassification = false;
  AttributeRanges ranges;
  // The index's axes: right-handed, z up (what Potree's viewers expect), whatever the source's.
  scene::FileAxes axes;
  // The source's axes and the signed permutation that took its coordinates into the index's
  // (index/index_axes.h); the identity for a right-handed z-up source (LAS, text).
  scene::FileAxes sourceAxes;
  std::string name;  // the source's file name
  uint64_t totalPoints = 0;
  int depth = 0;  // the deepest level
  // Breadth first, children in index order, root first (sortBreadthFirst): a node's children
  // are consecutive.
  std::vector<OctreeNode> nodes;
  std::vector<IndexPoint> points;  // each node's points together (empty if not loaded)
};

// Potree's order: by level, then by name; a node's children then follow one another.
void sortBreadthFirst(std::vector<OctreeNode>& nodes);

// Bytes a point takes in octree.bin (DEFAULT): position 12, intensity 2, classification 1, rgb 6.
size_t bytesPerPoint(const Octree& t);

}  // namespace lookout::index

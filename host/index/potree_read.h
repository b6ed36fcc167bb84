// Reads a Potree 2.0 index (index/potree_format.h): lookout's own or PotreeConverter 2.x's.
// metadata.json and the whole hierarchy (its proxies followed into later chunks) are read at
// once, a node's points on request. Encodings DEFAULT and BROTLI (libbrotli; its layout in
// potree_read.cpp); position (int32 x 3) is required, rgb (uint16 x 3), intensity (uint16) and
// classification (uint8) are decoded, any other attribute is skipped by its size. A BROTLI
// position decodes as Potree's loader decodes it (the integer x scale + offset);
// PotreeConverter 2.1's writer stores each coordinate one step above its DEFAULT integer (its
// minimum starts at int32(INT64_MAX) = -1), a shift of one scale step a viewer cannot see.
//
// Every error is a std::runtime_error of one line: "index '<dir>': <file>: <reason>". A node's
// byte range outside octree.bin, a child mask naming more nodes than the chunk holds, a size that
// is not numPoints records: all errors, never a read past the end.
#pragma once

#include "index/octree.h"

#include <string>
#include <vector>

namespace lookout::index {

struct AttributeLayout {
  std::string name, type;
  uint32_t size = 0;      // bytes a point
  uint32_t offset = 0;    // in a point's record
  bool eightBit = false;  // rgb whose metadata max is at most 255: 8-bit values, not 16-bit
};

struct PotreeIndex {
  std::string dir;
  Octree tree;  // nodes, quantization, cube, spacing, axes; points only after readPoints
  std::vector<AttributeLayout> attributes;
  uint32_t pointBytes = 0;
  std::string encoding;
};

PotreeIndex openPotree(const std::string& dir);

// The points of node `node` (an index into tree.nodes), decoded.
std::vector<IndexPoint> readNodePoints(const PotreeIndex& index, size_t node);

// Every node's points into index.tree.points, each node's first/count set.
void readAllPoints(PotreeIndex& index);

}  // namespace lookout::index

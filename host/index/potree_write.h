// Writes an octree as a Potree 2.0 index (index/potree_format.h) into an existing directory:
// octree.bin (DEFAULT encoding: position int32 x 3, then intensity uint16, classification uint8
// and rgb uint16 x 3 where the source has them), hierarchy.bin (one chunk, no proxies) and
// metadata.json, with the source's axes under "lookout" (Potree's loaders ignore the key).
#pragma once

#include "index/octree.h"

#include <string>

namespace lookout::index {

// Sets each node's byteOffset and byteSize in octree.bin (nodes in order, points packed).
void assignByteRanges(Octree& t);

// The three files into `dir`. Throws std::runtime_error "cannot write '<file>': <reason>" (a full
// disk: "No space left on device").
void writePotree(const Octree& t, const std::string& dir);

// The point's DEFAULT record (bytesPerPoint(t) bytes) into `out`.
void encodePoint(const Octree& t, const IndexPoint& p, unsigned char* out);

}  // namespace lookout::index

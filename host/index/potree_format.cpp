#include "index/potree_format.h"

namespace lookout::index {

namespace {

void putLE(unsigned char* out, uint64_t v, int bytes) {
  for (int i = 0; i < bytes; ++i) out[i] = static_cast<unsigned char>(v >> (8 * i));
}

uint64_t getLE(const unsigned char* in, int bytes) {
  uint64_t v = 0;
  for (int i = 0; i < bytes; ++i) v |= uint64_t(in[i]) << (8 * i);
  return v;
}

}  // namespace

void encodeRecord(const HierarchyRecord& r, unsigned char out[kHierarchyRecordBytes]) {
  out[0] = static_cast<unsigned char>(r.type);
  out[1] = r.childMask;
  putLE(out + 2, r.numPoints, 4);
  putLE(out + 6, r.byteOffset, 8);
  putLE(out + 14, r.byteSize, 8);
}

HierarchyRecord decodeRecord(const unsigned char in[kHierarchyRecordBytes]) {
  HierarchyRecord r;
  r.type = static_cast<NodeType>(in[0]);
  r.childMask = in[1];
  r.numPoints = uint32_t(getLE(in + 2, 4));
  r.byteOffset = getLE(in + 6, 8);
  r.byteSize = getLE(in + 14, 8);
  return r;
}

}  // namespace lookout::index

// The points of each chunk (index/chunk_plan.h) on disk between the pass that stores them and
// the chunk's build: one file a chunk in a scratch directory (inside the index's temp directory,
// so a failed or killed build leaves nothing under the final name), appended through a buffer a
// chunk whose sizes share one budget.
#pragma once

#include "index/octree.h"

#include <string>
#include <vector>

namespace lookout::index {

class ChunkFiles {
 public:
  // Makes `dir`. bufferBytes: the buffers' total (each at least 64 KiB).
  ChunkFiles(std::string dir, size_t chunks, size_t bufferBytes);
  ~ChunkFiles();  // removes the directory
  ChunkFiles(const ChunkFiles&) = delete;
  ChunkFiles& operator=(const ChunkFiles&) = delete;

  void add(size_t chunk, const IndexPoint& p) {
    std::vector<IndexPoint>& b = buffers_[chunk];
    b.push_back(p);
    if (b.size() == perBuffer_) flush(chunk);
  }
  void flushAll();
  // The chunk's points (after flushAll), its file removed. Throws std::runtime_error naming the
  // file and the reason ("cannot write '<file>': No space left on device").
  std::vector<IndexPoint> take(size_t chunk, uint64_t count);

 private:
  void flush(size_t chunk);
  std::string path(size_t chunk) const;
  std::string dir_;
  size_t perBuffer_;
  std::vector<std::vector<IndexPoint>> buffers_;
};

}  // namespace lookout::index

// A point file read on its own thread, a chunk at a time, into a ring of a few chunks: while the
// GPU culls and draws chunk k, the reader fills chunk k + 1. Memory is bounded by the ring
// (slots x chunk), not by the file.
#pragma once

#include "scene/file_axes.h"
#include "scene/point_reader.h"

#include <condition_variable>
#include <cstddef>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

namespace lookout::app {

class PointStream {
 public:
  // Takes the reader (its origin already set, in the file's coordinates); starts reading at once.
  // Each chunk's points are mapped into the world by `axes` as the whole-file load maps them.
  PointStream(scene::PointReader reader, size_t chunkPoints, const scene::FileAxes& axes,
              size_t slots = 2);
  ~PointStream();  // stops the reader and joins it
  PointStream(const PointStream&) = delete;
  PointStream& operator=(const PointStream&) = delete;

  // The next chunk in file order, or null at the end of the file. The chunk stays valid until
  // the next call. A read error is thrown here, by the thread that asked.
  const scene::PointChunk* next();

 private:
  void run();

  scene::PointReader reader_;
  size_t chunkPoints_;
  scene::FileAxes axes_;
  std::vector<scene::PointChunk> ring_;
  std::mutex mutex_;
  std::condition_variable changed_;
  size_t filled_ = 0;    // chunks the reader has filled
  size_t consumed_ = 0;  // chunks handed out and given back (the last one out is in use)
  bool ended_ = false, stop_ = false;
  std::optional<size_t> inUse_;
  std::exception_ptr error_;
  std::thread thread_;
};

}  // namespace lookout::app

// A PNG writer thread with a bounded queue, so that encoding frame k overlaps the GPU work of
// frame k+1 in a multi-frame render. push() copies the pixels into one of `capacity` buffers
// made once (no allocation per frame) and blocks while all of them are queued or being written.
// Each file is written atomically (io::writePng: temp file, then rename).
//
// After a failed write the queue writes nothing more (later pushes return false at once), so a
// failure leaves only whole files from before it; finish() then throws the first error.
#pragma once

#include "io/png_write.h"

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <span>
#include <string>
#include <thread>
#include <vector>

namespace lookout::io {

class PngQueue {
 public:
  // capacity >= 1: images that may wait or be written while the caller goes on.
  explicit PngQueue(size_t capacity = 2, PngOptions options = {});
  ~PngQueue();  // drains the queue and joins the thread (errors are dropped: call finish())
  PngQueue(const PngQueue&) = delete;
  PngQueue& operator=(const PngQueue&) = delete;

  // Queues rgba (width * height * 4 bytes, copied) to be written to path. Returns false, without
  // queueing, once a write has failed. `waitedMs`, if given, receives the time spent blocked.
  bool push(const std::string& path, std::span<const uint8_t> rgba, uint32_t width, uint32_t height,
            double* waitedMs = nullptr);
  // Waits until every queued image is written. Throws std::runtime_error with the first
  // failure's message (one line, naming the path).
  void finish();
  // Encode-and-write time of each image, in push order (complete after finish()).
  std::vector<double> writeMs() const;
  // The images written whole so far: the first written() pushed (they are written in order).
  size_t written() const;

 private:
  struct Job {
    std::string path;
    std::vector<uint8_t> rgba;
    uint32_t width = 0, height = 0;
    size_t index = 0;
  };
  void run();

  const PngOptions options_;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Job> pending_;                 // queued, oldest first
  std::vector<std::vector<uint8_t>> free_;  // buffers ready for the next push
  std::vector<double> writeMs_;
  size_t pushed_ = 0, busy_ = 0, written_ = 0;  // busy_: jobs taken by the thread and not yet done
  std::string error_;
  bool stopping_ = false;
  std::thread thread_;  // last: starts after everything it uses is constructed
};

}  // namespace lookout::io

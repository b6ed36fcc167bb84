#include "app/render/point_stream.h"

#include <stdexcept>

namespace lookout::app {

PointStream::PointStream(scene::PointReader reader, size_t chunkPoints, const scene::FileAxes& axes,
                         size_t slots)
    : reader_(std::move(reader)),
      chunkPoints_(chunkPoints),
      axes_(axes),
      ring_(std::max<size_t>(slots, 2)) {
  if (chunkPoints_ == 0) throw std::invalid_argument("PointStream: chunks of 0 points");
  thread_ = std::thread([this] { run(); });
}

PointStream::~PointStream() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  changed_.notify_all();
  thread_.join();
}

void PointStream::run() {
  try {
    for (;;) {
      size_t slot;
      {
        std::unique_lock<std::mutex> lock(mutex_);
        // A slot is free once the chunk it held was handed out and given back by the next call.
        changed_.wait(lock, [&] { return stop_ || filled_ - consumed_ < ring_.size(); });
        if (stop_) return;
        slot = filled_ % ring_.size();
      }
      // Read outside the lock: the consumer works on another slot meanwhile.
      const bool more = reader_.next(ring_[slot], chunkPoints_);
      scene::toWorld(axes_, ring_[slot]);
      {
        std::lock_guard<std::mutex> lock(mutex_);
        if (more)
          ++filled_;
        else
          ended_ = true;
      }
      changed_.notify_all();
      if (!more) return;
    }
  } catch (...) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      error_ = std::current_exception();
      ended_ = true;
    }
    changed_.notify_all();
  }
}

const scene::PointChunk* PointStream::next() {
  std::unique_lock<std::mutex> lock(mutex_);
  if (inUse_) {  // the last chunk handed out is given back
    inUse_.reset();
    ++consumed_;
    changed_.notify_all();
  }
  changed_.wait(lock, [&] { return filled_ > consumed_ || ended_; });
  if (filled_ > consumed_) {
    inUse_ = consumed_ % ring_.size();
    return &ring_[*inUse_];
  }
  if (error_) std::rethrow_exception(error_);
  return nullptr;
}

}  // namespace lookout::app

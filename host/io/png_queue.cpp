#include "io/png_queue.h"

#include <chrono>
#include <stdexcept>

namespace lookout::io {

namespace {
using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}
}  // namespace

PngQueue::PngQueue(size_t capacity, PngOptions options)
    : options_(options), free_(capacity == 0 ? 1 : capacity), thread_([this] { run(); }) {}

PngQueue::~PngQueue() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  thread_.join();
}

bool PngQueue::push(const std::string& path, std::span<const uint8_t> rgba, uint32_t width,
                    uint32_t height, double* waitedMs) {
  const auto start = Clock::now();
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return !free_.empty() || !error_.empty(); });
  if (waitedMs) *waitedMs = msSince(start);
  if (!error_.empty()) return false;
  Job job;
  job.rgba = std::move(free_.back());
  free_.pop_back();
  lock.unlock();
  // The copy reuses the buffer's capacity: after the first frames nothing is allocated. Outside
  // the lock, so the writer is not held up by it.
  job.rgba.assign(rgba.begin(), rgba.end());
  job.path = path;
  job.width = width;
  job.height = height;
  lock.lock();
  job.index = pushed_++;
  writeMs_.resize(pushed_, 0.0);
  pending_.push_back(std::move(job));
  lock.unlock();
  changed_.notify_all();
  return true;
}

void PngQueue::finish() {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return pending_.empty() && busy_ == 0; });
  if (!error_.empty()) throw std::runtime_error(error_);
}

std::vector<double> PngQueue::writeMs() const {
  std::lock_guard lock(mutex_);
  return writeMs_;
}

size_t PngQueue::written() const {
  std::lock_guard lock(mutex_);
  return written_;
}

void PngQueue::run() {
  std::unique_lock lock(mutex_);
  for (;;) {
    changed_.wait(lock, [&] { return !pending_.empty() || stopping_; });
    if (pending_.empty()) return;  // stopping, and everything is written
    Job job = std::move(pending_.front());
    pending_.pop_front();
    ++busy_;
    const bool skip = !error_.empty();  // after a failure, write nothing more
    lock.unlock();
    std::string failure;
    const auto start = Clock::now();
    if (!skip) {
      try {
        writePng(job.path, job.rgba, job.width, job.height, options_);
      } catch (const std::exception& e) {
        failure = e.what();
      }
    }
    const double ms = msSince(start);
    lock.lock();
    writeMs_[job.index] = ms;
    if (!failure.empty() && error_.empty()) error_ = failure;
    written_ += !skip && failure.empty();
    free_.push_back(std::move(job.rgba));
    --busy_;
    changed_.notify_all();
  }
}

}  // namespace lookout::io

#include "vk/live_objects.h"

#include <atomic>

namespace lookout::gpu {

namespace {

std::atomic<int64_t> g_live{0};

}  // namespace

int64_t liveVulkanObjects() {
  return g_live.load(std::memory_order_relaxed);
}

namespace detail {

void countMade() {
  g_live.fetch_add(1, std::memory_order_relaxed);
}

void countDestroyed() {
  g_live.fetch_sub(1, std::memory_order_relaxed);
}

}  // namespace detail

}  // namespace lookout::gpu

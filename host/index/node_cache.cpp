#include "index/node_cache.h"

namespace lookout::index {

namespace {

uint64_t bytesOf(const NodePoints& p) {
  return uint64_t(p->size()) * sizeof(IndexPoint);
}

}  // namespace

NodeCache::NodeCache(uint64_t budgetBytes, std::function<std::vector<IndexPoint>(size_t)> load)
    : budget_(budgetBytes), load_(std::move(load)) {}

NodePoints NodeCache::get(size_t node) {
  const auto found = entries_.find(node);
  if (found != entries_.end()) {
    ++stats_.hits;
    order_.splice(order_.begin(), order_, found->second.use);
    return found->second.points;
  }
  ++stats_.loads;
  NodePoints points = std::make_shared<const std::vector<IndexPoint>>(load_(node));
  const uint64_t bytes = bytesOf(points);
  if (bytes > budget_) return points;  // larger than the whole cache: not kept
  evictTo(budget_ - bytes);
  order_.push_front(node);
  entries_.emplace(node, Entry{points, order_.begin()});
  stats_.residentBytes += bytes;
  return points;
}

void NodeCache::evictTo(uint64_t bytes) {
  while (stats_.residentBytes > bytes && !order_.empty()) {
    const size_t victim = order_.back();
    order_.pop_back();
    const auto e = entries_.find(victim);
    stats_.residentBytes -= bytesOf(e->second.points);
    entries_.erase(e);
    ++stats_.evictions;
  }
}

}  // namespace lookout::index

// The resident nodes of an index while it is rendered: a node's points are loaded on first use
// and kept while the cache's memory budget allows, the least recently used dropped first. A node
// in use (its shared_ptr held) stays valid when dropped from the cache; a node larger than the
// whole budget is loaded, handed out, and not kept.
#pragma once

#include "index/octree.h"

#include <cstdint>
#include <functional>
#include <list>
#include <memory>
#include <unordered_map>
#include <vector>

namespace lookout::index {

using NodePoints = std::shared_ptr<const std::vector<IndexPoint>>;

struct NodeCacheStats {
  uint64_t hits = 0, loads = 0, evictions = 0;
  uint64_t residentBytes = 0;  // the points kept, sizeof(IndexPoint) each
};

class NodeCache {
 public:
  // `load` reads node i's points (index/potree_read.h's readNodePoints, or a test's).
  NodeCache(uint64_t budgetBytes, std::function<std::vector<IndexPoint>(size_t)> load);

  // Node i's points, loaded if not resident; i becomes the most recently used.
  NodePoints get(size_t node);
  bool resident(size_t node) const { return entries_.count(node) != 0; }
  const NodeCacheStats& stats() const { return stats_; }

 private:
  struct Entry {
    NodePoints points;
    std::list<size_t>::iterator use;
  };
  void evictTo(uint64_t bytes);
  uint64_t budget_;
  std::function<std::vector<IndexPoint>(size_t)> load_;
  std::list<size_t> order_;  // most recently used first
  std::unordered_map<size_t, Entry> entries_;
  NodeCacheStats stats_;
};

}  // namespace lookout::index

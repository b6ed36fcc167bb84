// `lookout render --scene DIR` (or DIR/metadata.json): a Potree 2.0 index (index/potree_read.h)
// drawn at a level of detail. The hierarchy lives on the host; each frame the nodes' spheres
// go through the objects' test and the LOD test on the GPU (gpu::gpuNodeTests, a frame of the
// nodes only), the tree picks the drawn nodes
// (index::selectNodes), their points come from a NodeCache (LRU, a byte budget) and are
// uploaded as the frame's points, relative to the scene's origin, with their colours; the
// point cull and both rasterizers then draw them as any points. For a --path, the next frame's
// nodes are loaded on a thread while this frame draws.
#pragma once

#include "app/render/render_frame.h"
#include "gpu/nodes.h"
#include "index/node_cache.h"
#include "index/node_select.h"
#include "index/potree_read.h"
#include "io/json_out.h"
#include "scene/scene_source.h"

#include <cstdint>
#include <future>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace lookout::app {

struct IndexRenderArgs {
  bool lod = true;                    // --lod on|off; off: every node, every point
  float lodPixels = 2.0f;             // --lod-pixels P
  uint64_t pointBudget = 10'000'000;  // --point-budget N; 0: none
  uint64_t cacheMiB = 1024;           // --cache-mb: the resident nodes' budget
  float pointSize = 2.0f;             // --point-size, the size at P <= it
};

// A directory, or a file named metadata.json: what --scene takes as an index.
bool isIndexScene(const std::string& scene);

// The CPU reference of gpuNodeTests, bit for bit (tests/node_cull_test.cpp): what the path's
// look-ahead thread uses to guess the next frame's nodes, since it cannot share the Renderer.
std::vector<index::NodeTest> cpuNodeTests(const std::vector<glm::vec4>& spheres,
                                          const std::vector<float>& spacings,
                                          const index::LodParams& p);

// The point size a frame at LOD draws with: points of a node that was not refined are at most
// P pixels apart, so drawn P wide (at least --point-size) they leave no hole
// (docs/conventions.md, "Level of detail").
float lodPointSize(const IndexRenderArgs& args);

class IndexScene {
 public:
  // Opens the index (its errors: "index 'DIR': FILE: reason"); the hierarchy only.
  IndexScene(const std::string& scene, const IndexRenderArgs& args);
  ~IndexScene();

  // What the rest of `render` sees: the bounds and origin of the whole index, its axes, and as
  // its points the coarse levels' (for the fit and the colour line) until the first frame.
  // `colorMode`: --color ("" or file: the index's colours where it has them; depth).
  scene::SceneSource source(const std::string& colorMode);
  // Where prepare() puts each frame's points: the SceneSource render draws (and --trace reads).
  void attach(scene::PointScene& frame) { frame_ = &frame; }

  // The nodes' spheres and spacings (index::nodeSpheres, nodeSpacings): what gpu::Nodes uploads.
  const std::vector<glm::vec4>& spheres() const { return spheres_; }
  const std::vector<float>& spacings() const { return spacings_; }

  // Tests `nodes` (made of spheres() and spacings()) for `in` on the GPU, selects the frame's
  // nodes, gathers their points (and colours) into the attached scene and uploads them into
  // `points`. Waits for a prefetch in flight first.
  void prepare(const FrameInputs& in, gpu::Renderer& renderer, const gpu::Nodes& nodes,
               gpu::Points& points);
  // Starts loading the nodes `next` will draw, on a thread, into the cache.
  void prefetch(const FrameInputs& next);

  const index::PotreeIndex& index() const { return index_; }
  const index::NodeSelection& selection() const { return selection_; }
  const std::vector<index::NodeTest>& tests() const { return tests_; }
  const index::NodeCacheStats& cacheStats() const { return cache_.stats(); }
  // {"nodes": N, "drawn_nodes": n, "points": drawn, "lod": ..., "cache": {...}}
  io::Json statsJson() const;
  // "index   DIR: N nodes, depth D, P points; drawn n nodes, p points (LOD P px, budget B)"
  void printLine() const;
  // --trace: the node decisions as DIR/nodes.csv (name, verdict, level, points, pixels).
  void writeTrace(const std::string& dir) const;

 private:
  index::LodParams lodParams(const FrameInputs& in) const;
  index::NodeSelection select(const index::LodParams& p,
                              const std::vector<index::NodeTest>& tests) const;

  std::string dir_;
  IndexRenderArgs args_;
  index::PotreeIndex index_;
  glm::dvec3 origin_{0.0};
  std::vector<glm::vec4> spheres_;
  std::vector<float> spacings_;
  index::NodeCache cache_;
  bool colors_ = false;  // the points are drawn in the index's colours
  scene::PointScene* frame_ = nullptr;
  index::NodeSelection selection_;
  std::vector<index::NodeTest> tests_;
  std::future<void> ahead_;
};

}  // namespace lookout::app

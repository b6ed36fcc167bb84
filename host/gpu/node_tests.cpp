#include "gpu/node_tests.h"

#include <algorithm>
#include <limits>

namespace lookout::gpu {

NodeCullParams nodeCullParams(const index::LodParams& p) {
  NodeCullParams n{};
  n.eye = p.cull.eye;
  n.Out = p.cull.Out;
  std::copy(std::begin(p.cull.sides), std::end(p.cull.sides), std::begin(n.sides));
  n.cullMode = p.cull.cullMode;
  n.focalPixels = p.focalPixels;
  n.lodPixels = p.lodPixels;
  return n;
}

index::NodeTest toNodeTest(const NodeTest& t) {
  index::NodeTest r{cpu::Verdict(t.verdict), t.refine != 0, 0.0f};
  if (r.verdict != cpu::Verdict::Kept) return r;
  // index::testNode's division, here on the host, in IEEE float.
  r.pixels = t.nearest > 0.0f ? t.span / t.nearest : std::numeric_limits<float>::infinity();
  return r;
}

std::vector<index::NodeTest> gpuNodeTests(Renderer& renderer, const Nodes& nodes,
                                          const index::LodParams& p) {
  std::vector<NodeTest> tests;
  renderer.run({.nodes = &nodes, .nodeCull = nodeCullParams(p), .nodeTests = &tests});
  std::vector<index::NodeTest> out;
  out.reserve(tests.size());
  for (const NodeTest& t : tests) out.push_back(toNodeTest(t));
  return out;
}

}  // namespace lookout::gpu

// The GPU's index::testNode for every node of an index: what the render side calls each frame
// before walking the tree on the host (index::selectNodes), with the inputs the CPU reference
// takes (the spheres and spacings, uploaded once as gpu::Nodes, and the frame's LodParams).
// Equal to testNode's bit for bit (tests/node_cull_test.cpp, `lookout verify --scene`).
#pragma once

#include "gpu/nodes.h"
#include "gpu/renderer.h"
#include "index/node_select.h"

#include <vector>

namespace lookout::gpu {

// The node cull's push constants for `p` (its cull, focal length and lodPixels; the point
// budget is the host's: index::selectNodes).
NodeCullParams nodeCullParams(const index::LodParams& p);

// Runs a frame of the nodes only (no points, no view) and returns one test per node, in node
// order. Throws what Renderer::run throws.
std::vector<index::NodeTest> gpuNodeTests(Renderer& renderer, const Nodes& nodes,
                                          const index::LodParams& p);

// One GPU test as the CPU's type (verdict codes as cpu::Verdict, refine 0/1 as a bool, and
// pixels = span / nearest divided here, as testNode divides, so that no shader division's
// rounding reaches it).
index::NodeTest toNodeTest(const NodeTest& t);

}  // namespace lookout::gpu

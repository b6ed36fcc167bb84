// The CPU reference of the node selection for rendering an index (issue 22 §2): which nodes'
// points a frame draws. Two steps, so that the first can run on the GPU node by node and the
// second on the host, and the two be compared exactly:
//   1. each node on its own (testNode): its bounding sphere through the article's objects test,
//      exactly as cpu/cull_objects.h decides an object (keep iff (c - eye).Out > t - r; in
//      frustum mode also the far plane and the sides), and the level-of-detail test: its points
//      are `spacing` apart, which at depth d - r (the sphere's nearest, along Out) spans
//      spacing * focal / (d - r) pixels; more than lodPixels (or a sphere reaching the eye's
//      plane) and its children are wanted too.
//   2. the tree (selectNodes): from the root, a node is drawn if it passes its test, its parent
//      was drawn and wanted its children, and the point budget still holds it. Nodes are taken
//      largest on screen first (Potree's order; ties by index), and the first that does not fit
//      the budget ends the selection.
// All in float with the operations in a fixed order (no contraction: this file is built with
// -ffp-contract=off), as the shader will compute them.
#pragma once

#include "cpu/verdict.h"
#include "index/octree.h"
#include "shared.h"

#include <cstdint>
#include <vector>

namespace lookout::index {

struct LodParams {
  gpu::ObjectCullParams cull{};  // eye, Out (w: t), cullMode, far (eye.w), sides
  float focalPixels = 0;         // image height / (2 tan(fov / 2))
  float lodPixels = 1;           // refine while a node's spacing spans more than this
  uint64_t pointBudget = 0;      // 0: no budget
};

struct NodeTest {
  cpu::Verdict verdict = cpu::Verdict::Kept;
  bool refine = false;  // its children are wanted
  float pixels = 0;     // spacing * focal / (d - r); +inf where d - r <= 0
};

NodeTest testNode(const glm::vec4& sphere, float spacing, const LodParams& p);

enum class NodeVerdict : uint8_t {
  Drawn,
  Culled,      // its own sphere test failed (NodeTest::verdict says why)
  Coarser,     // its parent was drawn but fine enough: not refined
  OverBudget,  // it passed, but the point budget was spent
  Unvisited,   // under a node that was culled, not refined or over the budget
};

struct NodeSelection {
  std::vector<NodeVerdict> verdicts;  // one per node
  std::vector<uint32_t> drawn;        // the drawn nodes' indices, in the order taken
  uint64_t points = 0;                // their points
};

// The nodes' bounding spheres in lookout's world relative to `origin` (the index's axes mapped
// as any right-handed z-up file's), radius half the box's diagonal rounded up to a float.
std::vector<glm::vec4> nodeSpheres(const Octree& t, const glm::dvec3& origin);

// Each node's spacing (the root's halved per level), as a float.
std::vector<float> nodeSpacings(const Octree& t);

// t.nodes breadth first (sortBreadthFirst); tests[i] is node i's.
NodeSelection selectNodes(const Octree& t, const std::vector<NodeTest>& tests, const LodParams& p);

}  // namespace lookout::index

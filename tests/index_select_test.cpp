// The node selection for rendering an index (index/node_select.h) and the resident-node cache
// (index/node_cache.h): the article's sphere test on a node, its limit, the level of detail, the
// point budget, children only under drawn parents, LRU eviction.
#include "index/node_cache.h"
#include "index/node_select.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace lookout::test {
namespace {

using index::NodeVerdict;

// Looking down +z from the origin: d = c.z.
index::LodParams lookingAlongZ(float t = 0.0f) {
  index::LodParams p;
  p.cull.eye = glm::vec4(0, 0, 0, 1000);
  p.cull.Out = glm::vec4(0, 0, 1, t);
  p.cull.cullMode = gpu::kCullModeBehind;
  p.focalPixels = 100;
  p.lodPixels = 1;
  return p;
}

TEST(NodeSelect, ASphereStraddlingThePlaneIsKept) {
  const index::LodParams p = lookingAlongZ();
  // d = -0.5 > t - r = -1: its front half is before the plane.
  const index::NodeTest straddling = index::testNode(glm::vec4(3, 1, -0.5f, 1), 0.1f, p);
  EXPECT_EQ(straddling.verdict, cpu::Verdict::Kept);
  // Reaching the eye's plane: refined whatever its spacing (it may fill the screen).
  EXPECT_TRUE(straddling.refine);
  EXPECT_EQ(straddling.pixels, std::numeric_limits<float>::infinity());
  EXPECT_EQ(index::testNode(glm::vec4(3, 1, -1.5f, 1), 0.1f, p).verdict, cpu::Verdict::Behind);
}

TEST(NodeSelect, DistanceExactlyTMinusRIsCulled) {
  const index::LodParams p = lookingAlongZ(0.5f);
  // d = -0.5 and t - r = 0.5 - 1 = -0.5, both exact: d > t - r fails, culled.
  EXPECT_EQ(index::testNode(glm::vec4(0, 0, -0.5f, 1), 1, p).verdict, cpu::Verdict::Behind);
  // One float more radius: t - r = -0.50000006 < d, kept.
  const float r = std::nextafter(1.0f, 2.0f);
  EXPECT_EQ(index::testNode(glm::vec4(0, 0, -0.5f, r), 1, p).verdict, cpu::Verdict::Kept);
  // A NaN sphere is culled, never kept.
  EXPECT_EQ(index::testNode(glm::vec4(0, 0, NAN, 1), 1, p).verdict, cpu::Verdict::NonFinite);
}

TEST(NodeSelect, LevelOfDetailComparesProjectedSpacingWithLodPixels) {
  index::LodParams p = lookingAlongZ();
  // Nearest depth 10 - 2 = 8; spacing 0.16 spans 0.16 * 100 / 8 = 2 pixels.
  const glm::vec4 s(0, 0, 10, 2);
  p.lodPixels = 1.5f;
  EXPECT_TRUE(index::testNode(s, 0.16f, p).refine);
  EXPECT_FLOAT_EQ(index::testNode(s, 0.16f, p).pixels, 2.0f);
  p.lodPixels = 2.5f;
  EXPECT_FALSE(index::testNode(s, 0.16f, p).refine);
  // Exactly lodPixels (spacing 0.25: 0.25 * 100 = 25 = 3.125 * 8, all exact): not refined.
  p.lodPixels = 3.125f;
  EXPECT_FALSE(index::testNode(s, 0.25f, p).refine);
}

// r with children r0 and r7; r0 with child r00.
index::Octree smallTree() {
  index::Octree t;
  const auto node = [&](const char* name, uint8_t mask, uint64_t count) {
    index::OctreeNode n;
    n.name = name;
    n.level = int(n.name.size()) - 1;
    n.childMask = mask;
    n.type = mask ? index::NodeType::Normal : index::NodeType::Leaf;
    n.count = count;
    t.nodes.push_back(n);
  };
  node("r", 0b10000001, 100);
  node("r0", 0b00000001, 50);
  node("r7", 0, 60);
  node("r00", 0, 40);
  index::sortBreadthFirst(t.nodes);
  return t;
}

// Tests by hand: each node kept or culled, refined or not, its size on screen.
std::vector<index::NodeTest> tests(std::initializer_list<index::NodeTest> l) {
  return std::vector<index::NodeTest>(l);
}

TEST(NodeSelect, ChildrenOnlyUnderDrawnAndRefinedParents) {
  const index::Octree t = smallTree();
  const index::LodParams p = lookingAlongZ();
  const index::NodeTest kept{cpu::Verdict::Kept, true, 10};
  const index::NodeTest behind{cpu::Verdict::Behind, false, 0};
  // r0 behind: r00 passes its own test but is never visited.
  index::NodeSelection s = index::selectNodes(t, tests({kept, behind, kept, kept}), p);
  EXPECT_EQ(s.verdicts, (std::vector<NodeVerdict>{NodeVerdict::Drawn, NodeVerdict::Culled,
                                                  NodeVerdict::Drawn, NodeVerdict::Unvisited}));
  EXPECT_EQ(s.points, 160u);
  // The root fine enough: its children are coarser detail than needed, and not drawn.
  const index::NodeTest fine{cpu::Verdict::Kept, false, 0.5f};
  s = index::selectNodes(t, tests({fine, kept, kept, kept}), p);
  EXPECT_EQ(s.verdicts, (std::vector<NodeVerdict>{NodeVerdict::Drawn, NodeVerdict::Coarser,
                                                  NodeVerdict::Coarser, NodeVerdict::Unvisited}));
  EXPECT_EQ(s.drawn, (std::vector<uint32_t>{0}));
  // The root culled: nothing.
  s = index::selectNodes(t, tests({behind, kept, kept, kept}), p);
  EXPECT_TRUE(s.drawn.empty());
  EXPECT_EQ(s.verdicts[0], NodeVerdict::Culled);
}

TEST(NodeSelect, PointBudgetTakesTheLargestOnScreenFirstAndStops) {
  const index::Octree t = smallTree();  // r 100, r0 50, r7 60, r00 40
  index::LodParams p = lookingAlongZ();
  // r7 larger on screen than r0.
  const auto all = tests({{cpu::Verdict::Kept, true, 40},
                          {cpu::Verdict::Kept, true, 10},
                          {cpu::Verdict::Kept, true, 20},
                          {cpu::Verdict::Kept, true, 5}});
  p.pointBudget = 160;  // r + r7 exactly
  index::NodeSelection s = index::selectNodes(t, all, p);
  EXPECT_EQ(s.drawn, (std::vector<uint32_t>{0, 2}));
  EXPECT_EQ(s.points, 160u);
  EXPECT_EQ(s.verdicts[1], NodeVerdict::OverBudget);
  EXPECT_EQ(s.verdicts[3], NodeVerdict::Unvisited);
  // One point less: r7 does not fit, and the selection ends there (r0 would fit, and is not
  // taken: Potree's rule, so a budget never skips a larger node for a smaller).
  p.pointBudget = 159;
  s = index::selectNodes(t, all, p);
  EXPECT_EQ(s.drawn, (std::vector<uint32_t>{0}));
  EXPECT_EQ(s.verdicts[2], NodeVerdict::OverBudget);
  EXPECT_EQ(s.verdicts[1], NodeVerdict::OverBudget);
  p.pointBudget = 0;  // none
  EXPECT_EQ(index::selectNodes(t, all, p).points, 250u);
}

TEST(NodeSelect, SpheresMapTheIndexAxesIntoTheWorld) {
  index::Octree t;
  t.axes = scene::FileAxes{2, 1, true, "the index's"};
  index::OctreeNode n;
  n.box = index::Box{glm::dvec3(1000, 2000, 3000), glm::dvec3(1002, 2004, 3006)};
  t.nodes.push_back(n);
  t.spacing = 0.5;
  t.nodes.push_back(n);
  t.nodes[1].level = 3;
  // Centre (1001, 2002, 3003) in the index's z-up coordinates is the world's (x, z, y).
  const std::vector<glm::vec4> s = index::nodeSpheres(t, glm::dvec3(1000, 3000, 2000));
  EXPECT_EQ(glm::vec3(s[0]), glm::vec3(1, 3, 2));
  EXPECT_GE(double(s[0].w), std::sqrt(4.0 + 16 + 36) / 2);
  EXPECT_LT(double(s[0].w), std::sqrt(4.0 + 16 + 36) / 2 + 1e-6);
  EXPECT_EQ(index::nodeSpacings(t), (std::vector<float>{0.5f, 0.0625f}));
}

TEST(NodeCache, LeastRecentlyUsedLeavesFirst) {
  std::vector<size_t> loaded;
  const auto load = [&](size_t i) {
    loaded.push_back(i);
    return std::vector<index::IndexPoint>(i == 9 ? 30 : 10);
  };
  index::NodeCache cache(2 * 10 * sizeof(index::IndexPoint), load);  // two nodes of 10
  const index::NodePoints first = cache.get(0);
  cache.get(1);
  cache.get(0);  // a hit: 0 is now the most recent
  cache.get(2);  // over the budget: 1, the least recently used, goes
  EXPECT_TRUE(cache.resident(0));
  EXPECT_FALSE(cache.resident(1));
  EXPECT_TRUE(cache.resident(2));
  EXPECT_EQ(loaded, (std::vector<size_t>{0, 1, 2}));
  EXPECT_EQ(cache.stats().hits, 1u);
  EXPECT_EQ(cache.stats().evictions, 1u);
  EXPECT_EQ(cache.stats().residentBytes, 20 * sizeof(index::IndexPoint));
  // A node larger than the whole budget: handed out, not kept, nothing evicted for it.
  EXPECT_EQ(cache.get(9)->size(), 30u);
  EXPECT_FALSE(cache.resident(9));
  EXPECT_TRUE(cache.resident(0) && cache.resident(2));
  cache.get(1);
  cache.get(3);  // 0 and 2 go; `first` stays valid in the hand that holds it
  EXPECT_FALSE(cache.resident(0));
  EXPECT_EQ(first->size(), 10u);
}

}  // namespace
}  // namespace lookout::test

#include "index/node_select.h"

#include "cpu/cull_objects.h"
#include "index/index_axes.h"

#include <cmath>
#include <limits>
#include <queue>
#include <unordered_map>

namespace lookout::index {

NodeTest testNode(const glm::vec4& sphere, float spacing, const LodParams& p) {
  NodeTest r;
  r.verdict = cpu::classifyObject(sphere, p.cull);
  if (r.verdict != cpu::Verdict::Kept) return r;
  const float d = cpu::objectDistance(sphere, p.cull.eye, p.cull.Out);
  const float nearest = d - sphere.w;
  if (nearest > 0.0f) {
    const float span = spacing * p.focalPixels;
    r.pixels = span / nearest;
    r.refine = span > p.lodPixels * nearest;  // spacing * focal / nearest > lodPixels, no division
  } else {
    r.pixels = std::numeric_limits<float>::infinity();  // the sphere reaches the eye's plane
    r.refine = true;
  }
  return r;
}

std::vector<glm::vec4> nodeSpheres(const Octree& t, const glm::dvec3& origin) {
  std::vector<glm::vec4> out;
  out.reserve(t.nodes.size());
  for (const OctreeNode& n : t.nodes) {
    const glm::dvec3 c = scene::toWorld(t.axes, (n.box.min + n.box.max) * 0.5) - origin;
    const double r = glm::length(n.box.max - n.box.min) * 0.5;
    float rf = float(r);
    if (double(rf) < r) rf = std::nextafter(rf, std::numeric_limits<float>::infinity());
    out.emplace_back(glm::vec3(c), rf);
  }
  return out;
}

std::vector<float> nodeSpacings(const Octree& t) {
  std::vector<float> out;
  out.reserve(t.nodes.size());
  for (const OctreeNode& n : t.nodes) out.push_back(float(std::ldexp(t.spacing, -n.level)));
  return out;
}

NodeSelection selectNodes(const Octree& t, const std::vector<NodeTest>& tests, const LodParams& p) {
  NodeSelection s;
  s.verdicts.assign(t.nodes.size(), NodeVerdict::Unvisited);
  if (t.nodes.empty()) return s;
  std::unordered_map<std::string, uint32_t> byName;
  for (uint32_t i = 0; i < t.nodes.size(); ++i) byName.emplace(t.nodes[i].name, i);
  // Largest on screen first; equal sizes by index.
  const auto later = [&](uint32_t a, uint32_t b) {
    return tests[a].pixels != tests[b].pixels ? tests[a].pixels < tests[b].pixels : a > b;
  };
  std::priority_queue<uint32_t, std::vector<uint32_t>, decltype(later)> queue(later);
  const auto offer = [&](uint32_t i) {
    if (tests[i].verdict != cpu::Verdict::Kept) {
      s.verdicts[i] = NodeVerdict::Culled;
      return;
    }
    queue.push(i);
  };
  offer(0);
  bool spent = false;
  while (!queue.empty()) {
    const uint32_t i = queue.top();
    queue.pop();
    const OctreeNode& n = t.nodes[i];
    if (spent || (p.pointBudget && s.points + n.count > p.pointBudget)) {
      spent = true;  // Potree stops at the first node that does not fit
      s.verdicts[i] = NodeVerdict::OverBudget;
      continue;
    }
    s.verdicts[i] = NodeVerdict::Drawn;
    s.drawn.push_back(i);
    s.points += n.count;
    for (int c = 0; c < 8; ++c) {
      if (!(n.childMask >> c & 1)) continue;
      const auto child = byName.find(n.name + char('0' + c));
      if (child == byName.end()) continue;
      if (tests[i].refine)
        offer(child->second);
      else
        s.verdicts[child->second] = NodeVerdict::Coarser;
    }
  }
  return s;
}

}  // namespace lookout::index

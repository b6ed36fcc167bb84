#include "app/verify/verify_index.h"

#include "app/render/index_scene.h"
#include "app/render/scene_view.h"
#include "cpu/cull.h"
#include "cpu/verdict.h"
#include "gpu/cull_params.h"
#include "gpu/node_tests.h"
#include "gpu/renderer.h"
#include "index/node_select.h"

#include <bit>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

namespace lookout::app {

namespace {

constexpr int kRandomCameras = 24;
constexpr float kLodPixels = 2.0f;  // render's default
constexpr double kImageHeight = 1080.0;

struct Case {
  Camera camera;
  CullSettings cull;
  uint64_t budget = 0;
  std::string what;
};

bool same(const index::NodeTest& a, const index::NodeTest& b) {
  return a.verdict == b.verdict && a.refine == b.refine &&
         std::bit_cast<uint32_t>(a.pixels) == std::bit_cast<uint32_t>(b.pixels);
}

std::string describe(const index::NodeTest& t) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%s, refine %d, pixels %.9g", cpu::verdictName(t.verdict),
                int(t.refine), double(t.pixels));
  return buf;
}

// Eyes from a fifth of the index's radius to three radii out, looking at a point inside it.
std::vector<Case> randomCases(const IndexScene& index, uint32_t seed) {
  const index::Octree& t = index.index().tree;
  std::vector<Case> cases;
  if (index.spheres().empty()) return cases;
  const glm::vec4 root = index.spheres()[0];
  const glm::dvec3 centre(root);
  const double radius = std::max(double(root.w), 1e-3);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), reach(0.2, 3.0);
  for (int i = 0; cases.size() < size_t(kRandomCameras); ++i) {
    const glm::dvec3 dir(unit(rng), unit(rng), unit(rng));
    if (glm::length(dir) < 1e-3) continue;
    const glm::dvec3 eye = centre + glm::normalize(dir) * radius * reach(rng);
    const glm::dvec3 target = centre + glm::dvec3(unit(rng), unit(rng), unit(rng)) * radius * 0.5;
    Case c;
    try {
      c.camera = makeCamera(eye, target);
    } catch (const std::exception&) {
      continue;  // Out along World Up: the article's degenerate look-at
    }
    c.cull.mode = i % 2 ? CullMode::Frustum : CullMode::Behind;
    c.cull.far = float(radius * 8.0);
    c.budget = i % 3 == 2 ? t.totalPoints / 4 : 0;
    c.what = "random camera " + std::to_string(cases.size() + 1);
    cases.push_back(c);
  }
  return cases;
}

index::LodParams lodParams(const Case& c) {
  index::LodParams p;
  p.cull = gpu::objectCullParams(gpu::makeObjectCameraParams(c.camera, c.cull));
  p.focalPixels = float(kImageHeight / (2.0 * std::tan(c.cull.fovY / 2.0)));
  p.lodPixels = kLodPixels;
  p.pointBudget = c.budget;
  return p;
}

// The first difference in `c`, or "".
std::string compareCase(const IndexScene& index, gpu::Renderer& renderer, const gpu::Nodes& nodes,
                        const Case& c, uint64_t& drawn) {
  const index::LodParams p = lodParams(c);
  const std::vector<index::NodeTest> gpuTests = gpu::gpuNodeTests(renderer, nodes, p);
  const std::vector<index::NodeTest> cpuTests = cpuNodeTests(index.spheres(), index.spacings(), p);
  const index::Octree& t = index.index().tree;
  for (size_t i = 0; i < cpuTests.size(); ++i)
    if (!same(gpuTests[i], cpuTests[i]))
      return c.what + ": node " + t.nodes[i].name + ": GPU " + describe(gpuTests[i]) + ", CPU " +
             describe(cpuTests[i]);
  const index::NodeSelection g = index::selectNodes(t, gpuTests, p);
  const index::NodeSelection r = index::selectNodes(t, cpuTests, p);
  if (g.drawn != r.drawn || g.verdicts != r.verdicts || g.points != r.points)
    return c.what + ": the tree walk differs (" + std::to_string(g.drawn.size()) +
           " nodes drawn on the GPU's tests, " + std::to_string(r.drawn.size()) + " on the CPU's)";
  drawn += r.drawn.size();
  return "";
}

// Then the points render's camera draws, as verify compares any points: the GPU cull's
// survivors against cpu::cullPoints, the kept indices in order and each coordinate within
// kSurvivorTolerance x (1 + |v|).
std::string comparePoints(IndexScene& index, gpu::Renderer& renderer, const gpu::Nodes& nodes,
                          gpu::Points& points, const Camera& camera, const CullSettings& cull,
                          const gpu::ViewSettings& view, scene::SceneSource& source,
                          uint64_t& kept) {
  index.attach(source.scene);
  const FrameInputs in = frameInputs(camera, cull, view, ObserverMode::None, source);
  index.prepare(in, renderer, nodes, points);
  gpu::CullOutput gpu;
  renderer.run({.points = &points, .cull = in.cull, .survivors = &gpu});
  const cpu::CullResult ref = cpu::cullPoints(source.scene.points, in.cull);
  kept = ref.keptIndices.size();
  if (gpu.indices != ref.keptIndices)
    return "render's camera: the drawn points' cull keeps " + std::to_string(gpu.indices.size()) +
           " on the GPU, " + std::to_string(ref.keptIndices.size()) +
           " on the CPU (or in another order)";
  for (size_t i = 0; i < gpu.indices.size(); ++i)
    for (int k = 0; k < 4; ++k)
      if (std::abs(double(gpu.survivors[i][k]) - double(ref.survivors[i][k])) >
          kSurvivorTolerance * (1.0 + std::abs(double(ref.survivors[i][k]))))
        return "render's camera: survivor " + std::to_string(i) + " (point " +
               std::to_string(gpu.indices[i]) + ") differs beyond the tolerance";
  return "";
}

}  // namespace

int verifyIndex(const std::string& scene, uint32_t seed, const CameraSetup& cam,
                const CullSettings& cull, const DeviceArgs& device) {
  IndexScene index(scene, IndexRenderArgs{});
  scene::SceneSource source = index.source("");
  gpu::ViewSettings view;
  const Camera camera = prepareSceneView(source, SceneViewArgs{}, cam, view);
  std::vector<Case> cases{{camera, cull, 0, "render's camera"}};
  for (Case& c : randomCases(index, seed)) cases.push_back(std::move(c));
  gpu::Context ctx(contextOptions(device));
  gpu::Renderer renderer(ctx);
  const gpu::Nodes nodes(ctx, index.spheres(), index.spacings());
  uint64_t drawn = 0;
  std::string first;
  for (const Case& c : cases) {
    first = compareCase(index, renderer, nodes, c, drawn);
    if (!first.empty()) break;
  }
  uint64_t kept = 0;
  gpu::Points points(ctx);
  if (first.empty())
    first = comparePoints(index, renderer, nodes, points, camera, cull, view, source, kept);
  std::printf("verify  index %s: %zu nodes, depth %d, %" PRIu64
              " points; %zu cameras (render's, then random, seed %u), device %s\n",
              scene.c_str(), index.spheres().size(), index.index().tree.depth,
              index.index().tree.totalPoints, cases.size(), seed, ctx.info().name.c_str());
  if (first.empty())
    std::printf(
        "result  MATCH: every node's verdict, refine and pixels bit for bit, and the same %" PRIu64
        " nodes drawn in all; from render's camera, the %" PRIu64
        " points of its %zu nodes culled alike (%" PRIu64 " kept)\n",
        drawn, index.selection().points, index.selection().drawn.size(), kept);
  else
    std::printf("result  MISMATCH: %s\n", first.c_str());
  return validationExitCode(ctx, first.empty() ? 0 : 1);
}

}  // namespace lookout::app

// The node cull on the GPU (gpu/node_cull_pass.h, gpu/node_tests.h) against the CPU reference
// (index::testNode): verdict, refine and the pixels' bits equal for every node, on random
// cameras in both cull modes, with spheres straddling the plane, spheres built on the host to
// sit exactly at d == t - r (and one float either side), spacings on the LOD limit
// (spacing * focal == lodPixels * (d - r), give or take a float), spheres reaching the eye's plane
// (nearest <= 0, exactly 0 too) and NaN/Inf; then index::selectNodes on the GPU's tests equals
// it on the CPU's, over an octree built in memory.
#include "cpu/cull_objects.h"
#include "gpu/cull_params.h"
#include "gpu/node_tests.h"
#include "index/node_select.h"
#include "index/octree_build.h"
#include "math/camera.h"
#include "scene/point_reader.h"
#include "support/gpu_fixture.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <sstream>
#include <string>

namespace lookout::test {
namespace {

class NodeCull : public GpuTest {};

uint32_t bits(float f) {
  uint32_t u;
  std::memcpy(&u, &f, sizeof(u));
  return u;
}

// The frame's LodParams for a camera, as the render side makes them: the objects' cull of the
// settings and the focal length of a 64-pixel-high image.
index::LodParams lodParams(const Camera& cam, const CullSettings& settings, float lodPixels) {
  index::LodParams p;
  p.cull = gpu::objectCullParams(gpu::makeObjectCameraParams(cam, settings));
  p.focalPixels = float(64.0 / (2.0 * std::tan(settings.fovY / 2)));
  p.lodPixels = lodPixels;
  return p;
}

// The first node whose GPU test differs from testNode's, or -1; `what` says how.
int64_t firstDifference(const std::vector<glm::vec4>& spheres, const std::vector<float>& spacings,
                        const std::vector<index::NodeTest>& gpu, const index::LodParams& p,
                        std::string& what) {
  if (gpu.size() != spheres.size()) {
    what = std::to_string(gpu.size()) + " tests for " + std::to_string(spheres.size()) + " nodes";
    return 0;
  }
  for (size_t i = 0; i < spheres.size(); ++i) {
    const index::NodeTest cpu = index::testNode(spheres[i], spacings[i], p);
    if (cpu.verdict != gpu[i].verdict || cpu.refine != gpu[i].refine ||
        bits(cpu.pixels) != bits(gpu[i].pixels)) {
      std::ostringstream s;
      s << "node " << i << " sphere (" << spheres[i].x << ", " << spheres[i].y << ", "
        << spheres[i].z << ", " << spheres[i].w << "): cpu verdict " << uint32_t(cpu.verdict)
        << " refine " << cpu.refine << " pixels " << cpu.pixels << " / gpu "
        << uint32_t(gpu[i].verdict) << " " << gpu[i].refine << " " << gpu[i].pixels;
      what = s.str();
      return int64_t(i);
    }
  }
  return -1;
}

// The radius r that makes t - r equal the float d = (c - eye).Out exactly, searched from the
// double t - d one float at a time; 0 if none within a few floats (the caller picks another c).
float radiusOnTheLimit(const glm::vec4& c, const gpu::ObjectCullParams& p) {
  const float d = cpu::objectDistance(c, p.eye, p.Out);
  const float t = p.Out.w;
  float r = float(double(t) - double(d));
  for (int k = 0; k < 8 && t - r != d; ++k)
    r = std::nextafter(r, t - r > d ? std::numeric_limits<float>::infinity() : 0.0f);
  return t - r == d && r > 0 ? r : 0.0f;
}

// The next radius from r toward `to` whose t - r differs from t - r's (a float more radius can
// round to the same t - r when r's floats are finer than d's).
float nextLimit(float r, float t, float to) {
  float next = std::nextafter(r, to);
  while (t - next == t - r) next = std::nextafter(next, to);
  return next;
}

// Spheres around the camera of every kind the tests must cover, with spacings from 1/2^0 to
// 1/2^12 of 4 (an octree's levels).
struct NodeSet {
  std::vector<glm::vec4> spheres;
  std::vector<float> spacings;
  size_t onTheLimit = 0, reachingTheEye = 0, onTheLodLimit = 0;
};

NodeSet makeNodes(uint32_t seed, const Camera& cam, const index::LodParams& p, size_t n) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const glm::dvec3 eye = cam.eye, o = out(cam.R), r = right(cam.R), up = lookout::up(cam.R);
  const double t = p.cull.Out.w;
  NodeSet s;
  while (s.spheres.size() < n) {
    const uint32_t kind = rng() % 100;
    const double radius = 0.05 + 2 * u(rng);
    const glm::dvec3 across = (u(rng) - 0.5) * 40 * r + (u(rng) - 0.5) * 40 * up;
    glm::vec4 sphere;
    if (kind < 15) {  // straddling the plane: d in (t - r, t + r)
      sphere = glm::vec4(glm::vec3(eye + (t + (2 * u(rng) - 1) * radius) * o + across), radius);
    } else if (kind < 30) {  // exactly on the limit d == t - r, or one float either side
      sphere = glm::vec4(glm::vec3(eye + (t - radius) * o + across), 0);
      sphere.w = radiusOnTheLimit(sphere, p.cull);
      if (sphere.w == 0) continue;
      if (kind % 3 == 1) sphere.w = nextLimit(sphere.w, float(t), 0.0f);
      if (kind % 3 == 2) sphere.w = nextLimit(sphere.w, float(t), 10.0f);
      ++s.onTheLimit;
    } else if (kind < 40) {  // kept but reaching the eye's plane: d - r <= 0, or exactly 0
      sphere = glm::vec4(glm::vec3(eye + u(rng) * radius * o + across), radius);
      if (kind % 2) {
        sphere.w = cpu::objectDistance(sphere, p.cull.eye, p.cull.Out);  // nearest == 0
        if (!(sphere.w > 0)) continue;
      }
      ++s.reachingTheEye;
    } else if (kind < 55) {  // in front, its spacing on the LOD limit or a float either side
      sphere = glm::vec4(glm::vec3(eye + (t + 1 + 30 * u(rng)) * o + across), radius);
      const float nearest = cpu::objectDistance(sphere, p.cull.eye, p.cull.Out) - sphere.w;
      float spacing = float(double(p.lodPixels) * double(nearest) / double(p.focalPixels));
      for (uint32_t step = rng() % 3; step > 0; --step)
        spacing = std::nextafter(spacing, step == 1 ? 0.0f : 10.0f);
      s.spheres.push_back(sphere);
      s.spacings.push_back(spacing);
      ++s.onTheLodLimit;
      continue;
    } else {  // anywhere in front, beside or behind
      sphere = glm::vec4(glm::vec3(eye + glm::dvec3(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5) *
                                             (kind < 70 ? 60.0 : 600.0)),
                         radius);
    }
    if (kind == 99)
      sphere[rng() % 4] = rng() % 2 ? std::numeric_limits<float>::quiet_NaN()
                                    : -std::numeric_limits<float>::infinity();
    s.spheres.push_back(sphere);
    s.spacings.push_back(std::ldexp(4.0f, -int(rng() % 13)));
  }
  return s;
}

Camera randomCamera(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-20.0, 20.0);
  for (;;) {
    const glm::dvec3 eye(u(rng), u(rng), u(rng)), target(u(rng), u(rng), u(rng));
    if (glm::length(target - eye) > 1) return makeCamera(eye, target);
  }
}

TEST_F(NodeCull, GpuTestsEqualTheCpuBitForBitOnRandomCameras) {
  gpu::Renderer renderer(ctx());
  std::mt19937 rng(22);
  size_t onTheLimit = 0, reachingTheEye = 0, onTheLodLimit = 0, kept = 0, refined = 0, culled = 0;
  for (int k = 0; k < 8; ++k) {
    const Camera cam = randomCamera(rng);
    CullSettings settings;
    settings.mode = k % 2 ? CullMode::Frustum : CullMode::Behind;
    settings.tolerance = k % 4 < 2 ? 0.0f : 0.75f;
    settings.far = 200;
    const index::LodParams p = lodParams(cam, settings, k % 3 ? 1.7f : 3.3f);
    const NodeSet nodes = makeNodes(100 + k, cam, p, 3000 + 37 * k);  // not a workgroup multiple
    const gpu::Nodes gpuNodes(ctx(), nodes.spheres, nodes.spacings);
    const std::vector<index::NodeTest> gpu = gpu::gpuNodeTests(renderer, gpuNodes, p);
    std::string what;
    EXPECT_EQ(firstDifference(nodes.spheres, nodes.spacings, gpu, p, what), -1)
        << "camera " << k << " (" << cullModeName(settings.mode) << "): " << what;
    onTheLimit += nodes.onTheLimit;
    reachingTheEye += nodes.reachingTheEye;
    onTheLodLimit += nodes.onTheLodLimit;
    for (const index::NodeTest& t : gpu) {
      kept += t.verdict == cpu::Verdict::Kept;
      culled += t.verdict != cpu::Verdict::Kept;
      refined += t.refine;
    }
  }
  // The edge cases were there, and both answers of each test came up.
  EXPECT_GT(onTheLimit, 1000u);
  EXPECT_GT(reachingTheEye, 1000u);
  EXPECT_GT(onTheLodLimit, 1000u);
  EXPECT_GT(kept, 2000u);
  EXPECT_GT(culled, 2000u);
  EXPECT_GT(refined, 500u);
  EXPECT_GT(kept - refined, 500u);
}

// Built on the host so that the float d equals t - r exactly: culled (d > t - r fails); the
// next larger radius that moves t - r kept, the next smaller culled; the GPU agrees on each.
TEST_F(NodeCull, SpheresExactlyOnTheLimitAndEitherSide) {
  gpu::Renderer renderer(ctx());
  const Camera cam = makeCamera({0.3, -1.7, 2.9}, {-4.1, 0.6, 7.3});
  for (const CullMode mode : {CullMode::Behind, CullMode::Frustum}) {
    const index::LodParams p = lodParams(cam, {mode, 0.5f}, 1.0f);
    std::vector<glm::vec4> spheres;
    const glm::dvec3 o = out(cam.R);
    for (int i = 0; spheres.size() < 3 * 64 + 3; ++i) {
      glm::vec4 s(glm::vec3(cam.eye + (0.5 - 0.01 * (1 + i % 50)) * o + 0.001 * i * right(cam.R)),
                  0);
      s.w = radiusOnTheLimit(s, p.cull);
      if (s.w == 0) continue;
      spheres.push_back(s);
      spheres.push_back(glm::vec4(glm::vec3(s), nextLimit(s.w, 0.5f, 10.0f)));
      spheres.push_back(glm::vec4(glm::vec3(s), nextLimit(s.w, 0.5f, 0.0f)));
    }
    const std::vector<float> spacings(spheres.size(), 0.01f);
    const gpu::Nodes nodes(ctx(), spheres, spacings);
    const std::vector<index::NodeTest> gpu = gpu::gpuNodeTests(renderer, nodes, p);
    ASSERT_EQ(gpu.size(), spheres.size());
    for (size_t i = 0; i < spheres.size(); i += 3) {
      const cpu::Verdict expected[3] = {cpu::Verdict::Behind, cpu::Verdict::Kept,
                                        cpu::Verdict::Behind};
      for (size_t j = 0; j < 3; ++j) {
        EXPECT_EQ(index::testNode(spheres[i + j], spacings[i], p).verdict, expected[j]) << i + j;
        EXPECT_EQ(gpu[i + j].verdict, expected[j]) << "node " << i + j << " " << cullModeName(mode);
      }
    }
  }
}

// Kept, and reaching the eye's plane (nearest = d - r <= 0, and exactly 0): refined, +Inf
// pixels, on both sides.
TEST_F(NodeCull, SpheresReachingTheEyesPlaneAreRefinedWithInfinitePixels) {
  gpu::Renderer renderer(ctx());
  const Camera cam = makeCamera({1, 2, 3}, {2, 1, 9});
  const index::LodParams p = lodParams(cam, {CullMode::Behind, 0.0f}, 1.0f);
  const glm::dvec3 o = out(cam.R);
  std::vector<glm::vec4> spheres = {glm::vec4(glm::vec3(cam.eye + 0.5 * o), 1.0f),
                                    glm::vec4(glm::vec3(cam.eye - 0.5 * o), 1.0f)};
  glm::vec4 zero(glm::vec3(cam.eye + 0.25 * o), 0);
  zero.w = cpu::objectDistance(zero, p.cull.eye, p.cull.Out);  // d - r == 0 exactly
  spheres.push_back(zero);
  spheres.push_back(glm::vec4(glm::vec3(zero), std::nextafter(zero.w, 0.0f)));  // nearest > 0
  const std::vector<float> spacings(spheres.size(), 1e-6f);
  const gpu::Nodes nodes(ctx(), spheres, spacings);
  const std::vector<index::NodeTest> gpu = gpu::gpuNodeTests(renderer, nodes, p);
  ASSERT_EQ(gpu.size(), 4u);
  const float inf = std::numeric_limits<float>::infinity();
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(gpu[i].verdict, cpu::Verdict::Kept) << i;
    EXPECT_TRUE(gpu[i].refine) << i;
    EXPECT_EQ(gpu[i].pixels, inf) << i;
  }
  // A hair in front of the eye's plane: finite, huge, and this spacing refines (1e-6 * 55 /
  // a few ulps of 0.25).
  EXPECT_LT(gpu[3].pixels, inf);
  EXPECT_GT(gpu[3].pixels, 1.0f);
  std::string what;
  EXPECT_EQ(firstDifference(spheres, spacings, gpu, p, what), -1) << what;
}

TEST_F(NodeCull, NoNodesIsAnEmptyFrame) {
  gpu::Renderer renderer(ctx());
  const gpu::Nodes nodes(ctx(), {}, {});
  const index::LodParams p = lodParams(makeCamera({0, 0, 0}, {0, 0, 1}), {}, 1.0f);
  EXPECT_TRUE(gpu::gpuNodeTests(renderer, nodes, p).empty());
  EXPECT_THROW(gpu::Nodes(ctx(), std::vector<glm::vec4>(2), std::vector<float>(1)),
               std::invalid_argument);
}

// An octree of a generated cloud, built in memory: the tree walk on the GPU's tests selects the
// same nodes as on the CPU's, for cameras inside and outside it, with and without a budget.
TEST_F(NodeCull, SelectionOnTheGpusTestsEqualsTheCpus) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::ostringstream text;
  text << "x y z\n";
  // Half spread over 40 x 30 x 2, half in eight clusters 0.3 wide: a tree several levels deep.
  for (int i = 0; i < 6000; ++i) {
    if (i % 2) {
      text << 40 * u(rng) << ' ' << 30 * u(rng) << ' ' << 2 * u(rng) << '\n';
    } else {
      const int c = i / 2 % 8;
      text << 5 * c + 0.3 * u(rng) << ' ' << 3 * c + 0.3 * u(rng) << ' ' << 0.3 * u(rng) << '\n';
    }
  }
  const std::string cloud = text.str();
  index::BuildOptions options;
  options.maxLeafPoints = 60;
  const index::Octree tree = index::buildOctree(
      [&] {
        return scene::PointReader::fromMemory(std::as_bytes(std::span(cloud.data(), cloud.size())),
                                              "cloud.txt", scene::PointFileFormat::Text);
      },
      options);
  ASSERT_GT(tree.nodes.size(), 20u);
  const glm::dvec3 origin(20, 1, -15);
  const std::vector<glm::vec4> spheres = index::nodeSpheres(tree, origin);
  const std::vector<float> spacings = index::nodeSpacings(tree);
  gpu::Renderer renderer(ctx());
  const gpu::Nodes nodes(ctx(), spheres, spacings);
  size_t drawnTotal = 0, partial = 0;
  for (int k = 0; k < 8; ++k) {
    // The cloud spans x 0..40 and y 0..30 (world x, -z) around the origin's (20, -15).
    const glm::dvec3 eye(u(rng) * 60 - 30, 1 + u(rng) * 20, u(rng) * 50 - 25);
    const glm::dvec3 target(u(rng) * 40 - 20, 0, u(rng) * 30 - 15);
    CullSettings settings;
    settings.mode = k % 2 ? CullMode::Frustum : CullMode::Behind;
    index::LodParams p = lodParams(makeCamera(eye, target), settings, k % 4 < 2 ? 1.0f : 8.0f);
    p.pointBudget = k % 3 == 0 ? 1500 : 0;
    const std::vector<index::NodeTest> gpu = gpu::gpuNodeTests(renderer, nodes, p);
    std::string what;
    ASSERT_EQ(firstDifference(spheres, spacings, gpu, p, what), -1) << what;
    std::vector<index::NodeTest> cpu;
    for (size_t i = 0; i < spheres.size(); ++i)
      cpu.push_back(index::testNode(spheres[i], spacings[i], p));
    const index::NodeSelection a = index::selectNodes(tree, gpu, p);
    const index::NodeSelection b = index::selectNodes(tree, cpu, p);
    EXPECT_EQ(a.verdicts, b.verdicts) << "camera " << k;
    EXPECT_EQ(a.drawn, b.drawn) << "camera " << k;
    EXPECT_EQ(a.points, b.points) << "camera " << k;
    drawnTotal += a.drawn.size();
    partial += !a.drawn.empty() && a.drawn.size() < tree.nodes.size();
  }
  // Not every camera saw nothing or everything.
  EXPECT_GT(drawnTotal, 0u);
  EXPECT_GT(partial, 2u);
}

}  // namespace
}  // namespace lookout::test

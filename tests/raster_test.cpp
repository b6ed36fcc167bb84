// The compute rasterizer: its words equal the CPU reference's exactly (the cull's survivors
// through host/cpu/raster.cpp), in both kernels, and its image is the pipeline rasterizer's.
#include "cpu/raster.h"
#include "gpu/compute_raster.h"
#include "gpu/renderer.h"
#include "scene/default_scene.h"
#include "scene/meshes.h"
#include "support/gpu_fixture.h"
#include "support/image_compare.h"
#include "support/test_views.h"

#include <cmath>
#include <random>

namespace lookout::test {
namespace {

// A compute kernel in one work split: the device's, and the other one forced, so a CPU device
// also runs the split a GPU gets.
struct Rasterizer {
  gpu::RasterKind kind;
  gpu::RasterSplit split;
  const char* name;
};

class Raster : public GpuTest, public ::testing::WithParamInterface<Rasterizer> {
 protected:
  const Rasterizer& kind() const { return GetParam(); }
  bool available() {
    return kind().kind != gpu::RasterKind::Compute || ctx().features.int64Atomics;
  }
};

// Points in front of the camera: a ball around a point ahead, some on the near plane, some
// behind, NaN and Inf among them.
std::vector<glm::vec4> pointsAhead(const Camera& cam, size_t n, uint32_t seed, double spread) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const glm::dvec3 centre = cam.eye + 4.0 * out(cam.R);
  std::vector<glm::vec4> p(n);
  for (size_t i = 0; i < n; ++i) {
    const glm::dvec3 q = centre + spread * glm::dvec3(u(rng), u(rng), u(rng));
    p[i] = glm::vec4(glm::vec3(q), 1.0f);
  }
  if (n > 10) {
    p[3] = glm::vec4(NAN, 0, 0, 1);
    p[4] = glm::vec4(INFINITY, 1, 2, 1);
    p[5] = glm::vec4(glm::vec3(cam.eye + 0.05 * out(cam.R)), 1.0f);  // on the near plane
    p[6] = glm::vec4(glm::vec3(cam.eye - 2.0 * out(cam.R)), 1.0f);   // behind
  }
  return p;
}

// The GPU's words for one frame, checked against the CPU reference on the same survivors.
void expectWordsMatchReference(gpu::Context& ctx, const Rasterizer& kind,
                               const std::vector<glm::vec4>& points, const gpu::ViewSettings& v,
                               const gpu::CullParams& params) {
  gpu::Renderer renderer(ctx);
  gpu::Points uploaded(ctx);
  uploaded.set(points);
  renderer.run({.points = &uploaded,
                .cull = params,
                .view = v,
                .raster = kind.kind,
                .split = kind.split,
                .rasterWords = true});
  const std::vector<glm::uvec2> gpuWords(renderer.rasterWords().begin(),
                                         renderer.rasterWords().end());
  ASSERT_EQ(gpuWords.size(), size_t(v.width) * v.height);
  gpu::CullOutput out;
  renderer.run({.points = &uploaded, .cull = params, .survivors = &out});
  const std::vector<glm::uvec2> cpuWords = cpu::rasterize(referenceInput(ctx, out, v));
  size_t differ = 0, lit = 0, first = SIZE_MAX;
  for (size_t i = 0; i < cpuWords.size(); ++i) {
    if (cpuWords[i] != gpuWords[i]) {
      if (first == SIZE_MAX) first = i;
      ++differ;
    }
    lit += cpuWords[i].y != gpu::kRasterEmpty;
  }
  EXPECT_EQ(differ, 0u) << "of " << cpuWords.size() << " pixels; first at (" << first % v.width
                        << ", " << first / v.width << ")";
  EXPECT_GT(lit, 0u) << "nothing landed: the test would prove nothing";
}

// The pipeline's image against the compute rasterizer's: at most `budget` of the pixels may
// differ by more than 2 in a channel (a point within an ulp of a pixel edge may land on either
// side: the two projections round differently).
void expectSameImage(std::span<const uint8_t> pipeline, std::span<const uint8_t> compute,
                     const gpu::ViewSettings& v, double budget) {
  io::PngImage a{v.width, v.height, {compute.begin(), compute.end()}};
  io::PngImage b{v.width, v.height, {pipeline.begin(), pipeline.end()}};
  const uint64_t allowed = uint64_t(budget * v.width * v.height);
  const CompareResult r = compare(a, b, 2, allowed);
  EXPECT_TRUE(r.passed) << describe(r, 2, allowed);
}

TEST_P(Raster, SparseCloudMatchesTheCpuReference) {
  if (!available()) GTEST_FAIL() << "this device has no 64-bit atomics";
  const Camera cam = articleCamera();
  expectWordsMatchReference(ctx(), kind(), pointsAhead(cam, 3000, 1, 3.0),
                            rasterView(161, 97, 1.0f), gpu::makeCullParams(cam, 0.0f));
}

TEST_P(Raster, DenseCloudWithManyTiesMatchesTheCpuReference) {
  if (!available()) GTEST_FAIL() << "this device has no 64-bit atomics";
  const Camera cam = articleCamera();
  // Many points per pixel, and exact duplicates: equal depths that only the payload can order.
  std::vector<glm::vec4> p = pointsAhead(cam, 20000, 2, 0.3);
  for (size_t i = 0; i + 1 < p.size(); i += 7) p[i + 1] = p[i];
  expectWordsMatchReference(ctx(), kind(), p, rasterView(64, 48, 3.0f),
                            gpu::makeCullParams(cam, 0.0f));
}

TEST_P(Raster, PointsOnPixelEdgesAndLargeSizesMatchTheCpuReference) {
  if (!available()) GTEST_FAIL() << "this device has no 64-bit atomics";
  const Camera cam = articleCamera();
  const gpu::ViewSettings v = rasterView(40, 30, 1.0f);
  // View-space points projected exactly onto pixel corners and edges, at several depths.
  std::vector<glm::vec4> p;
  const double t = std::tan(v.fovYRadians / 2), aspect = double(v.width) / v.height;
  for (int row = 0; row <= 30; row += 3)
    for (int col = 0; col <= 40; col += 4) {
      const double z = 1.0 + 0.25 * ((row + col) % 5);
      const double x = (2.0 * col / v.width - 1.0) * z * t * aspect;
      const double y = (1.0 - 2.0 * row / v.height) * z * t;
      p.push_back(
          glm::vec4(glm::vec3(cam.eye + x * right(cam.R) + y * up(cam.R) + z * out(cam.R)), 1.0f));
    }
  for (const float size : {1.0f, 2.0f, 5.0f, 8.0f}) {
    gpu::ViewSettings sized = v;
    sized.pointSize = size;
    expectWordsMatchReference(ctx(), kind(), p, sized, gpu::makeCullParams(cam, 0.0f));
  }
}

TEST_P(Raster, OrthographicViewMatchesTheCpuReference) {
  if (!available()) GTEST_FAIL() << "this device has no 64-bit atomics";
  // --ortho: w = 1 for every point, the same near/far and side clipping; behind mode and
  // frustum mode's parallel sides.
  const Camera cam = articleCamera();
  gpu::ViewSettings v = rasterView(120, 80, 2.0f);
  v.orthoWidth = 5.0;
  const std::vector<glm::vec4> p = pointsAhead(cam, 5000, 9, 3.0);
  expectWordsMatchReference(ctx(), kind(), p, v, gpu::makeCullParams(cam, 0.0f));
  CullSettings frustum{CullMode::Frustum, 0.05f, 6.0f, v.fovYRadians, 1.5};
  frustum.orthoWidth = v.orthoWidth;
  expectWordsMatchReference(ctx(), kind(), p, v, gpu::makeCullParams(cam, frustum));
}

TEST_P(Raster, FrustumModeAndChunkSeamsMatchTheCpuReference) {
  if (!available()) GTEST_FAIL() << "this device has no 64-bit atomics";
  const Camera cam = articleCamera();
  const gpu::ViewSettings v = rasterView(96, 54, 2.0f);
  const std::vector<glm::vec4> points = pointsAhead(cam, 5000, 3, 4.0);
  const gpu::CullParams params = gpu::makeCullParams(
      cam, CullSettings{CullMode::Frustum, 0.05f, 6.0f, v.fovYRadians, 96.0 / 54.0});
  gpu::Renderer renderer(ctx());
  gpu::Points seams(ctx());
  gpu::CullLimits small = gpu::cullLimitsOf(ctx());
  small.maxBindingBytes = 3 * 128 * sizeof(glm::vec4);  // a chunk seam every 3 segments
  small.maxGroups = 2;
  seams.setLimits(small);
  seams.set(points);
  ASSERT_GT(seams.chunks().size(), 5u);
  gpu::FrameDesc frame = {.points = &seams,
                          .cull = params,
                          .view = v,
                          .raster = kind().kind,
                          .split = kind().split,
                          .rasterWords = true};
  renderer.run(frame);
  const std::vector<glm::uvec2> seamed(renderer.rasterWords().begin(),
                                       renderer.rasterWords().end());
  expectWordsMatchReference(ctx(), kind(), points, v, params);
  gpu::Renderer whole(ctx());
  gpu::Points all(ctx());
  all.set(points);
  frame.points = &all;
  whole.run(frame);
  EXPECT_TRUE(std::equal(seamed.begin(), seamed.end(), whole.rasterWords().begin()));
}

TEST_P(Raster, OnePixelSparseCloudLightsThePipelinesPixels) {
  if (!available()) GTEST_FAIL() << "this device has no 64-bit atomics";
  const Camera cam = articleCamera();
  const gpu::ViewSettings v = rasterView(201, 113, 1.0f);
  const std::vector<glm::vec4> points = pointsAhead(cam, 1500, 4, 3.0);
  gpu::Renderer renderer(ctx());
  gpu::Points uploaded(ctx());
  uploaded.set(points);
  gpu::FrameDesc frame = {.points = &uploaded, .cull = gpu::makeCullParams(cam, 0.0f), .view = v};
  renderer.run(frame);
  const std::vector<uint8_t> pipeline(renderer.pixels().begin(), renderer.pixels().end());
  frame.raster = kind().kind;
  frame.split = kind().split;
  renderer.run(frame);
  EXPECT_STREQ(renderer.rasterName(),
               kind().kind == gpu::RasterKind::Compute ? "compute" : "compute32");
  const std::span<const uint8_t> compute = renderer.pixels();
  // The same pixels lit, with the same colours.
  size_t differ = 0;
  for (size_t i = 0; i < pipeline.size(); ++i) {
    if (pipeline[i] != compute[i] && differ++ < 30)
      ADD_FAILURE() << "pixel " << (i / 4) % v.width << "," << (i / 4) / v.width << " ch " << i % 4
                    << ": pipeline " << int(pipeline[i]) << " compute " << int(compute[i]);
  }
  EXPECT_EQ(differ, 0u);
}

TEST_P(Raster, TheDefaultSceneLooksLikeThePipelines) {
  if (!available()) GTEST_FAIL() << "this device has no 64-bit atomics";
  const scene::PointScene scene = scene::makeLatticeScene();
  gpu::ViewSettings v = rasterView(320, 180, 2.0f);
  v.depthFar = 30;
  gpu::Renderer renderer(ctx());
  gpu::Points points(ctx());
  points.set(scene.points);
  gpu::FrameDesc frame = {
      .points = &points, .cull = gpu::makeCullParams(articleCamera(), 0.0f), .view = v};
  renderer.run(frame);
  const std::vector<uint8_t> pipeline(renderer.pixels().begin(), renderer.pixels().end());
  frame.raster = kind().kind;
  frame.split = kind().split;
  renderer.run(frame);
  expectSameImage(pipeline, renderer.pixels(), v, 0.002);
}

TEST_P(Raster, TiesResolveTheSameOnEveryRun) {
  if (!available()) GTEST_FAIL() << "this device has no 64-bit atomics";
  const Camera cam = articleCamera();
  std::vector<glm::vec4> p = pointsAhead(cam, 30000, 5, 0.2);
  for (size_t i = 0; i + 2 < p.size(); i += 3) p[i + 2] = p[i + 1] = p[i];
  gpu::Renderer renderer(ctx());
  gpu::Points points(ctx());
  points.set(p);
  const gpu::FrameDesc frame = {.points = &points,
                                .cull = gpu::makeCullParams(cam, 0.0f),
                                .view = rasterView(48, 32, 4.0f),
                                .raster = kind().kind,
                                .split = kind().split,
                                .rasterWords = true};
  renderer.run(frame);
  const std::vector<glm::uvec2> first(renderer.rasterWords().begin(), renderer.rasterWords().end());
  for (int run = 0; run < 3; ++run) {
    renderer.run(frame);
    EXPECT_TRUE(std::equal(first.begin(), first.end(), renderer.rasterWords().begin()));
  }
}

TEST_P(Raster, MeshesInFrontAndBehindShareTheDepthTest) {
  if (!available()) GTEST_FAIL() << "this device has no 64-bit atomics";
  const Camera cam = articleCamera();
  const gpu::ViewSettings v = rasterView(96, 64, 3.0f);
  const std::vector<glm::vec4> points = pointsAhead(cam, 4000, 6, 1.5);
  // A cube nearer than the cloud on the left, one farther on the right.
  const glm::dvec3 o = out(cam.R), r = right(cam.R);
  const std::vector<glm::vec4> spheres = {glm::vec4(glm::vec3(cam.eye + 2.0 * o - 1.2 * r), 0.5f),
                                          glm::vec4(glm::vec3(cam.eye + 7.0 * o + 1.2 * r), 0.8f)};
  const std::vector<uint32_t> ids = {scene::kMeshCube, scene::kMeshCube};
  const scene::MeshLibrary meshes = scene::makeMeshLibrary();
  gpu::Objects objects(ctx(), meshes);
  objects.set(spheres, ids);
  gpu::Renderer renderer(ctx());
  gpu::Points uploaded(ctx());
  uploaded.set(points);
  gpu::FrameDesc frame = {.points = &uploaded,
                          .objects = &objects,
                          .cull = gpu::makeCullParams(cam, 0.0f),
                          .objectCull = gpu::makeObjectCameraParams(cam, 0.0f),
                          .path = gpu::DrawPath::PerObjectFallback,
                          .view = v};
  std::vector<uint8_t> images[2];
  for (int k = 0; k < 2; ++k) {
    if (k == 1) {
      frame.raster = kind().kind;
      frame.split = kind().split;
    }
    EXPECT_EQ(renderer.run(frame).objects->stats.kept, 2u);
    images[k].assign(renderer.pixels().begin(), renderer.pixels().end());
  }
  expectSameImage(images[0], images[1], v, 0.002);
}

INSTANTIATE_TEST_SUITE_P(
    Kernels, Raster,
    ::testing::Values(
        Rasterizer{gpu::RasterKind::Compute, gpu::RasterSplit::SegmentPerInvocation, "compute"},
        Rasterizer{gpu::RasterKind::Compute32, gpu::RasterSplit::SegmentPerInvocation, "compute32"},
        Rasterizer{gpu::RasterKind::Compute, gpu::RasterSplit::SlotPerInvocation, "compute_slots"},
        Rasterizer{gpu::RasterKind::Compute32, gpu::RasterSplit::SlotPerInvocation,
                   "compute32_slots"}),
    [](const auto& p) { return std::string(p.param.name); });

}  // namespace
}  // namespace lookout::test

namespace lookout::test {
namespace {

// auto: the compute rasterizer where the device has it and there are points to draw; a frame
// with no points costs the pipeline nothing and the compute rasterizer a clear and a resolve.
using RasterChoice = GpuTest;

TEST_F(RasterChoice, AutoPicksComputeForPointsAndThePipelineForNone) {
  const gpu::ViewSettings v = rasterView(64, 48, 2.0f);
  gpu::Renderer renderer(ctx());
  gpu::Points points(ctx());
  const gpu::FrameDesc frame = {.points = &points,
                                .cull = gpu::makeCullParams(articleCamera(), 0.0f),
                                .view = v,
                                .raster = gpu::RasterKind::Auto};
  renderer.run(frame);
  EXPECT_STREQ(renderer.rasterName(), "pipeline");
  points.set(pointsAhead(articleCamera(), 500, 7, 2.0));
  const gpu::FrameResult f = renderer.run(frame);
  EXPECT_STREQ(f.raster, ctx().features.int64Atomics ? "compute" : "compute32");
}

}  // namespace
}  // namespace lookout::test

// The objects mode: the GPU's bounding-sphere cull (cull_objects.comp) against the CPU reference
// (host/cpu/cull_objects), its stable compaction, and the two draw paths, under validation.
#include "cpu/cull_objects.h"
#include "gpu/renderer.h"
#include "io/png_write.h"
#include "scene/meshes.h"
#include "support/gpu_fixture.h"

#include <glm/gtc/matrix_access.hpp>

#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <random>
#include <utility>

namespace lookout::test {
namespace {

using Objects = GpuTest;
using gpu::DrawIndexedCmd;
using gpu::DrawPath;

constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

bool sameBytes(const std::vector<DrawIndexedCmd>& a, const std::vector<DrawIndexedCmd>& b) {
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(DrawIndexedCmd)) == 0);
}

// A camera somewhere in the field, looking somewhere else in it: about half the field is behind.
Camera fieldCamera(uint32_t seed) {
  std::mt19937 rng(seed * 7919u + 13u);
  auto coord = [&] { return -8.0 + 16.0 * double(rng() >> 8) / 16777216.0; };
  for (;;) {
    const double ex = coord(), ey = coord(), ez = coord();
    const double tx = coord(), ty = coord(), tz = coord();
    const glm::dvec3 eye(ex, ey, ez), target(tx, ty, tz);
    if (glm::length(target - eye) > 0.5) return makeCamera(eye, target);
  }
}

// A camera at the origin looking down +z: Out = (0, 0, 1) and eye = 0 exactly, so d = c.z.
Camera axisCamera() {
  return makeCamera({0, 0, 0}, {0, 0, 1});
}

struct Fixture {
  scene::MeshLibrary meshes = scene::makeMeshLibrary();
  std::vector<gpu::MeshRange> ranges = gpu::meshRanges(meshes);
};

// Culls on the GPU and the CPU and checks that they agree exactly: the kept indices (in order),
// the stats, the draw count, and the commands byte for byte.
gpu::ObjectResult expectGpuMatchesCpu(gpu::Renderer& renderer, const gpu::Objects& objects,
                                      const Fixture& f, const scene::ObjectField& field,
                                      const gpu::ObjectCameraParams& params, DrawPath path) {
  std::vector<DrawIndexedCmd> gpuCmds;
  const gpu::ObjectResult frame =
      *renderer.run({.objects = &objects, .objectCull = params, .path = path, .commands = &gpuCmds})
           .objects;
  const cpu::ObjectCullResult ref = cpu::cullObjects(field.spheres, gpu::objectCullParams(params));
  EXPECT_EQ(frame.stats.objectsIn, ref.stats.objectsIn);
  EXPECT_EQ(frame.stats.kept, ref.stats.kept);
  EXPECT_EQ(frame.stats.culled, ref.stats.culled);
  EXPECT_EQ(frame.stats.nonFinite, ref.stats.nonFinite);
  EXPECT_EQ(frame.stats.behind, ref.stats.behind);
  EXPECT_EQ(frame.stats.beyondFar, ref.stats.beyondFar);
  EXPECT_EQ(frame.stats.outsideSides, ref.stats.outsideSides);
  EXPECT_EQ(
      frame.stats.nonFinite + frame.stats.behind + frame.stats.beyondFar + frame.stats.outsideSides,
      frame.stats.culled)
      << "every culled object has one reason";
  EXPECT_EQ(frame.drawCount, ref.stats.kept);
  const bool compact = path == DrawPath::IndirectCount;
  if (compact) {
    std::vector<uint32_t> gpuKept;
    for (const DrawIndexedCmd& c : gpuCmds) gpuKept.push_back(c.firstInstance);
    EXPECT_EQ(gpuKept, ref.keptIndices) << "kept objects differ (indices or order)";
  }
  const auto cpuCmds = cpu::objectCommands(ref, field.meshIds, f.ranges, compact);
  EXPECT_TRUE(sameBytes(gpuCmds, cpuCmds)) << "GPU commands differ from the CPU's";
  return frame;
}

size_t litCount(std::span<const uint8_t> rgba) {
  size_t n = 0;
  for (size_t i = 0; i < rgba.size(); i += 4)
    n += rgba[i] > 40 || rgba[i + 1] > 40 || rgba[i + 2] > 40;  // the clear colour is near black
  return n;
}

const uint8_t* pixelAt(std::span<const uint8_t> rgba, uint32_t width, uint32_t col, uint32_t row) {
  return rgba.data() + (size_t(row) * width + col) * 4;
}

gpu::ViewSettings smallView() {
  gpu::ViewSettings v;
  v.width = 161;  // odd sizes put the image centre on a pixel centre
  v.height = 121;
  v.depthNear = 0;
  v.depthFar = 30;
  return v;
}

// ---- CPU-side: the meshes and the field -----------------------------------------------------

TEST(Meshes, AreClosedUnitRadiusAndWoundOutward) {
  const scene::MeshLibrary lib = scene::makeMeshLibrary();
  ASSERT_EQ(lib.meshes.size(), size_t(scene::kMeshCount));
  for (const scene::Mesh& m : lib.meshes) {
    SCOPED_TRACE(m.name);
    ASSERT_EQ(m.indexCount % 3, 0u);
    ASSERT_LE(m.firstIndex + m.indexCount, lib.indices.size());
    std::map<std::pair<uint32_t, uint32_t>, int> edges;  // directed edge -> uses
    for (uint32_t k = m.firstIndex; k < m.firstIndex + m.indexCount; k += 3) {
      glm::vec3 v[3];
      for (int j = 0; j < 3; ++j) {
        const uint32_t local = lib.indices[k + j];
        ASSERT_LT(m.vertexOffset + local, lib.vertices.size());
        v[j] = glm::vec3(lib.vertices[m.vertexOffset + local]);
        EXPECT_NEAR(glm::length(v[j]), 1.0f, 1e-6f) << "vertex off the unit sphere";
        ++edges[{lib.indices[k + j], lib.indices[k + (j + 1) % 3]}];
      }
      EXPECT_GT(glm::dot(glm::cross(v[1] - v[0], v[2] - v[0]), v[0] + v[1] + v[2]), 0.0f)
          << "triangle at index " << k << " is wound inward";
    }
    // Closed and consistently wound: every directed edge once, and its reverse once.
    for (const auto& [edge, uses] : edges) {
      EXPECT_EQ(uses, 1);
      EXPECT_EQ(edges.count({edge.second, edge.first}), 1u);
    }
  }
}

TEST(Meshes, ObjectFieldIsDeterministicAndInRange) {
  scene::ObjectFieldOptions o;
  o.count = 5000;
  o.seed = 42;
  const scene::ObjectField a = scene::makeObjectField(o), b = scene::makeObjectField(o);
  ASSERT_EQ(a.spheres.size(), 5000u);
  EXPECT_EQ(std::memcmp(a.spheres.data(), b.spheres.data(), 5000 * sizeof(glm::vec4)), 0);
  EXPECT_EQ(a.meshIds, b.meshIds);
  for (size_t i = 0; i < a.spheres.size(); ++i) {
    EXPECT_LE(std::abs(a.spheres[i].x), o.extent);
    EXPECT_GE(a.spheres[i].w, o.minRadius);
    EXPECT_LT(a.spheres[i].w, o.maxRadius);
    EXPECT_LT(a.meshIds[i], o.meshCount);
  }
  o.seed = 43;
  EXPECT_NE(scene::makeObjectField(o).meshIds, a.meshIds);
}

// ---- the cull: GPU == CPU -------------------------------------------------------------------

TEST_F(Objects, KeptListMatchesCpuForSizesAroundTheTile) {
  // Around one invocation's run (16), the workgroup (64) and the tile (1024); the last size
  // reuses buffers made for more objects.
  const Fixture f;
  gpu::Objects objects(ctx(), f.meshes);
  gpu::Renderer renderer(ctx());
  for (uint32_t n :
       {0u, 1u, 15u, 16u, 17u, 63u, 64u, 65u, 1000u, 1023u, 1024u, 1025u, 4097u, 70000u, 65u}) {
    for (uint32_t seed : {1u, 2u, 3u}) {
      SCOPED_TRACE("n = " + std::to_string(n) + ", seed = " + std::to_string(seed));
      scene::ObjectFieldOptions o;
      o.count = n;
      o.seed = seed * 1000 + n;
      o.extent = 10;
      const scene::ObjectField field = scene::makeObjectField(o);
      objects.set(field.spheres, field.meshIds);
      const auto params = gpu::makeObjectCameraParams(fieldCamera(seed + n), 0.0f);
      const auto frame =
          expectGpuMatchesCpu(renderer, objects, f, field, params, DrawPath::IndirectCount);
      if (n >= 1000) {  // a camera inside the field keeps some and culls some
        EXPECT_GT(frame.stats.kept, 0u);
        EXPECT_GT(frame.stats.culled, 0u);
      }
    }
  }
}

TEST_F(Objects, KeptListMatchesCpuForManyCamerasAndTolerances) {
  const Fixture f;
  gpu::Objects objects(ctx(), f.meshes);
  gpu::Renderer renderer(ctx());
  scene::ObjectFieldOptions o;
  o.count = 20000;
  o.seed = 7;
  o.extent = 10;
  o.maxRadius = 3.0f;  // large spheres: many straddle the plane
  const scene::ObjectField field = scene::makeObjectField(o);
  objects.set(field.spheres, field.meshIds);
  for (uint32_t seed = 1; seed <= 10; ++seed) {
    const float t = float(seed % 4) * 1.5f;  // 0 (the article's test) and near distances
    SCOPED_TRACE("seed = " + std::to_string(seed) + ", t = " + std::to_string(t));
    expectGpuMatchesCpu(renderer, objects, f, field,
                        gpu::makeObjectCameraParams(fieldCamera(seed), t), DrawPath::IndirectCount);
  }
}

TEST_F(Objects, PerObjectCommandsMatchCpu) {
  // The fallback's commands: one per object, in input order, instanceCount 1 or 0.
  const Fixture f;
  gpu::Objects objects(ctx(), f.meshes);
  gpu::Renderer renderer(ctx());
  for (uint32_t n : {0u, 1u, 65u, 4097u}) {
    SCOPED_TRACE("n = " + std::to_string(n));
    scene::ObjectFieldOptions o;
    o.count = n;
    o.seed = n + 5;
    o.extent = 10;
    const scene::ObjectField field = scene::makeObjectField(o);
    objects.set(field.spheres, field.meshIds);
    expectGpuMatchesCpu(renderer, objects, f, field,
                        gpu::makeObjectCameraParams(fieldCamera(n), 0.5f),
                        DrawPath::PerObjectFallback);
  }
}

TEST_F(Objects, GridStrideCoversMoreTilesThanWorkgroups) {
  // 3 workgroups for 69 tiles of 1024: each group loops over its share (the path taken past
  // maxComputeWorkGroupCount[0] tiles).
  const Fixture f;
  gpu::ObjectOptions options;
  options.maxWorkGroups = 3;
  gpu::Objects objects(ctx(), f.meshes, options);
  gpu::Renderer renderer(ctx());
  scene::ObjectFieldOptions o;
  o.count = 70000;
  o.extent = 10;
  const scene::ObjectField field = scene::makeObjectField(o);
  objects.set(field.spheres, field.meshIds);
  const auto params = gpu::makeObjectCameraParams(fieldCamera(9), 0.0f);
  expectGpuMatchesCpu(renderer, objects, f, field, params, DrawPath::IndirectCount);
  expectGpuMatchesCpu(renderer, objects, f, field, params, DrawPath::PerObjectFallback);
}

// ---- the article's tolerance at its edges ---------------------------------------------------

// Culls hand-made spheres with the axis camera and returns the kept indices (GPU, checked
// against the CPU).
std::vector<uint32_t> keptByAxisCamera(gpu::Context& ctx, const std::vector<glm::vec4>& spheres,
                                       float t, gpu::ObjectStats* stats = nullptr) {
  const Fixture f;
  scene::ObjectField field;
  field.spheres = spheres;
  field.meshIds.assign(spheres.size(), scene::kMeshCube);
  gpu::Objects objects(ctx, f.meshes);
  gpu::Renderer renderer(ctx);
  objects.set(field.spheres, field.meshIds);
  const auto params = gpu::makeObjectCameraParams(axisCamera(), t);
  EXPECT_EQ(params.Out, glm::vec4(0, 0, 1, t));
  EXPECT_EQ(params.eye, glm::vec4(0, 0, 0, 1));
  std::vector<DrawIndexedCmd> cmds;
  const gpu::ObjectResult frame = *renderer
                                       .run({.objects = &objects,
                                             .objectCull = params,
                                             .path = DrawPath::IndirectCount,
                                             .commands = &cmds})
                                       .objects;
  expectGpuMatchesCpu(renderer, objects, f, field, params, DrawPath::IndirectCount);
  if (stats) *stats = frame.stats;
  std::vector<uint32_t> kept;
  for (const auto& c : cmds) kept.push_back(c.firstInstance);
  return kept;
}

TEST_F(Objects, SpheresStraddlingThePlaneAreKept) {
  // Centres behind the eye by less than their radius: part of the object may be in front.
  const std::vector<glm::vec4> spheres = {
      {0, 0, -1, 2}, {3, -1, -0.5f, 0.75f}, {0, 0, -1.999f, 2}, {-5, 5, -0.001f, 0.01f}};
  EXPECT_EQ(keptByAxisCamera(ctx(), spheres, 0.0f), (std::vector<uint32_t>{0, 1, 2, 3}));
}

TEST_F(Objects, CentreExactlyOneRadiusBehindIsCulled) {
  // d == t - r is culled (keep iff d > t - r); the next float above keeps it. All values exact.
  const float zAbove = std::nextafter(-2.0f, kInf), rAbove = std::nextafter(2.0f, kInf);
  const std::vector<glm::vec4> spheres = {
      {0, 0, -2, 2},       // d = -2 == 0 - 2: culled
      {1, 1, zAbove, 2},   // d just above -2: kept
      {0, 0, -2, rAbove},  // t - r just below -2: kept
      {7, -3, -2, 2},      // off-axis, same d: culled
  };
  EXPECT_EQ(keptByAxisCamera(ctx(), spheres, 0.0f), (std::vector<uint32_t>{1, 2}));
  // With a tolerance: t = 0.5, r = 2, d = -1.5 == t - r: culled; above: kept.
  const std::vector<glm::vec4> withT = {{0, 0, -1.5f, 2}, {0, 0, std::nextafter(-1.5f, kInf), 2}};
  EXPECT_EQ(keptByAxisCamera(ctx(), withT, 0.5f), (std::vector<uint32_t>{1}));
}

TEST_F(Objects, SpheresFullyBehindAreCulled) {
  const std::vector<glm::vec4> spheres = {
      {0, 0, -3, 2}, {5, 5, -10, 1}, {0, 0, -0.5f, 0}, {0, 0, 1, 0.25f}};
  gpu::ObjectStats stats{};
  EXPECT_EQ(keptByAxisCamera(ctx(), spheres, 0.0f, &stats), (std::vector<uint32_t>{3}));
  EXPECT_EQ(stats.culled, 3u);
  EXPECT_EQ(stats.nonFinite, 0u);
}

TEST_F(Objects, NonFiniteCentreOrRadiusIsCulledAndCounted) {
  // +Inf in z or in r would pass d > t - r on its own (d = +Inf, or t - r = -Inf).
  const std::vector<glm::vec4> spheres = {{0, 0, 5, 1},     {kNaN, 0, 5, 1}, {0, 0, kInf, 1},
                                          {0, -kInf, 5, 1}, {0, 0, 5, kNaN}, {0, 0, 5, kInf},
                                          {0, 0, 5, -kInf}, {0, 0, 6, 1}};
  gpu::ObjectStats stats{};
  EXPECT_EQ(keptByAxisCamera(ctx(), spheres, 0.0f, &stats), (std::vector<uint32_t>{0, 7}));
  EXPECT_EQ(stats.objectsIn, 8u);
  EXPECT_EQ(stats.kept, 2u);
  EXPECT_EQ(stats.culled, 6u);
  EXPECT_EQ(stats.nonFinite, 6u);
}

// ---- determinism ----------------------------------------------------------------------------

TEST_F(Objects, CommandsAreByteIdenticalAcrossRuns) {
  const Fixture f;
  scene::ObjectFieldOptions o;
  o.count = 70000;
  o.seed = 11;
  o.extent = 10;
  const scene::ObjectField field = scene::makeObjectField(o);
  const auto params = gpu::makeObjectCameraParams(fieldCamera(5), 0.0f);
  for (DrawPath path : {DrawPath::IndirectCount, DrawPath::PerObjectFallback}) {
    SCOPED_TRACE(gpu::drawPathName(path));
    std::vector<DrawIndexedCmd> first, second, third;
    {
      gpu::Objects objects(ctx(), f.meshes);
      gpu::Renderer renderer(ctx());
      objects.set(field.spheres, field.meshIds);
      gpu::FrameDesc frame = {.objects = &objects, .objectCull = params, .path = path};
      frame.commands = &first;
      renderer.run(frame);
      frame.commands = &second;
      renderer.run(frame);  // the same renderer, again
    }
    gpu::Objects objects(ctx(), f.meshes);  // and fresh ones
    gpu::Renderer other(ctx());
    objects.set(field.spheres, field.meshIds);
    other.run({.objects = &objects, .objectCull = params, .path = path, .commands = &third});
    ASSERT_FALSE(first.empty());
    EXPECT_TRUE(sameBytes(first, second));
    EXPECT_TRUE(sameBytes(first, third));
  }
}

// ---- the draw -------------------------------------------------------------------------------

struct Render {
  std::vector<uint8_t> pixels;
  gpu::ObjectResult frame;
};

Render renderField(gpu::Context& ctx, const scene::ObjectField& field, const Camera& cam,
                   const gpu::ViewSettings& view, DrawPath path,
                   const gpu::ObjectOptions& options = {}) {
  const scene::MeshLibrary meshes = scene::makeMeshLibrary();
  gpu::Objects objects(ctx, meshes, options);
  gpu::Renderer renderer(ctx);
  objects.set(field.spheres, field.meshIds);
  Render r;
  r.frame = *renderer
                 .run({.objects = &objects,
                       .objectCull = gpu::makeObjectCameraParams(cam, 0.0f),
                       .path = path,
                       .view = view})
                 .objects;
  r.pixels.assign(renderer.pixels().begin(), renderer.pixels().end());
  return r;
}

scene::ObjectField sceneField(size_t count) {
  scene::ObjectFieldOptions o;
  o.count = count;
  o.seed = 3;
  o.extent = 14;
  o.minRadius = 0.15f;
  o.maxRadius = 0.5f;
  return scene::makeObjectField(o);
}

Camera sceneCamera() {
  return makeCamera({0, 1, -4}, {2, 0, 6});
}

TEST_F(Objects, IndirectCountAndFallbackDrawTheSameImage) {
  const scene::ObjectField field = sceneField(3000);
  gpu::ViewSettings view = smallView();
  view.width = 480;
  view.height = 270;
  const Render a = renderField(ctx(), field, sceneCamera(), view, DrawPath::IndirectCount);
  const Render b = renderField(ctx(), field, sceneCamera(), view, DrawPath::PerObjectFallback);
  EXPECT_GT(a.frame.stats.culled, 0u);
  EXPECT_GT(a.frame.stats.kept, 0u);
  EXPECT_EQ(a.frame.drawCalls, 1u);  // lavapipe: one vkCmdDrawIndexedIndirectCount
  EXPECT_EQ(b.frame.drawCalls, 1u);  // and one multi-draw of 3000 commands
  ASSERT_EQ(a.pixels.size(), b.pixels.size());
  EXPECT_TRUE(a.pixels == b.pixels) << "the two draw paths drew different images";
  EXPECT_GT(litCount(a.pixels), a.pixels.size() / 4 / 10) << "expected objects in the image";
  io::writePng(std::string(LOOKOUT_TEST_OUT) + "/objects_scene.png", a.pixels, view.width,
               view.height);
}

TEST_F(Objects, FallbacksWithoutMultiDrawOrFirstInstanceDrawTheSameImage) {
  // The paths a device without multiDrawIndirect, or without drawIndirectFirstInstance, takes:
  // one call per object, the object's index in the command or in a push constant.
  const scene::ObjectField field = sceneField(800);
  const gpu::ViewSettings view = smallView();
  const Render ref = renderField(ctx(), field, sceneCamera(), view, DrawPath::IndirectCount);
  gpu::ObjectOptions noMulti;
  noMulti.useMultiDrawIndirect = false;
  gpu::ObjectOptions noFirst;
  noFirst.useFirstInstance = false;
  for (const auto& [name, options] : {std::pair{"no multiDrawIndirect", noMulti},
                                      std::pair{"no drawIndirectFirstInstance", noFirst}}) {
    SCOPED_TRACE(name);
    const Render r =
        renderField(ctx(), field, sceneCamera(), view, DrawPath::PerObjectFallback, options);
    EXPECT_EQ(r.frame.drawCalls, 800u);
    EXPECT_TRUE(r.pixels == ref.pixels) << "the fallback drew a different image";
  }
  EXPECT_GT(litCount(ref.pixels), 0u);
}

TEST_F(Objects, CallsSplitAtMaxDrawsPerCallDrawTheSameImage) {
  // maxDrawIndirectCount lowered to 100: 30 calls per path, each with its own GPU draw count.
  const scene::ObjectField field = sceneField(3000);
  const gpu::ViewSettings view = smallView();
  const Render ref = renderField(ctx(), field, sceneCamera(), view, DrawPath::IndirectCount);
  gpu::ObjectOptions split;
  split.maxDrawsPerCall = 100;
  for (DrawPath path : {DrawPath::IndirectCount, DrawPath::PerObjectFallback}) {
    SCOPED_TRACE(gpu::drawPathName(path));
    const Render r = renderField(ctx(), field, sceneCamera(), view, path, split);
    EXPECT_EQ(r.frame.drawCalls, 30u);
    EXPECT_EQ(r.frame.drawCount, ref.frame.drawCount);
    EXPECT_TRUE(r.pixels == ref.pixels) << "split calls drew a different image";
  }
}

TEST_F(Objects, ObjectStraightAheadLandsOnTheImageCentre) {
  // The article's camera (eye (-1,0,1) looking at (-2,0,2), pitched up 45 degrees) has the
  // verified point (-2, sqrt 2, 2) straight ahead: a small icosahedron there covers the centre
  // pixel, and the lit pixels are centred on it.
  Camera cam = makeCamera({-1, 0, 1}, {-2, 0, 2});
  pitch(cam, kPi / 4);
  scene::ObjectField field;
  field.spheres = {glm::vec4(-2.0f, std::sqrt(2.0f), 2.0f, 0.1f)};
  field.meshIds = {scene::kMeshIcosahedron};
  const gpu::ViewSettings view = smallView();
  const Render r = renderField(ctx(), field, cam, view, DrawPath::IndirectCount);
  EXPECT_EQ(r.frame.stats.kept, 1u);
  const uint8_t* centre = pixelAt(r.pixels, view.width, view.width / 2, view.height / 2);
  EXPECT_GT(int(centre[0]) + centre[1] + centre[2], 3 * 40) << "the centre pixel is not lit";
  // Icosahedron: violet, blue above green.
  EXPECT_GT(centre[2], centre[1]);
  // The sphere (r = 0.1 at distance 2) spans about 4 % of the height: the lit pixels sit around
  // the centre, symmetric within a pixel.
  int minCol = 1 << 30, maxCol = -1, minRow = 1 << 30, maxRow = -1;
  for (uint32_t row = 0; row < view.height; ++row)
    for (uint32_t col = 0; col < view.width; ++col) {
      const uint8_t* p = pixelAt(r.pixels, view.width, col, row);
      if (p[0] > 40 || p[1] > 40 || p[2] > 40) {
        minCol = std::min(minCol, int(col));
        maxCol = std::max(maxCol, int(col));
        minRow = std::min(minRow, int(row));
        maxRow = std::max(maxRow, int(row));
      }
    }
  ASSERT_GE(maxCol, 0);
  EXPECT_NEAR((minCol + maxCol) / 2.0, view.width / 2, 1.0);
  EXPECT_NEAR((minRow + maxRow) / 2.0, view.height / 2, 1.0);
  EXPECT_LT(maxRow - minRow, int(view.height / 8));
}

TEST_F(Objects, NearerObjectWinsTheDepthTest) {
  // Two objects on the Out axis: a small amber cube in front of a large violet icosahedron. The
  // cube's colour must be on the centre pixel in either input order.
  const Camera cam = axisCamera();
  const gpu::ViewSettings view = smallView();
  for (bool cubeFirst : {true, false}) {
    SCOPED_TRACE(cubeFirst ? "cube first" : "cube last");
    scene::ObjectField field;
    field.spheres = {glm::vec4(0, 0, 4, 0.5f), glm::vec4(0, 0, 10, 3.0f)};
    field.meshIds = {scene::kMeshCube, scene::kMeshIcosahedron};
    if (!cubeFirst) {
      std::swap(field.spheres[0], field.spheres[1]);
      std::swap(field.meshIds[0], field.meshIds[1]);
    }
    const Render r = renderField(ctx(), field, cam, view, DrawPath::IndirectCount);
    const uint8_t* centre = pixelAt(r.pixels, view.width, view.width / 2, view.height / 2);
    EXPECT_GT(centre[0], centre[2])
        << "expected the near cube's amber, got r=" << int(centre[0]) << " b=" << int(centre[2]);
  }
}

TEST_F(Objects, CameraInsideAMeshSeesItsBackFaces) {
  // From inside a closed mesh every triangle faces away: both sides are drawn (issue 18 s4: a
  // mesh seen from behind must not vanish), so the inside fills the view (the cull keeps the
  // object: d = 0 > 0 - r).
  scene::ObjectField field;
  field.spheres = {glm::vec4(0.2f, -0.1f, 0.3f, 5.0f)};
  field.meshIds = {scene::kMeshIcosahedron};
  const Render r = renderField(ctx(), field, axisCamera(), smallView(), DrawPath::IndirectCount);
  EXPECT_EQ(r.frame.stats.kept, 1u);
  EXPECT_GT(litCount(r.pixels), 0u) << "back faces were not drawn";
}

TEST_F(Objects, ZeroObjectsDrawNothing) {
  const Render r = renderField(ctx(), {}, axisCamera(), smallView(), DrawPath::IndirectCount);
  EXPECT_EQ(r.frame.stats.objectsIn, 0u);
  EXPECT_EQ(r.frame.drawCount, 0u);
  EXPECT_EQ(r.frame.drawCalls, 0u);
  EXPECT_EQ(litCount(r.pixels), 0u);
}

// ---- errors ---------------------------------------------------------------------------------

TEST_F(Objects, IndirectCountWithoutTheFeatureThrows) {
  const Fixture f;
  gpu::ObjectOptions options;
  options.useDrawIndirectCount = false;
  gpu::Objects objects(ctx(), f.meshes, options);
  gpu::Renderer renderer(ctx());
  EXPECT_FALSE(objects.supports(DrawPath::IndirectCount));
  EXPECT_TRUE(objects.supports(DrawPath::PerObjectFallback));
  const auto params = gpu::makeObjectCameraParams(axisCamera());
  try {
    renderer.run({.objects = &objects, .objectCull = params, .path = DrawPath::IndirectCount});
    ADD_FAILURE() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("drawIndirectCount"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("PerObjectFallback"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(renderer.run(
      {.objects = &objects, .objectCull = params, .path = DrawPath::PerObjectFallback}));
}

TEST_F(Objects, SetObjectsRejectsBadInput) {
  const Fixture f;
  gpu::Objects objects(ctx(), f.meshes);
  const std::vector<glm::vec4> spheres = {{0, 0, 1, 1}, {0, 0, 2, 1}};
  EXPECT_THROW(objects.set(spheres, std::vector<uint32_t>{0}), std::invalid_argument);
  EXPECT_THROW(objects.set(spheres, std::vector<uint32_t>{0, scene::kMeshCount}),
               std::invalid_argument);
  const std::vector<glm::vec4> negative = {{0, 0, 1, 1}, {0, 0, 2, -0.5f}};
  EXPECT_THROW(objects.set(negative, std::vector<uint32_t>{0, 0}), std::invalid_argument);
  EXPECT_NO_THROW(objects.set(spheres, std::vector<uint32_t>{0, 2}));
  EXPECT_EQ(objects.count(), 2u);
}

TEST_F(Objects, FrustumModeMatchesCpuOnEveryPath) {
  const Fixture f;
  gpu::Objects objects(ctx(), f.meshes);
  gpu::Renderer renderer(ctx());
  for (uint32_t seed : {1u, 2u, 3u}) {
    SCOPED_TRACE("seed = " + std::to_string(seed));
    scene::ObjectFieldOptions o;
    o.count = 20000;
    o.seed = seed;
    o.extent = 15;
    const scene::ObjectField field = scene::makeObjectField(o);
    objects.set(field.spheres, field.meshIds);
    const auto params = gpu::makeObjectCameraParams(
        fieldCamera(seed), CullSettings{CullMode::Frustum, 0.1f, 9.0f, 1.0, 1.5});
    for (DrawPath path : {DrawPath::IndirectCount, DrawPath::PerObjectFallback})
      expectGpuMatchesCpu(renderer, objects, f, field, params, path);
    // Frustum mode keeps a strict subset of what behind mode keeps, here.
    const auto frustum = cpu::cullObjects(field.spheres, gpu::objectCullParams(params));
    const auto behind = cpu::cullObjects(field.spheres, params.eye, params.Out);
    EXPECT_LT(frustum.stats.kept, behind.stats.kept);
    EXPECT_GT(frustum.stats.kept, 0u);
    // Each reason occurs here, and behind mode has only its own.
    EXPECT_GT(frustum.stats.behind, 0u);
    EXPECT_GT(frustum.stats.beyondFar, 0u);
    EXPECT_GT(frustum.stats.outsideSides, 0u);
    EXPECT_EQ(behind.stats.beyondFar + behind.stats.outsideSides, 0u);
  }
}

TEST_F(Objects, FrustumKeepsASphereUntilItIsWhollyOutside) {
  // Camera at the origin looking down +z, 90 degree field of view, aspect 1: the right side plane
  // is x = z (unit normal (-1, 0, 1)/sqrt 2). A sphere of radius 1 centred sqrt 2 outside it,
  // less a little, still touches the frustum; a little more and it is wholly outside. Far = 10:
  // a sphere at z = 10.5 with r = 1 reaches back inside; at z = 11.5 it does not.
  const Fixture f;
  gpu::Objects objects(ctx(), f.meshes);
  gpu::Renderer renderer(ctx());
  const Camera cam = makeCamera({0, 0, 0}, {0, 0, 1});
  const auto params =
      gpu::makeObjectCameraParams(cam, CullSettings{CullMode::Frustum, 0.0f, 10.0f, kPi / 2, 1.0});
  const float s2 = std::sqrt(2.0f);
  scene::ObjectField field;
  field.spheres = {{5.0f + s2 * 0.99f, 0, 5, 1},
                   {5.0f + s2 * 1.01f, 0, 5, 1},
                   {0, 0, 10.5f, 1},
                   {0, 0, 11.5f, 1},
                   {0, 0, 5, 1}};
  field.meshIds = {0, 0, 0, 0, 0};
  objects.set(field.spheres, field.meshIds);
  expectGpuMatchesCpu(renderer, objects, f, field, params, DrawPath::IndirectCount);
  const auto ref = cpu::cullObjects(field.spheres, gpu::objectCullParams(params));
  EXPECT_EQ(ref.keptIndices, std::vector<uint32_t>({0, 2, 4}));
  EXPECT_EQ(ref.stats.outsideSides, 1u);  // sphere 1
  EXPECT_EQ(ref.stats.beyondFar, 1u);     // sphere 3
  EXPECT_EQ(ref.stats.behind, 0u);
}

TEST_F(Objects, OrthoFrustumKeepsASphereUntilItIsWhollyOutsideTheBox) {
  // An orthographic view 8 wide and 4 high from the origin down +z: the right side is x = 4 at
  // every depth (n = -Right, c = 4). A sphere of radius 1 at x = 4.99 still touches the box, at
  // x = 5.01 it does not; the same at z = 50 (a perspective view's side would have moved).
  const Fixture f;
  gpu::Objects objects(ctx(), f.meshes);
  gpu::Renderer renderer(ctx());
  const Camera cam = makeCamera({0, 0, 0}, {0, 0, 1});
  CullSettings settings{CullMode::Frustum, 0.0f, 100.0f, kPi / 3, 2.0};
  settings.orthoWidth = 8.0;
  const auto params = gpu::makeObjectCameraParams(cam, settings);
  scene::ObjectField field;
  field.spheres = {
      {4.99f, 0, 5, 1}, {5.01f, 0, 5, 1}, {4.99f, 0, 50, 1}, {0, -3.01f, 50, 1}, {0, 2.99f, 3, 1}};
  field.meshIds = {0, 0, 0, 0, 0};
  objects.set(field.spheres, field.meshIds);
  expectGpuMatchesCpu(renderer, objects, f, field, params, DrawPath::IndirectCount);
  const auto ref = cpu::cullObjects(field.spheres, gpu::objectCullParams(params));
  EXPECT_EQ(ref.keptIndices, std::vector<uint32_t>({0, 2, 4}));
  EXPECT_EQ(ref.stats.outsideSides, 2u);
}

}  // namespace
}  // namespace lookout::test

// Image correctness (the issue "The headless renderer", section "Image correctness"):
// - golden images: a few small scenes compared with committed reference PNGs (tests/golden/)
//   with a per-channel tolerance and a budget of failing pixels. On a mismatch the test writes
//   NAME-actual.png and NAME-diff.png into the test build directory. A missing golden fails;
//   LOOKOUT_UPDATE_GOLDEN=1 writes the goldens instead (look at them before committing them).
// - the compute rasterizer (both kernels) on the same golden scenes, against the same goldens,
//   outside a band along the image's sides where the two rasterizers' rules differ
//   (GoldenCompute).
// - projection: points at the edges of the field of view land on the first and last rows and
//   columns, by the formula of docs/conventions.md, for a non-square image and a field of view
//   other than 60 degrees, with each rasterizer; the frustum cull keeps exactly the points
//   inside, as the CPU reference does.
// render_test.cpp covers the image centre, points inside the image and the Up/Right senses.
#include "cpu/cull.h"
#include "gpu/renderer.h"
#include "io/png_write.h"
#include "scene/default_scene.h"
#include "scene/meshes.h"
#include "support/article_camera.h"
#include "support/gpu_fixture.h"
#include "support/image_compare.h"
#include "support/test_data.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

namespace lookout::test {
namespace {

constexpr double kDegree = kPi / 180;

// ---- golden images ----------------------------------------------------------------------------

struct Tolerance {
  int perChannel;
  uint64_t maxFailingPixels;
};
// Measured on lavapipe (Mesa 22.3): every run gives the same bytes, with any LP_NUM_THREADS (the
// cull's output order is stable and the rasteriser deterministic), so the slack is only for
// another CPU or Mesa: 2 levels for a rounding step in the colour ramp or the sRGB encode (say
// FMA or not in the generated code), and 24 pixels (0.15% of 128x128) for a few points whose
// centres sit on a pixel boundary snapping to the neighbour. What a real change does: 1/4 degree
// of pitch fails 500-1300 pixels per scene, the colour ramp's far end 40 -> 41 fails 1900.
constexpr Tolerance kGoldenTolerance{2, 24};

struct GoldenPaths {
  std::string golden, actual, diff;
};
GoldenPaths goldenPaths(const std::string& goldenDir, const std::string& outDir,
                        const std::string& name) {
  return {goldenDir + "/" + name + ".png", outDir + "/" + name + "-actual.png",
          outDir + "/" + name + "-diff.png"};
}

// Compares the image with goldenDir/NAME.png. Returns "" when it matches (or when `update`, after
// writing the golden), else the failure message; on a failure the image is written to
// outDir/NAME-actual.png and, when the sizes agree, the diff to outDir/NAME-diff.png.
std::string checkGolden(const std::string& goldenDir, const std::string& outDir,
                        const std::string& name, const io::PngImage& actual, Tolerance tol,
                        bool update) {
  const GoldenPaths p = goldenPaths(goldenDir, outDir, name);
  std::filesystem::remove(p.actual);  // no stale outputs from an earlier failure
  std::filesystem::remove(p.diff);
  if (update) {
    io::writePng(p.golden, actual.rgba, actual.width, actual.height, {9});
    return "";
  }
  if (!std::filesystem::exists(p.golden)) {
    io::writePng(p.actual, actual.rgba, actual.width, actual.height);
    return "golden image " + p.golden + " is missing (this run's image: " + p.actual +
           "). To create it, run the test with LOOKOUT_UPDATE_GOLDEN=1, look at the image, and "
           "commit it.";
  }
  const io::PngImage golden = io::readPng(p.golden);
  const CompareResult r = compare(actual, golden, tol.perChannel, tol.maxFailingPixels);
  if (r.passed) return "";
  io::writePng(p.actual, actual.rgba, actual.width, actual.height);
  std::string message = name + " differs from " + p.golden + ": " +
                        describe(r, tol.perChannel, tol.maxFailingPixels) + ". Wrote " + p.actual;
  if (r.sameSize) {
    writeDiff(p.diff, actual, golden, tol.perChannel);
    message += " and " + p.diff + " (red: beyond the tolerance)";
  }
  return message + ". If the change is intended, rerun with LOOKOUT_UPDATE_GOLDEN=1 and commit.";
}

bool updatingGoldens() {
  const char* v = std::getenv("LOOKOUT_UPDATE_GOLDEN");
  return v != nullptr && std::string(v) == "1";
}

void expectMatchesGolden(const std::string& name, std::span<const uint8_t> rgba, uint32_t width,
                         uint32_t height, Tolerance tol = kGoldenTolerance) {
  const io::PngImage actual{width, height, {rgba.begin(), rgba.end()}};
  const bool update = updatingGoldens();
  const std::string failure =
      checkGolden(LOOKOUT_TEST_GOLDEN, LOOKOUT_TEST_OUT, name, actual, tol, update);
  if (!failure.empty()) ADD_FAILURE() << failure;
  if (update) std::printf("wrote golden image %s/%s.png\n", LOOKOUT_TEST_GOLDEN, name.c_str());
}

gpu::ViewSettings goldenView() {
  gpu::ViewSettings v;
  v.width = 128;
  v.height = 128;
  v.fovYRadians = 60 * kDegree;
  v.nearPlane = 0.05f;
  v.farPlane = 500.0f;
  v.pointSize = 2.0f;
  v.depthNear = 0;
  v.depthFar = 40;
  return v;
}

io::PngImage solid(uint32_t w, uint32_t h, uint8_t value) {
  return {w, h, std::vector<uint8_t>(size_t(w) * h * 4, value)};
}

void setPixel(io::PngImage& image, uint32_t col, uint32_t row, std::array<uint8_t, 4> v) {
  std::copy(v.begin(), v.end(), image.rgba.begin() + (size_t(row) * image.width + col) * 4);
}

TEST(ImageCompare, CountsPixelsBeyondTheToleranceAndFindsTheWorst) {
  const io::PngImage golden = solid(8, 4, 100);
  io::PngImage actual = golden;
  setPixel(actual, 1, 0, {103, 100, 100, 100});  // within a tolerance of 3
  setPixel(actual, 2, 1, {100, 104, 100, 100});  // beyond it
  setPixel(actual, 7, 3, {100, 100, 40, 100});   // beyond it, and the worst
  const CompareResult r = compare(actual, golden, 3, 2);
  EXPECT_TRUE(r.sameSize);
  EXPECT_EQ(r.failingPixels, 2u);
  EXPECT_EQ(r.worstDelta, 60);
  EXPECT_EQ(r.worstCol, 7u);
  EXPECT_EQ(r.worstRow, 3u);
  EXPECT_EQ(r.worstActual[2], 40);
  EXPECT_EQ(r.worstGolden[2], 100);
  EXPECT_TRUE(r.passed);                               // 2 failing pixels, budget 2
  EXPECT_FALSE(compare(actual, golden, 3, 1).passed);  // budget 1
}

TEST(ImageCompare, ImagesOfDifferentSizesNeverMatch) {
  const CompareResult r = compare(solid(8, 4, 0), solid(4, 8, 0), 255, 1000);
  EXPECT_FALSE(r.sameSize);
  EXPECT_FALSE(r.passed);
}

TEST(ImageCompare, MissingGoldenFailsAndSaysHowToCreateIt) {
  const std::string dir = std::string(LOOKOUT_TEST_OUT) + "/golden_selftest";
  std::filesystem::create_directories(dir);
  std::filesystem::remove(dir + "/absent.png");
  const std::string failure =
      checkGolden(dir, dir, "absent", solid(4, 4, 9), kGoldenTolerance, /*update=*/false);
  EXPECT_NE(failure.find("missing"), std::string::npos) << failure;
  EXPECT_NE(failure.find("LOOKOUT_UPDATE_GOLDEN=1"), std::string::npos) << failure;
  EXPECT_FALSE(std::filesystem::exists(dir + "/absent.png"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/absent-actual.png"));
}

TEST(ImageCompare, UpdateWritesTheGoldenAndPasses) {
  const std::string dir = std::string(LOOKOUT_TEST_OUT) + "/golden_selftest";
  std::filesystem::create_directories(dir);
  std::filesystem::remove(dir + "/made.png");
  const io::PngImage image = solid(4, 4, 77);
  EXPECT_EQ(checkGolden(dir, dir, "made", image, kGoldenTolerance, /*update=*/true), "");
  EXPECT_EQ(io::readPng(dir + "/made.png").rgba, image.rgba);
  EXPECT_EQ(checkGolden(dir, dir, "made", image, kGoldenTolerance, /*update=*/false), "");
}

TEST(ImageCompare, MismatchWritesTheActualAndADiffThatMarksTheFailingPixels) {
  const std::string dir = std::string(LOOKOUT_TEST_OUT) + "/golden_selftest";
  std::filesystem::create_directories(dir);
  const io::PngImage golden = solid(6, 6, 50);
  io::writePng(dir + "/changed.png", golden.rgba, 6, 6);
  io::PngImage actual = golden;
  for (uint32_t c = 0; c < 6; ++c) setPixel(actual, c, 2, {250, 50, 50, 50});
  const std::string failure = checkGolden(dir, dir, "changed", actual, {8, 5}, false);
  EXPECT_NE(failure.find("6 pixels differ"), std::string::npos) << failure;
  EXPECT_EQ(io::readPng(dir + "/changed-actual.png").rgba, actual.rgba);
  const io::PngImage diff = io::readPng(dir + "/changed-diff.png");
  auto px = [&](uint32_t c, uint32_t r) { return &diff.rgba[(size_t(r) * 6 + c) * 4]; };
  EXPECT_EQ(px(3, 2)[0], 255);  // red where beyond the tolerance
  EXPECT_EQ(px(3, 2)[1], 0);
  EXPECT_LT(px(3, 3)[0], 50);  // a dimmed copy elsewhere
}

// The golden point scenes, drawn by the rasterizer asked for (the goldens are the pipeline's).
std::vector<uint8_t> drawDefaultScene(gpu::Context& ctx, gpu::RasterKind raster) {
  const scene::PointScene scene = scene::makeLatticeScene();
  gpu::Renderer renderer(ctx);
  gpu::Points points(ctx);
  points.set(scene.points);
  const auto frame = renderer.run({.points = &points,
                                   .cull = gpu::makeCullParams(articleCamera(), 0.0f),
                                   .view = goldenView(),
                                   .raster = raster});
  EXPECT_STREQ(frame.raster, gpu::rasterKindName(raster));
  return {renderer.pixels().begin(), renderer.pixels().end()};
}

std::vector<uint8_t> drawDefaultSceneFrustumFar12(gpu::Context& ctx, gpu::RasterKind raster) {
  const scene::PointScene scene = scene::makeLatticeScene();
  const gpu::ViewSettings view = goldenView();
  gpu::Renderer renderer(ctx);
  gpu::Points points(ctx);
  points.set(scene.points);
  const auto frame = renderer.run(
      {.points = &points,
       .cull = gpu::makeCullParams(
           articleCamera(), CullSettings{CullMode::Frustum, 0.0f, 12.0f, view.fovYRadians, 1.0}),
       .view = view,
       .raster = raster});
  EXPECT_GT(frame.stats.beyondFar, 0u);  // the far plane removes part of the scene
  EXPECT_STREQ(frame.raster, gpu::rasterKindName(raster));
  return {renderer.pixels().begin(), renderer.pixels().end()};
}

std::vector<uint8_t> drawSparseSceneAtPointSize3(gpu::Context& ctx, gpu::RasterKind raster) {
  EXPECT_TRUE(ctx.features.largePoints) << "the device cannot draw points larger than 1";
  scene::LatticeSceneOptions o;
  o.pointsPerSphere = 24;
  o.markerPoints = 100;
  const scene::PointScene scene = scene::makeLatticeScene(o);
  gpu::ViewSettings view = goldenView();
  view.pointSize = 3.0f;
  gpu::Renderer renderer(ctx);
  gpu::Points points(ctx);
  points.set(scene.points);
  const auto frame = renderer.run({.points = &points,
                                   .cull = gpu::makeCullParams(articleCamera(), 0.0f),
                                   .view = view,
                                   .raster = raster});
  EXPECT_STREQ(frame.raster, gpu::rasterKindName(raster));
  return {renderer.pixels().begin(), renderer.pixels().end()};
}

using Golden = GpuTest;

TEST_F(Golden, DefaultSceneFromTheArticleCamera) {
  expectMatchesGolden("default_scene", drawDefaultScene(ctx(), gpu::RasterKind::Pipeline), 128,
                      128);
}

TEST_F(Golden, DefaultSceneInFrustumModeWithALowFarPlane) {
  expectMatchesGolden("default_scene_frustum_far12",
                      drawDefaultSceneFrustumFar12(ctx(), gpu::RasterKind::Pipeline), 128, 128);
}

TEST_F(Golden, ObjectFieldDrawnWithIndirectCount) {
  scene::ObjectFieldOptions o;
  o.count = 600;
  o.seed = 5;
  o.extent = 10;
  o.minRadius = 0.2f;
  o.maxRadius = 0.6f;
  const scene::ObjectField field = scene::makeObjectField(o);
  gpu::ViewSettings view = goldenView();
  view.depthFar = 20;
  gpu::Objects objects(ctx(), scene::makeMeshLibrary());
  gpu::Renderer renderer(ctx());
  ASSERT_TRUE(objects.supports(gpu::DrawPath::IndirectCount));
  objects.set(field.spheres, field.meshIds);
  renderer.run({.objects = &objects,
                .objectCull = gpu::makeObjectCameraParams(articleCamera(), 0.0f),
                .path = gpu::DrawPath::IndirectCount,
                .view = view});
  expectMatchesGolden("object_field", renderer.pixels(), view.width, view.height);
}

TEST_F(Golden, SparseSceneAtPointSize3) {
  expectMatchesGolden("sparse_scene_point_size3",
                      drawSparseSceneAtPointSize3(ctx(), gpu::RasterKind::Pipeline), 128, 128);
}

// The compute rasterizer's images against the same goldens, never written from them, except in
// a band along the image's sides. There the two differ by rule, not by rounding: lavapipe's
// pipeline draws the part of a wide point whose centre lies just outside the image (its vertex
// outside the clip volume) that falls inside, and the compute rasterizer discards such a point
// (shaders/raster_common.glsl). Measured on lavapipe (Mesa 22.3), both kernels: 18 pixels of
// default_scene and 37 of sparse_scene_point_size3 differ, every one on the first or last row or
// column; inside the band none. The budget is for points within an ulp of a pixel edge on
// another CPU or Mesa, where the two projections may round to different sides.
constexpr Tolerance kComputeGoldenTolerance{2, 8};

// The actual image with the band of `margin` pixels along each side copied from the golden.
io::PngImage withGoldenBorder(io::PngImage actual, const io::PngImage& golden, uint32_t margin) {
  if (golden.width != actual.width || golden.height != actual.height) return actual;
  for (uint32_t row = 0; row < actual.height; ++row)
    for (uint32_t col = 0; col < actual.width; ++col) {
      const bool border = row < margin || col < margin || row + margin >= actual.height ||
                          col + margin >= actual.width;
      const size_t at = (size_t(row) * actual.width + col) * 4;
      if (border) std::copy_n(golden.rgba.begin() + at, 4, actual.rgba.begin() + at);
    }
  return actual;
}

class GoldenCompute : public GpuTest, public ::testing::WithParamInterface<gpu::RasterKind> {
 protected:
  void SetUp() override {
    GpuTest::SetUp();
    if (GetParam() == gpu::RasterKind::Compute && !ctx().features.int64Atomics)
      GTEST_FAIL() << "this device has no 64-bit atomics for the compute rasterizer";
  }
  // `pointSize`'s reach beyond its centre gives the band: a point centred outside the image
  // lights at most ceil(size / 2 - 1/2) columns or rows inside it.
  void expectCloseToGolden(const std::string& name, const std::vector<uint8_t>& rgba,
                           float pointSize) {
    const uint32_t margin = uint32_t(std::ceil(pointSize / 2 - 0.5f));
    const io::PngImage golden = io::readPng(std::string(LOOKOUT_TEST_GOLDEN) + "/" + name + ".png");
    const io::PngImage actual = withGoldenBorder(
        io::PngImage{goldenView().width, goldenView().height, rgba}, golden, margin);
    // This kernel's -actual and -diff images in a directory of their own: the pipeline's test
    // of the same golden may run at the same time.
    const std::string outDir =
        std::string(LOOKOUT_TEST_OUT) + "/golden_" + gpu::rasterKindName(GetParam());
    std::filesystem::create_directories(outDir);
    const std::string failure = checkGolden(LOOKOUT_TEST_GOLDEN, outDir, name, actual,
                                            kComputeGoldenTolerance, /*update=*/false);
    EXPECT_EQ(failure, "") << "(" << gpu::rasterKindName(GetParam()) << ")";
  }
};

TEST_P(GoldenCompute, DefaultSceneFromTheArticleCamera) {
  expectCloseToGolden("default_scene", drawDefaultScene(ctx(), GetParam()), 2);
}

TEST_P(GoldenCompute, DefaultSceneInFrustumModeWithALowFarPlane) {
  expectCloseToGolden("default_scene_frustum_far12",
                      drawDefaultSceneFrustumFar12(ctx(), GetParam()), 2);
}

TEST_P(GoldenCompute, SparseSceneAtPointSize3) {
  expectCloseToGolden("sparse_scene_point_size3", drawSparseSceneAtPointSize3(ctx(), GetParam()),
                      3);
}

INSTANTIATE_TEST_SUITE_P(Kernels, GoldenCompute,
                         ::testing::Values(gpu::RasterKind::Compute, gpu::RasterKind::Compute32),
                         [](const auto& p) { return std::string(gpu::rasterKindName(p.param)); });

// ---- projection at the edges of the field of view ----------------------------------------------

struct Pixel {
  int col, row;
  bool operator==(const Pixel&) const = default;
  bool operator<(const Pixel& o) const { return row != o.row ? row < o.row : col < o.col; }
};

// View-space point at depth z whose projection is the centre of pixel (col, row), by the formula
// of docs/conventions.md:
//   col = (x / (z tan(fov/2) aspect) + 1) / 2 * W,  row = (1 - y / (z tan(fov/2))) / 2 * H.
// Pixels outside the image (col -1, row H, ...) give points just beyond the field of view.
glm::dvec3 viewAtPixelCentre(const gpu::ViewSettings& v, Pixel p, double z) {
  const double t = std::tan(v.fovYRadians / 2), aspect = double(v.width) / v.height;
  const double x = (2.0 * (p.col + 0.5) / v.width - 1.0) * z * t * aspect;
  const double y = (1.0 - 2.0 * (p.row + 0.5) / v.height) * z * t;
  return {x, y, z};
}

std::vector<Pixel> litPixels(std::span<const uint8_t> rgba, const gpu::ViewSettings& v) {
  std::vector<Pixel> lit;
  for (int r = 0; r < int(v.height); ++r)
    for (int c = 0; c < int(v.width); ++c) {
      const uint8_t* px = rgba.data() + (size_t(r) * v.width + c) * 4;
      if (px[0] > 40 || px[1] > 40 || px[2] > 40) lit.push_back({c, r});  // clear: near black
    }
  return lit;
}

// Not the article's camera: yawed and rolled as well, so no view axis lies along a world axis.
Camera tiltedCamera() {
  Camera cam = articleCamera();
  yaw(cam, 20 * kDegree);
  roll(cam, 10 * kDegree);
  return cam;
}

// A wide image with a narrow field of view and a tall one with a wide field of view.
std::vector<gpu::ViewSettings> edgeViews() {
  gpu::ViewSettings wide;
  wide.width = 160;
  wide.height = 90;
  wide.fovYRadians = 40 * kDegree;
  gpu::ViewSettings tall;
  tall.width = 75;
  tall.height = 120;
  tall.fovYRadians = 75 * kDegree;
  for (gpu::ViewSettings* v : {&wide, &tall}) {
    v->pointSize = 1.0f;
    v->depthNear = 0;
    v->depthFar = 12;
  }
  return {wide, tall};
}

std::string viewName(const gpu::ViewSettings& v) {
  return std::to_string(v.width) + "x" + std::to_string(v.height) + ", fov " +
         std::to_string(int(std::lround(v.fovYRadians / kDegree)));
}

// The middles of the four edges and the four corners of the image.
std::vector<Pixel> edgePixels(const gpu::ViewSettings& v) {
  const int w = int(v.width), h = int(v.height);
  return {{w / 2, 0}, {w / 2, h - 1}, {0, h / 2}, {w - 1, h / 2},
          {0, 0},     {w - 1, 0},     {0, h - 1}, {w - 1, h - 1}};
}

// The pixels just outside the image beside each of edgePixels().
std::vector<Pixel> beyondEdgePixels(const gpu::ViewSettings& v) {
  const int w = int(v.width), h = int(v.height);
  return {{w / 2, -1}, {w / 2, h}, {-1, h / 2}, {w, h / 2}, {-1, 0}, {w, 0}, {0, -1}, {w - 1, h}};
}

std::vector<glm::vec4> pointsAt(const Camera& cam, const gpu::ViewSettings& v,
                                const std::vector<Pixel>& pixels) {
  std::vector<glm::vec4> points;
  for (size_t i = 0; i < pixels.size(); ++i)  // each at its own depth, 2 to 9 units ahead
    points.emplace_back(glm::vec3(worldFromView(cam, viewAtPixelCentre(v, pixels[i], 2.0 + i))),
                        1.0f);
  return points;
}

// The two tests that draw run once per rasterizer.
class ProjectionDrawn : public GpuTest, public ::testing::WithParamInterface<gpu::RasterKind> {
 protected:
  void SetUp() override {
    GpuTest::SetUp();
    if (GetParam() == gpu::RasterKind::Compute && !ctx().features.int64Atomics)
      GTEST_FAIL() << "this device has no 64-bit atomics for the compute rasterizer";
  }
};

TEST_P(ProjectionDrawn, EdgeOfTheFieldOfViewLandsOnTheFirstAndLastRowsAndColumns) {
  // Points half a pixel inside +-fov/2 vertically and +-atan(tan(fov/2) aspect) horizontally
  // project to the centres of the edge pixels.
  const Camera cam = tiltedCamera();
  for (const gpu::ViewSettings& view : edgeViews()) {
    SCOPED_TRACE(viewName(view));
    const std::vector<Pixel> targets = edgePixels(view);
    gpu::Renderer renderer(ctx());
    gpu::Points points(ctx());
    points.set(pointsAt(cam, view, targets));
    const auto frame = renderer.run({.points = &points,
                                     .cull = gpu::makeCullParams(cam, 0.0f),
                                     .view = view,
                                     .raster = GetParam()});
    EXPECT_STREQ(frame.raster, gpu::rasterKindName(GetParam()));
    std::vector<Pixel> expected = targets;
    std::sort(expected.begin(), expected.end());
    EXPECT_EQ(litPixels(renderer.pixels(), view), expected);
  }
}

TEST_P(ProjectionDrawn, JustBeyondTheFieldOfViewNothingIsDrawn) {
  // Half a pixel beyond the edges: in front of the camera, so the behind test keeps them, but
  // outside the image.
  const Camera cam = tiltedCamera();
  for (const gpu::ViewSettings& view : edgeViews()) {
    SCOPED_TRACE(viewName(view));
    const std::vector<glm::vec4> points = pointsAt(cam, view, beyondEdgePixels(view));
    gpu::Renderer renderer(ctx());
    gpu::Points uploaded(ctx());
    uploaded.set(points);
    const auto frame = renderer.run({.points = &uploaded,
                                     .cull = gpu::makeCullParams(cam, 0.0f),
                                     .view = view,
                                     .raster = GetParam()});
    EXPECT_STREQ(frame.raster, gpu::rasterKindName(GetParam()));
    EXPECT_EQ(frame.stats.kept, points.size());
    EXPECT_EQ(litPixels(renderer.pixels(), view), std::vector<Pixel>{});
  }
}

INSTANTIATE_TEST_SUITE_P(Rasters, ProjectionDrawn,
                         ::testing::Values(gpu::RasterKind::Pipeline, gpu::RasterKind::Compute,
                                           gpu::RasterKind::Compute32),
                         [](const auto& p) { return std::string(gpu::rasterKindName(p.param)); });

using Projection = GpuTest;

gpu::CullParams frustumFor(const Camera& cam, const gpu::ViewSettings& v, float far) {
  return gpu::makeCullParams(
      cam, CullSettings{CullMode::Frustum, 0.0f, far, v.fovYRadians, double(v.width) / v.height});
}

TEST_F(Projection, FrustumSidesAreTheImageEdges) {
  // The frustum cull built from the view's field of view and aspect keeps the points on the
  // edge pixels and removes, as outside a side, those just beyond them.
  const Camera cam = tiltedCamera();
  for (const gpu::ViewSettings& view : edgeViews()) {
    SCOPED_TRACE(viewName(view));
    std::vector<glm::vec4> points = pointsAt(cam, view, edgePixels(view));
    const size_t inside = points.size();
    const std::vector<glm::vec4> beyond = pointsAt(cam, view, beyondEdgePixels(view));
    points.insert(points.end(), beyond.begin(), beyond.end());
    gpu::Renderer renderer(ctx());
    gpu::Points uploaded(ctx());
    uploaded.set(points);
    gpu::CullOutput output;
    const auto frame = renderer.run(
        {.points = &uploaded, .cull = frustumFor(cam, view, 100.0f), .survivors = &output});
    std::vector<uint32_t> expected(inside);
    for (uint32_t i = 0; i < inside; ++i) expected[i] = i;
    EXPECT_EQ(output.indices, expected);
    EXPECT_EQ(frame.stats.outsideSides, beyond.size());
  }
}

// Is the view-space point inside the frustum with these planes (double, the definition)?
bool insideFrustum(glm::dvec3 v, const gpu::ViewSettings& view, double far) {
  const double tanY = std::tan(view.fovYRadians / 2), tanX = tanY * view.width / view.height;
  return v.z > 0 && v.z < far && std::abs(v.x) <= v.z * tanX && std::abs(v.y) <= v.z * tanY;
}

TEST_F(Projection, FrustumCullKeepsExactlyThePointsInside) {
  const Camera cam = tiltedCamera();
  const gpu::ViewSettings view = edgeViews()[0];
  const double far = 8.0;
  const double tanY = std::tan(view.fovYRadians / 2), tanX = tanY * view.width / view.height;
  // A lattice in view space on both sides of every plane, never within 5% of one (so float and
  // double agree about every point), then random points all around the camera.
  std::vector<glm::dvec3> inView;
  const double fractions[] = {-1.4, -1.05, -0.95, -0.5, 0.0, 0.5, 0.95, 1.05, 1.4};
  for (double z : {-2.0, -0.3, 0.4, 3.0, 7.6, 8.4, 11.0})
    for (double fx : fractions)
      for (double fy : fractions)
        inView.emplace_back(fx * std::abs(z) * tanX, fy * std::abs(z) * tanY, z);
  std::vector<glm::vec4> points;
  std::vector<uint32_t> expected;
  for (const glm::dvec3& v : inView) {
    if (insideFrustum(v, view, far)) expected.push_back(uint32_t(points.size()));
    points.emplace_back(glm::vec3(worldFromView(cam, v)), 1.0f);
  }
  const size_t latticeCount = points.size();
  for (const glm::vec4& p : randomPoints(4000, 17, 12.0f)) points.push_back(p);

  const gpu::CullParams params = frustumFor(cam, view, float(far));
  const cpu::CullResult ref = cpu::cullPoints(points, params);
  gpu::Renderer renderer(ctx());
  gpu::Points uploaded(ctx());
  uploaded.set(points);
  gpu::CullOutput output;
  const auto frame = renderer.run({.points = &uploaded, .cull = params, .survivors = &output});
  EXPECT_EQ(output.indices, ref.keptIndices);
  EXPECT_EQ(frame.stats, ref.stats);
  // On the lattice the kept points are exactly those inside by the definition.
  std::vector<uint32_t> keptOnLattice;
  for (uint32_t i : output.indices)
    if (i < latticeCount) keptOnLattice.push_back(i);
  EXPECT_EQ(keptOnLattice, expected);
  // Every reason to cull occurred, so each plane was tested.
  EXPECT_GT(frame.stats.behind, 0u);
  EXPECT_GT(frame.stats.beyondFar, 0u);
  EXPECT_GT(frame.stats.outsideSides, 0u);
  EXPECT_GT(frame.stats.kept, 0u);
}

}  // namespace
}  // namespace lookout::test

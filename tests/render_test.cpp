// The draw pass: points land on the pixels the projection formula of docs/conventions.md predicts,
// with each rasterizer (the pipeline's fixed-function points and both compute kernels).
#include "gpu/renderer.h"
#include "io/png_write.h"
#include "scene/default_scene.h"
#include "support/article_camera.h"
#include "support/gpu_fixture.h"

#include <cmath>
#include <memory>
#include <span>
#include <string>

namespace lookout::test {
namespace {

// Each test runs once per rasterizer; the renderer it gets draws with that one.
class Render : public GpuTest, public ::testing::WithParamInterface<gpu::RasterKind> {
 protected:
  void SetUp() override {
    GpuTest::SetUp();
    if (GetParam() == gpu::RasterKind::Compute && !ctx().features.int64Atomics)
      GTEST_FAIL() << "this device has no 64-bit atomics for the compute rasterizer";
  }
  void TearDown() override {
    points_.reset();  // before the context
    renderer_.reset();
    GpuTest::TearDown();
  }
  // A frame of `points` on a fresh renderer, drawn by the rasterizer of the test (image()).
  gpu::FrameResult draw(std::span<const glm::vec4> points, const gpu::CullParams& cull,
                        const gpu::ViewSettings& view) {
    renderer_ = std::make_unique<gpu::Renderer>(ctx());
    points_ = std::make_unique<gpu::Points>(ctx());
    points_->set(points);
    return renderer_->run(
        {.points = points_.get(), .cull = cull, .view = view, .raster = GetParam()});
  }
  std::span<const uint8_t> image() const { return renderer_->pixels(); }
  // After a frame: the rasterizer asked for is the one that drew.
  void expectDrawnByTheRasterAskedFor(const gpu::FrameResult& f) {
    EXPECT_STREQ(f.raster, gpu::rasterKindName(GetParam()));
  }

 private:
  std::unique_ptr<gpu::Renderer> renderer_;
  std::unique_ptr<gpu::Points> points_;
};

struct Pixel {
  int col, row;
  bool operator==(const Pixel&) const = default;
};

bool lit(std::span<const uint8_t> rgba, uint32_t width, Pixel p) {
  const uint8_t* px = rgba.data() + (size_t(p.row) * width + p.col) * 4;
  return px[0] > 40 || px[1] > 40 || px[2] > 40;  // the clear colour is near black
}

// View-space point at depth z whose projection is the centre of pixel (col, row), by the formula
// of docs/conventions.md:
//   col = (x / (z tan(fov/2) aspect) + 1) / 2 * W,  row = (1 - y / (z tan(fov/2))) / 2 * H.
glm::dvec3 viewAtPixelCentre(const gpu::ViewSettings& v, Pixel p, double z) {
  const double t = std::tan(v.fovYRadians / 2), aspect = double(v.width) / v.height;
  const double x = (2.0 * (p.col + 0.5) / v.width - 1.0) * z * t * aspect;
  const double y = (1.0 - 2.0 * (p.row + 0.5) / v.height) * z * t;
  return {x, y, z};
}

std::vector<Pixel> litPixels(std::span<const uint8_t> rgba, uint32_t w, uint32_t h) {
  std::vector<Pixel> out;
  for (int r = 0; r < int(h); ++r)
    for (int c = 0; c < int(w); ++c)
      if (lit(rgba, w, {c, r})) out.push_back({c, r});
  return out;
}

gpu::ViewSettings smallView() {
  gpu::ViewSettings v;
  v.width = 129;  // odd sizes put the image centre on a pixel centre
  v.height = 97;
  v.pointSize = 1.0f;
  v.depthNear = 0;
  v.depthFar = 10;
  return v;
}

TEST_P(Render, ArticlePointLandsOnTheImageCentre) {
  // The article's verified point (-2, sqrt 2, 2) is straight ahead after the 45 degree pitch.
  const Camera cam = articleCamera();
  const gpu::ViewSettings view = smallView();
  std::vector<glm::vec4> points = {glm::vec4(-2.0f, std::sqrt(2.0f), 2.0f, 1.0f)};
  const auto f = draw(points, gpu::makeCullParams(cam, 0.0f), view);
  expectDrawnByTheRasterAskedFor(f);
  EXPECT_EQ(f.stats.kept, 1u);
  const auto pixels = litPixels(image(), view.width, view.height);
  ASSERT_EQ(pixels.size(), 1u);
  EXPECT_EQ(pixels[0], (Pixel{64, 48}));
}

TEST_P(Render, KnownPointsLandOnPredictedPixels) {
  const Camera cam = articleCamera();
  const gpu::ViewSettings view = smallView();
  const std::vector<Pixel> targets = {{64, 48}, {3, 5},  {120, 90}, {100, 10},
                                      {10, 80}, {64, 0}, {0, 48},   {128, 96}};
  std::vector<glm::vec4> points;
  for (size_t i = 0; i < targets.size(); ++i)
    points.emplace_back(glm::vec3(worldFromView(cam, viewAtPixelCentre(view, targets[i], 2.0 + i))),
                        1.0f);
  // And one behind the camera, which the cull removes (it would otherwise project mirrored).
  points.emplace_back(glm::vec3(worldFromView(cam, {0.3, 0.2, -3.0})), 1.0f);
  const auto f = draw(points, gpu::makeCullParams(cam, 0.0f), view);
  expectDrawnByTheRasterAskedFor(f);
  EXPECT_EQ(f.stats.culled, 1u);
  auto pixels = litPixels(image(), view.width, view.height);
  auto expected = targets;
  auto byPos = [](const Pixel& a, const Pixel& b) {
    return a.row != b.row ? a.row < b.row : a.col < b.col;
  };
  std::sort(pixels.begin(), pixels.end(), byPos);
  std::sort(expected.begin(), expected.end(), byPos);
  EXPECT_EQ(pixels, expected);
}

TEST_P(Render, UpAppearsUpAndRightAppearsRight) {
  const Camera cam = articleCamera();
  const gpu::ViewSettings view = smallView();
  // One point up (+Up) and one to the right (+Right) of the Out axis, 4 units ahead.
  std::vector<glm::vec4> points = {glm::vec4(glm::vec3(worldFromView(cam, {0, 1, 4})), 1),
                                   glm::vec4(glm::vec3(worldFromView(cam, {1, 0, 4})), 1)};
  const auto f = draw(points, gpu::makeCullParams(cam, 0.0f), view);
  expectDrawnByTheRasterAskedFor(f);
  const auto pixels = litPixels(image(), view.width, view.height);
  ASSERT_EQ(pixels.size(), 2u);
  // Rows grow downward: the +Up point is above the centre row, on the centre column.
  const Pixel upPx = pixels[0].row < pixels[1].row ? pixels[0] : pixels[1];
  const Pixel rightPx = pixels[0].row < pixels[1].row ? pixels[1] : pixels[0];
  EXPECT_LT(upPx.row, 48);
  EXPECT_EQ(upPx.col, 64);
  EXPECT_GT(rightPx.col, 64);
  EXPECT_EQ(rightPx.row, 48);
}

TEST_P(Render, NearerPointWinsTheDepthTest) {
  // Two points on the same pixel: the nearer one's colour (warm) must be the one drawn, whatever
  // the order the cull appended them in.
  const Camera cam = articleCamera();
  gpu::ViewSettings view = smallView();
  std::vector<glm::vec4> points = {glm::vec4(glm::vec3(worldFromView(cam, {0, 0, 9})), 1),
                                   glm::vec4(glm::vec3(worldFromView(cam, {0, 0, 1})), 1)};
  const auto f = draw(points, gpu::makeCullParams(cam, 0.0f), view);
  expectDrawnByTheRasterAskedFor(f);
  const uint8_t* px = image().data() + (size_t(48) * view.width + 64) * 4;
  EXPECT_GT(px[0], px[2]) << "expected the near (warm) colour, got r=" << int(px[0])
                          << " b=" << int(px[2]);
}

TEST_P(Render, DefaultSceneCullsAboutHalfAndDrawsTheMarker) {
  const Camera cam = articleCamera();
  const scene::PointScene scene = scene::makeLatticeScene();
  gpu::ViewSettings view = smallView();
  view.depthFar = 40;
  const auto f = draw(scene.points, gpu::makeCullParams(cam, 0.0f), view);
  expectDrawnByTheRasterAskedFor(f);
  EXPECT_EQ(f.stats.pointsIn, scene.points.size());
  EXPECT_EQ(f.stats.kept + f.stats.culled, f.stats.pointsIn);
  const double culledShare = double(f.stats.culled) / f.stats.pointsIn;
  EXPECT_GT(culledShare, 0.3);
  EXPECT_LT(culledShare, 0.7);
  // The marker sphere on the article's point covers the image centre.
  EXPECT_TRUE(lit(image(), view.width, {64, 48}));
  io::writePng(std::string(LOOKOUT_TEST_OUT) + "/default_scene_small_" +
                   gpu::rasterKindName(GetParam()) + ".png",
               image(), view.width, view.height);
}

INSTANTIATE_TEST_SUITE_P(Rasters, Render,
                         ::testing::Values(gpu::RasterKind::Pipeline, gpu::RasterKind::Compute,
                                           gpu::RasterKind::Compute32),
                         [](const auto& p) { return std::string(gpu::rasterKindName(p.param)); });

}  // namespace
}  // namespace lookout::test

// The C++ API (include/lookout/) as a program sees it: only the public headers, linked with
// liblookout.so. The article's worked example through Camera, the one error type and its kinds,
// and a renderer reused across scenes.
#include "lookout/lookout.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

namespace {

const double kS = std::sqrt(0.5);

TEST(ApiCamera, ArticleExampleGivesTheWorkedTr) {
  // "An Example": after the pitch, R's rows (1/sqrt2, 0, 1/sqrt2), (1/2, 1/sqrt2, -1/2),
  // (-1/2, 1/sqrt2, 1/2) and Tr's last column (0, 1, -1).
  const std::array<double, 16> m = lookout::Camera::article().viewMatrix();
  const double want[12] = {kS, 0, kS, 0, 0.5, kS, -0.5, 1, -0.5, kS, 0.5, -1};
  for (int i = 0; i < 12; ++i) EXPECT_NEAR(m[i], want[i], 1e-12) << i;
  EXPECT_EQ(m[15], 1.0);
}

TEST(ApiCamera, EyeEqualToTargetIsAUsageError) {
  try {
    lookout::Camera::lookAt({1, 2, 3}, {1, 2, 3});
    FAIL() << "no error";
  } catch (const lookout::Error& e) {
    EXPECT_EQ(e.kind(), lookout::ErrorKind::Usage);
    EXPECT_EQ(e.exitCode(), 64);
    EXPECT_NE(std::string(e.what()).find("eye"), std::string::npos) << e.what();
  }
}

TEST(ApiCamera, AMirrorIsNotAViewMatrix) {
  std::array<double, 16> m{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, -1, 0, 0, 0, 0, 1};
  EXPECT_THROW(lookout::Camera::fromViewMatrix(m), lookout::Error);
  // The same matrix is OpenGL's camera looking down -z: the article's identity.
  const auto a = lookout::Camera::fromViewMatrix(m, lookout::ViewConvention::OpenGL).viewMatrix();
  for (int i = 0; i < 16; ++i) EXPECT_EQ(a[i], i % 5 == 0 ? 1.0 : 0.0) << i;
}

TEST(ApiCull, ArticlesVerifiedPointLandsStraightAhead) {
  const std::vector<float> xyz = {-2, float(std::sqrt(2.0)), 2, 0, 0, 0};
  const auto r = lookout::cpu::cull(lookout::Scene::fromPoints(xyz), lookout::Camera::article());
  ASSERT_EQ(r.indices, std::vector<uint32_t>{0});
  EXPECT_NEAR(r.positions[0], 0, 1e-6);
  EXPECT_NEAR(r.positions[1], 0, 1e-6);
  EXPECT_NEAR(r.positions[2], 2, 1e-6);
  EXPECT_EQ(r.stats.behind, 1u);
}

TEST(ApiScene, BadPointsAreUsageErrorsNamingThePoint) {
  const std::vector<float> nan = {0, 0, 0, 1, NAN, 2};
  try {
    lookout::Scene::fromPoints(nan);
    FAIL() << "no error";
  } catch (const lookout::Error& e) {
    EXPECT_EQ(e.kind(), lookout::ErrorKind::Usage);
    EXPECT_STREQ(e.what(), "points: point 1 is not finite (1, nan, 2)");
  }
  EXPECT_THROW(lookout::Scene::fromPoints(std::vector<float>{1, 2}), lookout::Error);
  EXPECT_THROW(lookout::Scene::read("/nonexistent.ply"), lookout::Error);
}

TEST(ApiRenderer, GpuCullEqualsTheCpuReferenceAcrossScenes) {
  lookout::Renderer renderer({.width = 64, .height = 36});
  for (int s = 0; s < 2; ++s) {  // a second scene replaces the first on the device
    std::vector<float> xyz;
    for (int i = 0; i < 999 + 300 * s; ++i)
      xyz.push_back(float((i * 37 + s) % 101) / 10 - 5);  // a deterministic scatter
    const lookout::Scene scene = lookout::Scene::fromPoints(xyz);
    const lookout::Camera camera = lookout::Camera::lookAt({0, 0.5, -1}, {1, 0, 3});
    const lookout::CullResult gpu = renderer.cull(scene, camera);
    const lookout::CullResult cpu = lookout::cpu::cull(scene, camera);
    EXPECT_EQ(gpu.indices, cpu.indices);
    ASSERT_EQ(gpu.positions.size(), cpu.positions.size());
    for (size_t i = 0; i < gpu.positions.size(); ++i)  // a few ulps: the GPU may fuse
      EXPECT_NEAR(gpu.positions[i], cpu.positions[i], 1e-5f * 64) << i;
    EXPECT_GT(gpu.indices.size(), 0u);
    const lookout::Image image = renderer.render(scene, camera, {.depth = true});
    EXPECT_EQ(image.rgba.size(), 64u * 36 * 4);
    EXPECT_EQ(image.depth.size(), 64u * 36);
  }
  EXPECT_EQ(renderer.validationMessages(), 0u);
}

TEST(ApiScene, FromPointsCopiesAndViewPointsReadsTheCallersArrays) {
  std::vector<float> xyz = {-2, float(std::sqrt(2.0)), 2};
  const lookout::Scene copied = lookout::Scene::fromPoints(xyz);
  auto owner = std::make_shared<std::vector<float>>(xyz);
  const std::weak_ptr<std::vector<float>> watch = owner;
  lookout::Renderer renderer({.width = 16, .height = 9});
  {
    const lookout::Scene viewed = lookout::Scene::viewPoints(*owner, {}, owner);
    owner.reset();
    ASSERT_FALSE(watch.expired());  // the Scene holds what owns its points
    xyz[0] = 100;                   // fromPoints' scene has its own copy
    EXPECT_EQ(copied.positions()[0], -2.0f);
    EXPECT_EQ(renderer.cull(viewed, lookout::Camera::article()).indices, std::vector<uint32_t>{0});
    EXPECT_EQ(renderer.render(viewed, lookout::Camera::article()).rgba,
              renderer.render(copied, lookout::Camera::article()).rgba);
  }
  EXPECT_TRUE(watch.expired());  // gone with the Scene: the renderer keeps no reference
}

TEST(ApiScene, ClassColoursNeedAClassification) {
  const std::vector<double> xyz = {0, 0, 1, 0, 0, 2};
  const std::vector<uint8_t> classes = {2, 6};
  const lookout::Scene s = lookout::Scene::fromPoints(
      xyz, {.classification = classes, .colorBy = lookout::ColorBy::Class});
  // ASPRS 2 ground and 6 building, in the command line's colours (scene/color_mode.cpp).
  EXPECT_EQ(s.colors(), (std::vector<uint8_t>{166, 118, 60, 255, 220, 60, 50, 255}));
  EXPECT_THROW(lookout::Scene::fromPoints(xyz, {.colorBy = lookout::ColorBy::Class}),
               lookout::Error);
  EXPECT_THROW(lookout::Scene::fromPoints(xyz, {.intensity = std::vector<float>{1}}),
               lookout::Error);
}

}  // namespace

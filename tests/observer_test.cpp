// The observer view (--observer): every input point coloured by the main camera's cull, and the
// main camera's Out vector drawn as a line, where the observer's projection puts them.
#include "gpu/observer_view.h"
#include "gpu/renderer.h"
#include "scene/default_scene.h"
#include "scene/meshes.h"
#include "support/article_camera.h"
#include "support/gpu_fixture.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace lookout::test {
namespace {

using Observer = GpuTest;

struct Pixel {
  int col, row;
};

const uint8_t* at(std::span<const uint8_t> rgba, uint32_t width, Pixel p) {
  return rgba.data() + (size_t(p.row) * width + p.col) * 4;
}
bool lit(const uint8_t* px) {
  return px[0] > 40 || px[1] > 40 || px[2] > 40;  // the clear colour is near black
}

gpu::ViewSettings smallView() {
  gpu::ViewSettings v;
  v.width = 129;
  v.height = 97;
  v.pointSize = 1.0f;
  return v;
}

// World point at view depth z in `cam` whose projection is the centre of pixel p, by the formula
// of docs/conventions.md:
//   col = (x / (z tan(fov/2) aspect) + 1) / 2 * W,  row = (1 - y / (z tan(fov/2))) / 2 * H.
glm::dvec3 worldAtPixelCentre(const Camera& cam, const gpu::ViewSettings& v, Pixel p, double z) {
  const double t = std::tan(v.fovYRadians / 2), aspect = double(v.width) / v.height;
  const double x = (2.0 * (p.col + 0.5) / v.width - 1.0) * z * t * aspect;
  const double y = (1.0 - 2.0 * (p.row + 0.5) / v.height) * z * t;
  return cam.eye + x * right(cam.R) + y * up(cam.R) + z * out(cam.R);
}

// An observer 10 units to the main camera's right, looking back at its eye, with no lines.
gpu::ObserverView sideObserver(const Camera& main) {
  gpu::ObserverView ov;
  ov.camera = makeCamera(main.eye + 10.0 * right(main.R), main.eye, up(main.R));
  ov.view = smallView();
  return ov;
}

TEST_F(Observer, KeptAndCulledPointsGetTheirColoursWherePredicted) {
  const Camera cam = articleCamera();
  const gpu::ObserverView ov = sideObserver(cam);
  const Pixel front = {90, 50}, behind = {40, 48};
  const glm::dvec3 pf = worldAtPixelCentre(ov.camera, ov.view, front, 10.0);
  const glm::dvec3 pb = worldAtPixelCentre(ov.camera, ov.view, behind, 10.0);
  // The article's test, on the CPU: one in front of the main camera, one behind it.
  ASSERT_GT(glm::dot(pf - cam.eye, out(cam.R)), 0.5);
  ASSERT_LT(glm::dot(pb - cam.eye, out(cam.R)), -0.5);
  const std::vector<glm::vec4> points = {glm::vec4(glm::vec3(pf), 1.0f),
                                         glm::vec4(glm::vec3(pb), 1.0f)};
  gpu::Renderer renderer(ctx());
  gpu::Points uploaded(ctx());
  uploaded.set(points);
  const auto f = renderer.run({.points = &uploaded,
                               .cull = gpu::makeCullParams(cam, 0.0f),
                               .view = smallView(),
                               .observer = &ov});
  EXPECT_EQ(f.stats.kept, 1u);
  EXPECT_EQ(f.stats.behind, 1u);

  const auto rgba = renderer.observerPixels();
  ASSERT_EQ(rgba.size(), size_t(ov.view.width) * ov.view.height * 4);
  int litCount = 0;
  for (int r = 0; r < int(ov.view.height); ++r)
    for (int c = 0; c < int(ov.view.width); ++c) litCount += lit(at(rgba, ov.view.width, {c, r}));
  EXPECT_EQ(litCount, 2);
  const uint8_t* k = at(rgba, ov.view.width, front);
  const uint8_t* b = at(rgba, ov.view.width, behind);
  EXPECT_TRUE(k[0] > 200 && k[2] < 80)
      << "kept: warm, got " << int(k[0]) << "," << int(k[1]) << "," << int(k[2]);
  EXPECT_TRUE(b[2] > 60 && b[0] < 40)
      << "behind: dim blue, got " << int(b[0]) << "," << int(b[1]) << "," << int(b[2]);
}

TEST_F(Observer, OutVectorIsDrawnAlongItsProjection) {
  const Camera cam = articleCamera();
  const gpu::CullParams cull = gpu::makeCullParams(cam, 0.0f);
  gpu::ViewSettings view = smallView();
  view.width = 320;
  view.height = 240;
  const gpu::ObserverView ov =
      gpu::makeObserverView(cam, cull, view, glm::vec3(-10), glm::vec3(10));
  gpu::Renderer renderer(ctx());
  gpu::Points none(ctx());  // no points: only the lines
  renderer.run({.points = &none, .cull = cull, .view = view, .observer = &ov});
  const auto rgba = renderer.observerPixels();
  // The Out segment is the first line whose colour is kObserverLineOut: eye .. tip.
  glm::vec3 tip{0};
  for (size_t i = 0; i + 1 < ov.lines.size(); i += 2)
    if (uint32_t(ov.lines[i].w) == gpu::kObserverLineOut) {
      tip = glm::vec3(ov.lines[i + 1]);
      break;
    }
  const glm::mat4 clip = gpu::projection(ov.view) * glm::mat4(transformOf(ov.camera));
  int found = 0, samples = 0;
  for (double s = 0.45; s <= 0.9; s += 0.05, ++samples) {
    const glm::vec3 p = glm::mix(glm::vec3(cam.eye), tip, float(s));
    const glm::vec4 c = clip * glm::vec4(p, 1.0f);
    const int col = int((c.x / c.w + 1) / 2 * view.width),
              row = int((c.y / c.w + 1) / 2 * view.height);
    bool hit = false;  // a 2-pixel-wide line within a pixel of the projected point
    for (int dr = -2; dr <= 2 && !hit; ++dr)
      for (int dc = -2; dc <= 2 && !hit; ++dc) {
        const Pixel q = {std::clamp(col + dc, 0, int(view.width) - 1),
                         std::clamp(row + dr, 0, int(view.height) - 1)};
        const uint8_t* px = at(rgba, view.width, q);
        hit = px[1] > 200 && px[0] < 200 && px[2] < 150;  // the Out colour: bright green
      }
    found += hit;
  }
  EXPECT_EQ(found, samples);
}

TEST_F(Observer, TheCameraViewIsTheSameWithAnObserver) {
  const Camera cam = articleCamera();
  scene::LatticeSceneOptions small;
  small.latticeHalfCount = 2;
  small.pointsPerSphere = 64;
  const scene::PointScene scene = scene::makeLatticeScene(small);
  const gpu::CullParams cull = gpu::makeCullParams(cam, 0.0f);
  const gpu::ViewSettings view = smallView();
  gpu::Renderer renderer(ctx());
  gpu::Points points(ctx());
  points.set(scene.points);
  renderer.run({.points = &points, .cull = cull, .view = view});
  const std::vector<uint8_t> plain(renderer.pixels().begin(), renderer.pixels().end());
  const gpu::ObserverView ov =
      gpu::makeObserverView(cam, cull, view, scene.boundsMin, scene.boundsMax);
  const auto f = renderer.run({.points = &points, .cull = cull, .view = view, .observer = &ov});
  EXPECT_EQ(f.stats.pointsIn, scene.points.size());
  const std::vector<uint8_t> withObserver(renderer.pixels().begin(), renderer.pixels().end());
  EXPECT_EQ(plain, withObserver);
  // And the observer saw both kinds of point.
  int warm = 0, blue = 0;
  const auto rgba = renderer.observerPixels();
  for (size_t i = 0; i < rgba.size(); i += 4) {
    warm += rgba[i] > 200 && rgba[i + 2] < 80;
    blue += rgba[i + 2] > 60 && rgba[i] < 40;
  }
  EXPECT_GT(warm, 20);
  EXPECT_GT(blue, 20);
}

// Objects: the observer draws every object's mesh, kept ones warm and culled ones dim blue by the
// main camera's objects cull (cull_object_classify.glsl), where its projection puts them.
TEST_F(Observer, KeptAndCulledObjectsGetTheirColoursWherePredicted) {
  const Camera cam = articleCamera();
  const gpu::ObserverView ov = sideObserver(cam);
  const Pixel front = {90, 50}, behind = {40, 48};
  const glm::dvec3 pf = worldAtPixelCentre(ov.camera, ov.view, front, 10.0);
  const glm::dvec3 pb = worldAtPixelCentre(ov.camera, ov.view, behind, 10.0);
  const float r = 0.25f;  // about 2 pixels at 10 units in a 97-pixel-high 60-degree view
  // The article's object test on the CPU: d > t - r keeps, with a margin either way.
  ASSERT_GT(glm::dot(pf - cam.eye, out(cam.R)), 2.0 * r);
  ASSERT_LT(glm::dot(pb - cam.eye, out(cam.R)), -2.0 * r);
  const std::vector<glm::vec4> spheres = {glm::vec4(glm::vec3(pf), r), glm::vec4(glm::vec3(pb), r)};
  const std::vector<uint32_t> ids = {scene::kMeshCube, scene::kMeshCube};
  const scene::MeshLibrary meshes = scene::makeMeshLibrary();
  gpu::Objects objects(ctx(), meshes);
  objects.set(spheres, ids);
  gpu::Renderer renderer(ctx());
  gpu::Points none(ctx());  // no points: the meshes and (none here) the lines
  const gpu::ObjectResult of = *renderer
                                    .run({.points = &none,
                                          .objects = &objects,
                                          .cull = gpu::makeCullParams(cam, 0.0f),
                                          .objectCull = gpu::makeObjectCameraParams(cam, 0.0f),
                                          .path = gpu::DrawPath::PerObjectFallback,
                                          .view = smallView(),
                                          .observer = &ov})
                                    .objects;
  EXPECT_EQ(of.stats.kept, 1u);
  EXPECT_EQ(of.stats.culled, 1u);

  const auto rgba = renderer.observerPixels();
  ASSERT_EQ(rgba.size(), size_t(ov.view.width) * ov.view.height * 4);
  // Within a pixel of each predicted centre: the object's colour; far from both: nothing.
  int warm = 0, blue = 0, stray = 0;
  for (int row = 0; row < int(ov.view.height); ++row)
    for (int col = 0; col < int(ov.view.width); ++col) {
      const uint8_t* px = at(rgba, ov.view.width, {col, row});
      const bool nearFront = std::abs(col - front.col) <= 1 && std::abs(row - front.row) <= 1;
      const bool nearBehind = std::abs(col - behind.col) <= 1 && std::abs(row - behind.row) <= 1;
      const bool farFromBoth = std::max(std::abs(col - front.col), std::abs(row - front.row)) > 6 &&
                               std::max(std::abs(col - behind.col), std::abs(row - behind.row)) > 6;
      if (nearFront) warm += px[0] > 150 && px[2] < 80;
      if (nearBehind) blue += px[2] > 50 && px[0] < 40 && px[2] > px[1];
      if (farFromBoth) stray += lit(px);
    }
  EXPECT_EQ(warm, 9) << "kept object: warm around pixel (90, 50)";
  EXPECT_EQ(blue, 9) << "culled object: dim blue around pixel (40, 48)";
  EXPECT_EQ(stray, 0);
}

TEST_F(Observer, TheCameraViewOfObjectsIsTheSameWithAnObserver) {
  const Camera cam = articleCamera();
  const scene::MeshLibrary meshes = scene::makeMeshLibrary();
  std::vector<glm::vec4> spheres;
  std::vector<uint32_t> ids;
  for (int i = 0; i < 40; ++i) {
    const float a = 0.157f * float(i);
    spheres.push_back({6.0f * std::cos(a), 0.3f * float(i % 7) - 1.0f, 6.0f * std::sin(a), 0.6f});
    ids.push_back(uint32_t(i % 3));
  }
  scene::LatticeSceneOptions small;
  small.latticeHalfCount = 2;
  small.pointsPerSphere = 64;
  const scene::PointScene scene = scene::makeLatticeScene(small);
  gpu::Objects objects(ctx(), meshes);
  objects.set(spheres, ids);
  gpu::Renderer renderer(ctx());
  gpu::Points points(ctx());
  points.set(scene.points);
  const gpu::CullParams cull = gpu::makeCullParams(cam, 0.0f);
  const gpu::ObjectCameraParams op = gpu::makeObjectCameraParams(cam, 0.0f);
  const gpu::ViewSettings view = smallView();
  for (const gpu::DrawPath path :
       {gpu::DrawPath::IndirectCount, gpu::DrawPath::PerObjectFallback}) {
    if (!objects.supports(path)) continue;
    gpu::FrameDesc frame = {.points = &points,
                            .objects = &objects,
                            .cull = cull,
                            .objectCull = op,
                            .path = path,
                            .view = view};
    const gpu::ObjectResult plainFrame = *renderer.run(frame).objects;
    const std::vector<uint8_t> plain(renderer.pixels().begin(), renderer.pixels().end());
    const gpu::ObserverView ov =
        gpu::makeObserverView(cam, cull, view, glm::vec3(-8), glm::vec3(8));
    frame.observer = &ov;
    const gpu::ObjectResult observerFrame = *renderer.run(frame).objects;
    const std::vector<uint8_t> withObserver(renderer.pixels().begin(), renderer.pixels().end());
    EXPECT_EQ(plain, withObserver) << gpu::drawPathName(path);
    EXPECT_EQ(plainFrame.stats.kept, observerFrame.stats.kept);
    EXPECT_GT(observerFrame.stats.kept, 0u);
    EXPECT_GT(observerFrame.stats.culled, 0u);
    // The observer saw kept and culled objects (and points) in both colours.
    int warm = 0, blue = 0;
    const auto rgba = renderer.observerPixels();
    for (size_t i = 0; i < rgba.size(); i += 4) {
      warm += rgba[i] > 150 && rgba[i + 2] < 80;
      blue += rgba[i + 2] > 50 && rgba[i] < 40;
    }
    EXPECT_GT(warm, 20);
    EXPECT_GT(blue, 20);
  }
}

}  // namespace
}  // namespace lookout::test

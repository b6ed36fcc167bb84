// Mixed frames (points and objects in one image and one depth buffer) and OBJ meshes.
#include "gpu/renderer.h"
#include "math/camera.h"
#include "scene/mesh_file.h"
#include "scene/object_scenes.h"
#include "support/gpu_fixture.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <stdexcept>
#include <vector>

namespace lookout::test {
namespace {

using Mixed = GpuTest;
using gpu::DrawPath;

const std::string kData = LOOKOUT_TEST_DATA;

std::vector<uint8_t> pixelAt(std::span<const uint8_t> rgba, uint32_t width, uint32_t x,
                             uint32_t y) {
  const size_t i = (size_t(y) * width + x) * 4;
  return {rgba[i], rgba[i + 1], rgba[i + 2], rgba[i + 3]};
}

gpu::ViewSettings view64() {
  gpu::ViewSettings v;
  v.width = 64;
  v.height = 48;
  v.depthNear = 0.0f;
  v.depthFar = 20.0f;
  v.pointSize = 9.0f;
  return v;
}

// A camera at the origin looking along +z; one cube of radius 1 straight ahead at z = 10.
struct Stage {
  Camera camera = makeCamera({0, 0, 0}, {0, 0, 1});
  scene::MeshLibrary meshes = scene::makeMeshLibrary();
  std::vector<glm::vec4> spheres = {{0, 0, 10, 1}};
  std::vector<uint32_t> ids = {scene::kMeshCube};
};

struct MixedImage {
  std::vector<uint8_t> pixels;
  gpu::FrameResult points;
  gpu::ObjectResult objects;
};

MixedImage renderMixed(gpu::Context& ctx, const Stage& s, std::vector<glm::vec4> points,
                       DrawPath path) {
  gpu::Renderer renderer(ctx);
  gpu::Points uploaded(ctx);
  gpu::Objects objects(ctx, s.meshes);
  uploaded.set(points);
  objects.set(s.spheres, s.ids);
  MixedImage m;
  m.points = renderer.run({.points = &uploaded,
                           .objects = &objects,
                           .cull = gpu::makeCullParams(s.camera, 0.0f),
                           .objectCull = gpu::makeObjectCameraParams(s.camera, 0.0f),
                           .path = path,
                           .view = view64()});
  m.objects = *m.points.objects;
  m.pixels.assign(renderer.pixels().begin(), renderer.pixels().end());
  return m;
}

TEST_F(Mixed, WithoutPointsDrawsTheSameImageAsAFrameOfObjectsOnly) {
  const Stage s;
  gpu::Objects objects(ctx(), s.meshes);
  gpu::Renderer alone(ctx());
  objects.set(s.spheres, s.ids);
  const gpu::ObjectResult a = *alone
                                   .run({.objects = &objects,
                                         .objectCull = gpu::makeObjectCameraParams(s.camera, 0.0f),
                                         .path = DrawPath::IndirectCount,
                                         .view = view64()})
                                   .objects;
  for (const DrawPath path : {DrawPath::IndirectCount, DrawPath::PerObjectFallback}) {
    const MixedImage m = renderMixed(ctx(), s, {}, path);
    EXPECT_EQ(m.objects.stats.kept, a.stats.kept);
    EXPECT_EQ(m.objects.drawCount, 1u);
    EXPECT_EQ(m.objects.drawCalls, 1u);
    ASSERT_EQ(m.pixels.size(), alone.pixels().size());
    EXPECT_TRUE(std::equal(m.pixels.begin(), m.pixels.end(), alone.pixels().begin()))
        << gpu::drawPathName(path) << ": the mixed frame drew the objects differently";
  }
}

// One renderer runs frames of other parts in turn (two sets of points, with and without the
// objects, the objects alone): each image is the one a fresh renderer draws of that frame, so
// nothing bound for the last frame's parts leaks into the next.
TEST_F(Mixed, FramesOfOtherPartsInTurnDrawWhatAFreshRendererDraws) {
  const Stage s;
  gpu::Points a(ctx()), b(ctx());
  a.set(std::vector<glm::vec4>{{0, 0, 5, 1}, {1.5f, 0.5f, 6, 1}});
  b.set(std::vector<glm::vec4>{{-1.5f, -0.5f, 4, 1}});
  gpu::Objects objects(ctx(), s.meshes);
  objects.set(s.spheres, s.ids);
  const auto frame = [&](const gpu::Points* points, const gpu::Objects* o) {
    return gpu::FrameDesc{.points = points,
                          .objects = o,
                          .cull = gpu::makeCullParams(s.camera, 0.0f),
                          .objectCull = gpu::makeObjectCameraParams(s.camera, 0.0f),
                          .view = view64(),
                          .raster = gpu::RasterKind::Auto};
  };
  const auto image = [](const gpu::Renderer& r) {
    return std::vector<uint8_t>(r.pixels().begin(), r.pixels().end());
  };
  gpu::Renderer one(ctx());
  std::vector<std::vector<uint8_t>> images;
  for (const gpu::FrameDesc& f :
       {frame(&a, nullptr), frame(&b, &objects), frame(nullptr, &objects), frame(&a, &objects)}) {
    one.run(f);
    gpu::Renderer fresh(ctx());
    fresh.run(f);
    images.push_back(image(one));
    EXPECT_TRUE(images.back() == image(fresh)) << "frame " << images.size();
  }
  for (size_t i = 1; i < images.size(); ++i) EXPECT_FALSE(images[i] == images[i - 1]) << i;
  gpu::CullOutput survivors;
  EXPECT_THROW(one.run({.objects = &objects, .survivors = &survivors}), std::invalid_argument);
}

TEST_F(Mixed, PointsAndMeshesShareOneDepthBuffer) {
  const Stage s;
  const MixedImage meshOnly = renderMixed(ctx(), s, {}, DrawPath::IndirectCount);
  // A point nearer than the cube covers it at the image centre; one farther is hidden by it
  // there (its 9-pixel square is larger than the cube and shows around it); one behind the eye is
  // culled and draws nothing.
  const MixedImage nearer = renderMixed(ctx(), s, {{0, 0, 5, 1}}, DrawPath::IndirectCount);
  const MixedImage farther = renderMixed(ctx(), s, {{0, 0, 15, 1}}, DrawPath::IndirectCount);
  const MixedImage behind = renderMixed(ctx(), s, {{0, 0, -5, 1}}, DrawPath::IndirectCount);
  const auto centre = [](const MixedImage& m) { return pixelAt(m.pixels, 64, 32, 24); };
  const std::vector<uint8_t> background = pixelAt(meshOnly.pixels, 64, 0, 0);
  EXPECT_NE(centre(meshOnly), background) << "the cube is not at the image centre";
  EXPECT_NE(centre(nearer), centre(meshOnly)) << "the nearer point is not drawn over the cube";
  EXPECT_EQ(centre(farther), centre(meshOnly)) << "the farther point shows through the cube";
  EXPECT_TRUE(behind.pixels == meshOnly.pixels);
  EXPECT_EQ(nearer.points.stats.kept, 1u);
  EXPECT_EQ(behind.points.stats.kept, 0u);
  EXPECT_EQ(behind.points.stats.culled, 1u);
  EXPECT_EQ(nearer.objects.stats.kept, 1u);
}

TEST_F(Mixed, CullsObjectsBehindTheEyeInTheSameFrame) {
  Stage s;
  s.spheres = {{0, 0, 10, 1}, {0, 0, -10, 1}, {0, 0, -0.5f, 1}};  // ahead, behind, straddling
  s.ids = {0, 1, 2};
  const MixedImage m = renderMixed(ctx(), s, {{0, 0, 5, 1}}, DrawPath::IndirectCount);
  EXPECT_EQ(m.objects.stats.objectsIn, 3u);
  EXPECT_EQ(m.objects.stats.kept, 2u);
  EXPECT_EQ(m.objects.stats.culled, 1u);
}

TEST_F(Mixed, ObjMeshRendersAsAnObject) {
  const std::string path = kData + "/tetra.obj";
  scene::ObjectScene scene = scene::makeMeshFileScene(path, scene::readMeshFile(path));
  ASSERT_EQ(scene.objects.spheres.size(), 1u);
  Stage s;
  s.meshes = scene.meshes;
  s.spheres = {{0, 0, 6, 2}};
  s.ids = scene.objects.meshIds;
  const MixedImage m = renderMixed(ctx(), s, {}, DrawPath::PerObjectFallback);
  EXPECT_EQ(m.objects.stats.kept, 1u);
  const std::vector<uint8_t> background = pixelAt(m.pixels, 64, 0, 0);
  EXPECT_NE(pixelAt(m.pixels, 64, 32, 24), background) << "the tetrahedron is not drawn";
}

TEST(MeshFile, LoadsTheTrianglesIntoTheUnitBallWoundOutward) {
  scene::MeshLibrary lib = scene::makeMeshLibrary();
  const size_t before = lib.meshes.size();
  const std::string path = kData + "/tetra.obj";
  const scene::MeshFileData data = scene::readMeshFile(path);
  EXPECT_EQ(data.triangles(), 4u);
  EXPECT_EQ(data.formatName, "OBJ");
  const scene::MeshObjects m = scene::addMeshParts(lib, data, path, false);
  ASSERT_EQ(m.meshIds.size(), 1u);
  EXPECT_EQ(m.meshIds[0], before);
  EXPECT_NEAR(m.spheres[0].w, std::sqrt(3.0f), 1e-6f);
  EXPECT_EQ(glm::vec3(m.spheres[0]), glm::vec3(0.0f));
  const scene::Mesh& mesh = lib.meshes[m.meshIds[0]];
  EXPECT_EQ(mesh.name, "tetra.obj");
  ASSERT_EQ(mesh.indexCount, 12u);
  for (uint32_t t = 0; t < mesh.indexCount; t += 3) {
    glm::vec3 v[3];
    for (int k = 0; k < 3; ++k)
      v[k] = glm::vec3(lib.vertices[mesh.vertexOffset + lib.indices[mesh.firstIndex + t + k]]);
    for (const glm::vec3& p : v) EXPECT_LE(glm::length(p), 1.0f + 1e-6f);
    EXPECT_GT(glm::dot(glm::cross(v[1] - v[0], v[2] - v[0]), v[0] + v[1] + v[2]), 0.0f)
        << "triangle " << t / 3 << " faces inward";
  }
}

TEST(MeshFile, QuadsAreTriangulated) {
  const std::string path = std::string(LOOKOUT_TEST_OUT) + "/quad.obj";
  std::ofstream(path) << "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n";
  EXPECT_EQ(scene::readMeshFile(path).triangles(), 2u);
}

TEST(MeshFile, BadFilesThrowNamingTheFileAndTheReason) {
  scene::MeshLibrary lib;
  const auto message = [&](const std::string& path) {
    try {
      scene::addMeshParts(lib, scene::readMeshFile(path), path, false);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no throw");
  };
  const std::string bad = message(kData + "/bad_face.obj");
  EXPECT_NE(bad.find("bad_face.obj"), std::string::npos) << bad;
  EXPECT_EQ(bad.find('\n'), std::string::npos) << bad;
  const std::string missing = message(kData + "/no_such.obj");
  EXPECT_NE(missing.find("no_such.obj"), std::string::npos) << missing;
  const std::string empty = std::string(LOOKOUT_TEST_OUT) + "/empty.obj";
  std::ofstream(empty) << "# nothing\n";
  EXPECT_NE(message(empty).find("empty.obj: "), std::string::npos) << message(empty);
  EXPECT_TRUE(lib.meshes.empty());
}

TEST(ObjectScenes, NamedScenesHaveObjectsAndMixHasPointsToo) {
  const auto objects = scene::makeNamedObjectScene("objects:123");
  ASSERT_TRUE(objects);
  EXPECT_EQ(objects->objects.spheres.size(), 123u);
  EXPECT_TRUE(objects->points.points.empty());
  const auto mix = scene::makeNamedObjectScene("mix");
  ASSERT_TRUE(mix);
  EXPECT_GT(mix->points.points.size(), 0u);
  EXPECT_GT(mix->objects.spheres.size(), 0u);
  for (const glm::vec4& s : mix->objects.spheres) EXPECT_GE(s.y - s.w, -2.0f - 1e-4f);
  // The default mixes the lattice of point spheres with meshes at its empty corners.
  const auto def = scene::makeNamedObjectScene("default");
  ASSERT_TRUE(def);
  EXPECT_EQ(def->points.points.size(), scene::makeLatticeScene().points.size());
  EXPECT_GT(def->objects.spheres.size(), 100u);
  EXPECT_FALSE(scene::makeNamedObjectScene("lattice"));
  EXPECT_THROW(scene::makeNamedObjectScene("objects:0"), std::invalid_argument);
  EXPECT_THROW(scene::makeNamedObjectScene("objects:x"), std::invalid_argument);
}

}  // namespace
}  // namespace lookout::test

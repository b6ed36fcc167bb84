// The camera's outputs beside its colour (gpu/pixel_readback.h, image/depth_image.h): a
// transparent background, the final depth back to distances along Out, and each pixel's point
// by its input index, with both rasterizers and with a mesh in front of points.
#include "gpu/renderer.h"
#include "image/depth_image.h"
#include "math/angles.h"
#include "math/camera.h"
#include "scene/meshes.h"
#include "support/gpu_fixture.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

namespace lookout::test {
namespace {

using Outputs = GpuTest;
using gpu::RasterKind;

constexpr uint32_t kW = 64, kH = 48;

gpu::ViewSettings smallView(float pointSize = 1.0f) {
  gpu::ViewSettings v;
  v.width = kW;
  v.height = kH;
  v.pointSize = pointSize;
  v.depthNear = 0.0f;
  v.depthFar = 12.0f;
  return v;
}

// A world point (the camera at the origin looking along +z, Up +y, Right +x) that lands on the
// centre of pixel (col, row) at distance z along Out, by the pinhole model of
// docs/conventions.md: tan(fov/2) is half the image height at distance 1.
glm::vec4 atPixel(uint32_t col, uint32_t row, double z) {
  const double t = std::tan(kPi / 6), aspect = double(kW) / kH;
  const double x = ((col + 0.5) / kW * 2 - 1) * z * t * aspect;
  const double y = -((row + 0.5) / kH * 2 - 1) * z * t;
  return {float(x), float(y), float(z), 1.0f};
}

struct Known {
  uint32_t col, row;
  double z;
};
// Index 3 is hidden behind index 4 at the same pixel; the others stand alone.
const std::vector<Known> kKnown = {{10, 10, 2.0}, {40, 30, 5.0}, {20, 35, 9.5},
                                   {50, 12, 7.0}, {50, 12, 3.0}, {5, 40, 1.25}};

std::vector<glm::vec4> knownPoints() {
  std::vector<glm::vec4> p;
  for (const Known& k : kKnown) p.push_back(atPixel(k.col, k.row, k.z));
  return p;
}

struct Shot {
  std::vector<uint8_t> rgba;
  std::vector<float> viewZ;
  std::vector<uint32_t> indices;
};

// `frame` from the camera at the origin looking along +z, in `view`.
Shot shoot(gpu::Renderer& r, gpu::FrameDesc frame, const gpu::ViewSettings& view) {
  const Camera cam = makeCamera({0, 0, 0}, {0, 0, 1});
  frame.cull = gpu::makeCullParams(cam, 0.0f);
  frame.view = view;
  r.run(frame);
  Shot s;
  s.rgba.assign(r.pixels().begin(), r.pixels().end());
  s.viewZ = image::viewDepths(r.depthTexels(), r.depthFormat() != VK_FORMAT_D32_SFLOAT,
                              gpu::projection(view));
  s.indices.assign(r.pixelIndices().begin(), r.pixelIndices().end());
  return s;
}

size_t at(uint32_t col, uint32_t row) {
  return size_t(row) * kW + col;
}

const RasterKind kRasters[] = {RasterKind::Pipeline, RasterKind::Compute, RasterKind::Compute32};

TEST_F(Outputs, TransparentBackgroundIsAlphaZeroExactlyWhereNothingWasDrawn) {
  for (const RasterKind kind : kRasters) {
    SCOPED_TRACE(gpu::rasterKindName(kind));
    gpu::Renderer r(ctx());
    gpu::Points points(ctx());
    points.set(knownPoints());
    gpu::ViewSettings view = smallView();
    const Shot opaque = shoot(r, {.points = &points, .raster = kind}, view);
    view.background.a = 0.0f;
    const Shot clear = shoot(r, {.points = &points, .raster = kind}, view);
    std::vector<bool> drawn(kW * kH, false);
    for (const Known& k : kKnown) drawn[at(k.col, k.row)] = true;
    for (size_t i = 0; i < drawn.size(); ++i) {
      ASSERT_EQ(clear.rgba[4 * i + 3], drawn[i] ? 255 : 0) << "pixel " << i;
      ASSERT_EQ(opaque.rgba[4 * i + 3], 255) << "pixel " << i;
      for (int c = 0; c < 3; ++c) ASSERT_EQ(clear.rgba[4 * i + c], opaque.rgba[4 * i + c]);
    }
  }
}

TEST_F(Outputs, DepthReadsBackEachPointsDistanceAlongOut) {
  for (const RasterKind kind : kRasters) {
    SCOPED_TRACE(gpu::rasterKindName(kind));
    gpu::Renderer r(ctx());
    gpu::Points points(ctx());
    points.set(knownPoints());
    const Shot s =
        shoot(r, {.points = &points, .raster = kind, .readback = {true, false}}, smallView());
    const image::DepthImage d = image::quantizeDepths(s.viewZ);
    EXPECT_EQ(d.drawn, kKnown.size() - 1);  // two points share a pixel
    EXPECT_NEAR(d.nearZ, 1.25, 1e-4);
    EXPECT_NEAR(d.farZ, 9.5, 1e-3);
    const double step = (d.farZ - d.nearZ) / 65534;
    for (size_t i = 0; i < kKnown.size(); ++i) {
      if (i == 3) continue;  // hidden by 4
      const size_t p = at(kKnown[i].col, kKnown[i].row);
      // The float depth buffer's own error is far below the 16-bit step at these distances.
      EXPECT_NEAR(s.viewZ[p], kKnown[i].z, step / 4) << "point " << i;
      EXPECT_NEAR(image::depthOfValue(d.values[p], d.nearZ, d.farZ), kKnown[i].z, step)
          << "point " << i;
    }
    EXPECT_TRUE(std::isnan(s.viewZ[at(0, 0)]));
    EXPECT_EQ(d.values[at(0, 0)], 0);
  }
}

TEST_F(Outputs, IndicesNameTheNearestPointOfEachPixel) {
  for (const RasterKind kind : kRasters) {
    SCOPED_TRACE(gpu::rasterKindName(kind));
    gpu::Renderer r(ctx());
    gpu::Points points(ctx());
    points.set(knownPoints());
    const Shot s =
        shoot(r, {.points = &points, .raster = kind, .readback = {false, true}}, smallView());
    std::vector<uint32_t> expected(kW * kH, gpu::kRasterEmpty);
    for (uint32_t i = 0; i < kKnown.size(); ++i)
      if (i != 3) expected[at(kKnown[i].col, kKnown[i].row)] = i;
    EXPECT_EQ(s.indices, expected);
  }
}

TEST_F(Outputs, IndicesAreGlobalAcrossChunkSeams) {
  // Many points, one per pixel of a band, drawn across chunks of 2 segments: every pixel names
  // its own point whatever chunk it came from.
  std::vector<glm::vec4> points;
  std::vector<uint32_t> expected(kW * kH, gpu::kRasterEmpty);
  for (uint32_t row = 0; row < kH; row += 2)
    for (uint32_t col = 0; col < kW; ++col) {
      expected[at(col, row)] = uint32_t(points.size());
      points.push_back(atPixel(col, row, 3.0 + 0.01 * col));
    }
  for (const RasterKind kind : kRasters) {
    SCOPED_TRACE(gpu::rasterKindName(kind));
    gpu::Renderer r(ctx());
    gpu::Points uploaded(ctx());
    gpu::CullLimits limits = gpu::cullLimitsOf(ctx());
    limits.maxBindingBytes =
        2 * gpu::kPointsPerSegment * sizeof(glm::vec4);  // a seam every 2 segments
    limits.maxGroups = 2;
    uploaded.setLimits(limits);
    uploaded.set(points);
    ASSERT_GT(uploaded.chunks().size(), 1u);
    EXPECT_EQ(shoot(r, {.points = &uploaded, .raster = kind, .readback = {true, true}}, smallView())
                  .indices,
              expected);
  }
}

TEST_F(Outputs, AMeshInFrontHidesThePointsIndicesAndCountsInTheDepth) {
  // A cube of radius 1 at z = 10 fills the image centre; points at the centre: one in front of
  // it (index 0, kept), one behind it (index 1, hidden), and one off the cube (index 2).
  const scene::MeshLibrary meshes = scene::makeMeshLibrary();
  const std::vector<glm::vec4> spheres = {{0, 0, 10, 1}};
  const std::vector<uint32_t> ids = {scene::kMeshCube};
  const std::vector<glm::vec4> points = {atPixel(31, 23, 5.0), atPixel(33, 25, 15.0),
                                         atPixel(2, 2, 4.0)};
  for (const RasterKind kind : kRasters) {
    SCOPED_TRACE(gpu::rasterKindName(kind));
    gpu::Renderer r(ctx());
    gpu::Points uploaded(ctx());
    gpu::Objects objects(ctx(), meshes);
    uploaded.set(points);
    objects.set(spheres, ids);
    const Camera cam = makeCamera({0, 0, 0}, {0, 0, 1});
    gpu::ViewSettings view = smallView();
    view.farPlane = 50.0f;
    const Shot s = shoot(r,
                         {.points = &uploaded,
                          .objects = &objects,
                          .objectCull = gpu::makeObjectCameraParams(cam, 0.0f),
                          .path = gpu::DrawPath::PerObjectFallback,
                          .raster = kind,
                          .readback = {true, true}},
                         view);
    EXPECT_EQ(s.indices[at(31, 23)], 0u);
    EXPECT_EQ(s.indices[at(33, 25)], gpu::kRasterEmpty) << "the point behind the cube";
    EXPECT_EQ(s.indices[at(2, 2)], 2u);
    EXPECT_NEAR(s.viewZ[at(31, 23)], 5.0, 1e-4);
    // The cube's front face is at z = 10 - 1/sqrt(3)..10 (its bounding sphere has radius 1).
    EXPECT_GT(s.viewZ[at(33, 25)], 9.0);
    EXPECT_LT(s.viewZ[at(33, 25)], 10.0);
    EXPECT_EQ(s.indices[at(32, 26)], gpu::kRasterEmpty) << "a pixel of the cube alone";
    EXPECT_FALSE(std::isnan(s.viewZ[at(32, 26)]));
  }
}

}  // namespace
}  // namespace lookout::test

#include "app/verify/verify_raster_scenes.h"

#include <cmath>
#include <limits>
#include <random>

namespace lookout::app {

namespace {

struct Random {
  std::mt19937 rng;
  double unit() { return double(rng() >> 5) * (1.0 / 134217728.0); }  // [0, 1)
  double range(double lo, double hi) { return lo + (hi - lo) * unit(); }
};

glm::vec4 world(const Camera& cam, glm::dvec3 v) {
  return {glm::vec3(cam.eye + v.x * right(cam.R) + v.y * up(cam.R) + v.z * out(cam.R)), 1.0f};
}

// The view-space point at depth z that projects to framebuffer position (col, row) (in pixels,
// (0, 0) the image's top-left corner), by the formula of docs/conventions.md.
glm::dvec3 viewAt(const gpu::ViewSettings& v, double col, double row, double z) {
  const double t = std::tan(v.fovYRadians / 2), aspect = double(v.width) / v.height;
  return {(2.0 * col / v.width - 1.0) * z * t * aspect, (1.0 - 2.0 * row / v.height) * z * t, z};
}

gpu::ViewSettings viewOf(uint32_t w, uint32_t h) {
  gpu::ViewSettings v;
  v.width = w;
  v.height = h;
  v.depthNear = 0;
  v.depthFar = 12;
  return v;
}

// Uniform over the image and a margin around it, depths 0.5 to 12, with NaN / Inf and points
// behind the camera among them.
RasterScene sparse(Random& r, const Camera& cam) {
  RasterScene s{"sparse", {}, viewOf(161, 97), gpu::makeCullParams(cam, 0.0f), {1, 2}};
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  for (int i = 0; i < 3000; ++i) {
    const glm::dvec3 v = viewAt(s.view, r.range(-3, 164), r.range(-3, 100), r.range(0.5, 12));
    glm::vec4 p = world(cam, i % 97 == 5 ? -v : v);
    if (i % 89 == 7) p[r.rng() % 3] = r.rng() % 2 ? nan : (r.rng() % 2 ? inf : -inf);
    s.points.push_back(p);
  }
  return s;
}

// Many points per pixel and exact duplicates (equal depths that only the payload can order), some
// copied from the far end of the input, so the tie crosses segments and chunks.
RasterScene denseTies(Random& r, const Camera& cam) {
  RasterScene s{"dense ties", {}, viewOf(64, 48), gpu::makeCullParams(cam, 0.0f), {1, 2, 5, 8}};
  const size_t n = 20000;
  for (size_t i = 0; i < n; ++i)
    s.points.push_back(world(cam, {r.range(-0.3, 0.3), r.range(-0.3, 0.3), r.range(3.7, 4.3)}));
  for (size_t i = 0; i + 3 < n; i += 5) s.points[i + 2] = s.points[i + 1] = s.points[i];
  for (size_t i = 3; i < n / 2; i += 11) s.points[n - 1 - i] = s.points[i];
  return s;
}

// Framebuffer positions on pixel corners, edges and centres (steps of half a pixel), and half a
// subpixel (of an 8-bit subpixel grid) off them, where the snap rounds to even; the point sizes
// put the square's edges on pixel centres too.
RasterScene pixelEdges(const Camera& cam) {
  RasterScene s{"pixel edges", {}, viewOf(40, 30), gpu::makeCullParams(cam, 0.0f), {1, 2, 5, 8}};
  for (int j = 0; j <= 60; j += 3)
    for (int k = 0; k <= 80; k += 3) {
      const double z = 1.0 + 0.25 * ((j + k) % 5);
      s.points.push_back(world(cam, viewAt(s.view, 0.5 * k, 0.5 * j, z)));
      s.points.push_back(world(cam, viewAt(s.view, 0.5 * k + 1.0 / 512, 0.5 * j - 1.0 / 512, z)));
    }
  return s;
}

// Depths within a few ulps of the projection's near and far planes and between the eye and the
// near plane (kept by the cull, clipped by the raster), and points on the image's sides
// (|x_clip| == w_clip).
RasterScene nearAndFar(Random& r, const Camera& cam) {
  RasterScene s{"near/far planes", {}, viewOf(96, 54), gpu::makeCullParams(cam, 0.0f), {1, 3}};
  s.view.nearPlane = 0.05f;
  s.view.farPlane = 20.0f;
  const double w = s.view.width, h = s.view.height;
  for (int k = -16; k <= 16; ++k)
    for (const double plane : {double(s.view.nearPlane), double(s.view.farPlane)})
      for (int i = 0; i < 8; ++i)
        s.points.push_back(
            world(cam, viewAt(s.view, r.range(0, w), r.range(0, h), plane * (1 + k * 6e-8))));
  for (int i = 0; i < 200; ++i)
    s.points.push_back(world(cam, viewAt(s.view, r.range(0, w), r.range(0, h), r.range(0, 0.05))));
  for (int i = 0; i < 200; ++i) {
    const double edge = (i % 4 < 2) ? 0.0 : 1.0, along = r.unit();
    const double col = i % 2 ? edge * w : along * w, row = i % 2 ? along * h : edge * h;
    s.points.push_back(world(cam, viewAt(s.view, col, row, r.range(0.5, 15))));
  }
  return s;
}

// Coordinates that are not numbers or overflow in the projection, among ordinary points.
RasterScene nonFinite(Random& r, const Camera& cam) {
  RasterScene s{"NaN/Inf/huge", {}, viewOf(64, 48), gpu::makeCullParams(cam, 0.0f), {2}};
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  const float big = std::numeric_limits<float>::max(), tiny = 1e-30f;
  const glm::vec3 e(cam.eye);
  for (int i = 0; i < 600; ++i) {
    const glm::vec4 p = world(cam, viewAt(s.view, r.range(0, 64), r.range(0, 48), r.range(1, 9)));
    s.points.push_back(p);
    glm::vec4 q = p;
    q[i % 3] = std::array<float, 6>{nan, inf, -inf, big, -big, tiny}[(i / 3) % 6];
    s.points.push_back(q);
  }
  for (const glm::dvec3 v :
       {glm::dvec3(1e30, 0, 1), glm::dvec3(0, -1e30, 1), glm::dvec3(0, 0, 3e38),
        glm::dvec3(0.1, 0.1, 1e-30), glm::dvec3(1e-38, 1e-38, 1e-38)})
    s.points.push_back(world(cam, v));
  s.points.push_back({e, 1.0f});  // the eye itself
  return s;
}

// The frustum cull (near 0.05, far 6, the view's field of view and aspect) and chunks of three
// segments: the raster's per-chunk dispatches see the cull's seams.
RasterScene frustumSeams(Random& r, const Camera& cam) {
  gpu::ViewSettings v = viewOf(96, 54);
  const gpu::CullParams params = gpu::makeCullParams(
      cam, CullSettings{CullMode::Frustum, 0.05f, 6.0f, v.fovYRadians, 96.0 / 54.0});
  RasterScene s{"frustum, chunk seams", {}, v, params, {2, 5}, true};
  const glm::dvec3 centre = cam.eye + 4.0 * out(cam.R);
  for (int i = 0; i < 5000; ++i)
    s.points.push_back(
        {glm::vec3(centre + 4.0 * glm::dvec3(r.range(-1, 1), r.range(-1, 1), r.range(-1, 1))),
         1.0f});
  return s;
}

}  // namespace

std::vector<RasterScene> makeRasterScenes(uint32_t seed, const Camera& cam) {
  Random r{std::mt19937(seed)};
  std::vector<RasterScene> scenes;
  scenes.push_back(sparse(r, cam));
  scenes.push_back(denseTies(r, cam));
  scenes.push_back(pixelEdges(cam));
  scenes.push_back(nearAndFar(r, cam));
  scenes.push_back(nonFinite(r, cam));
  scenes.push_back(frustumSeams(r, cam));
  return scenes;
}

}  // namespace lookout::app

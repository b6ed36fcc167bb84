#include "gpu/observer_view.h"

#include <algorithm>
#include <cmath>

namespace lookout::gpu {

namespace {

void line(std::vector<glm::vec4>& v, const glm::dvec3& a, const glm::dvec3& b, uint kind) {
  v.emplace_back(glm::vec3(a), float(kind));
  v.emplace_back(glm::vec3(b), float(kind));
}

// The rectangle the view projects at distance z along Out: corners eye + z Out +- hx Right
// +- hy Up (halfExtent: z tan(fov/2) for a perspective view, W/2 for an orthographic one), in the
// order (+,+) (-,+) (-,-) (+,-).
void corners(glm::dvec3 c[4], const Camera& cam, double z, const ViewSettings& view) {
  const glm::dvec3 o = out(cam.R), r = right(cam.R), u = up(cam.R);
  const double sx[4] = {1, -1, -1, 1}, sy[4] = {1, 1, -1, -1};
  if (view.orthoWidth > 0) {
    const glm::dvec2 h = halfExtent(view, z);
    for (int i = 0; i < 4; ++i) c[i] = cam.eye + z * o + sx[i] * h.x * r + sy[i] * h.y * u;
    return;
  }
  const double tanY = std::tan(view.fovYRadians / 2);
  const double tanX = tanY * double(view.width) / view.height;
  for (int i = 0; i < 4; ++i) c[i] = cam.eye + z * (o + sx[i] * tanX * r + sy[i] * tanY * u);
}

void rectangle(std::vector<glm::vec4>& v, const glm::dvec3 c[4], uint kind) {
  for (int i = 0; i < 4; ++i) line(v, c[i], c[(i + 1) % 4], kind);
}

}  // namespace

ObserverView makeObserverView(const Camera& main, const CullParams& cull,
                              const ViewSettings& mainView, glm::vec3 boundsMin,
                              glm::vec3 boundsMax) {
  const glm::dvec3 eye = main.eye, o = out(main.R), u = up(main.R), r = right(main.R);
  // The scale: the farthest corner of the scene's bounds from the eye (at least 1).
  double reach = 1.0;
  for (int i = 0; i < 8; ++i) {
    const glm::dvec3 corner(i & 1 ? boundsMax.x : boundsMin.x, i & 2 ? boundsMax.y : boundsMin.y,
                            i & 4 ? boundsMax.z : boundsMin.z);
    const double d = glm::length(corner - eye);
    if (std::isfinite(d)) reach = std::max(reach, d);
  }

  ObserverView ov;
  ov.reach = reach;
  // Behind (-Out), above (+World Up) and to the right (+Right) of the main camera. The side
  // offset is the larger one: seen from the side the cull plane (p - eye).Out = t is nearly
  // edge-on, so the kept half of the scene and the culled half sit next to each other, as in
  // Figure 9, instead of the culled half standing in front of the kept one.
  const glm::dvec3 offset = glm::normalize(-0.25 * o + 0.35 * main.worldUp + 1.0 * r);
  const glm::dvec3 target = eye + 0.05 * reach * o;
  ov.camera = makeCamera(target + 1.35 * reach * offset, target, main.worldUp);
  ov.view = mainView;
  ov.view.orthoWidth = 0;  // the observer itself looks in perspective
  const double distance = glm::length(ov.camera.eye - target);
  ov.view.nearPlane = float(0.01 * distance);
  ov.view.farPlane = float(distance + 2.0 * reach);

  // The lines, from R's rows (Right, Up, Out: the article's rows 1, 2, 3), the FOV and aspect.
  const double t = cull.Out.w;
  const bool frustum = cull.cullMode == kCullModeFrustum;
  const double length = 0.35 * reach;  // the drawn frustum's depth in behind mode
  const double zFar = frustum ? std::min(double(cull.farPlane.x), length) : length;
  const double zNear = std::max(t, double(mainView.nearPlane));
  std::vector<glm::vec4>& v = ov.lines;

  // The frustum: eye to the far rectangle's corners, the near and far rectangles; an
  // orthographic view's box: the near rectangle's corners to the far one's.
  glm::dvec3 nearC[4], farC[4];
  corners(nearC, main, zNear, mainView);
  corners(farC, main, zFar, mainView);
  for (int i = 0; i < 4; ++i)
    line(v, mainView.orthoWidth > 0 ? nearC[i] : eye, farC[i], kObserverLineFrustum);
  rectangle(v, nearC, kObserverLineFrustum);
  rectangle(v, farC, kObserverLineFrustum);

  // The cull plane (p - eye).Out = t (Figure 9's boundary: behind it cos(theta) < 0 for t = 0),
  // a square spanned by Right and Up, with its diagonals.
  const double h = 0.2 * reach;
  const glm::dvec3 centre = eye + t * o;
  const glm::dvec3 plane[4] = {centre + h * (r + u), centre + h * (-r + u), centre + h * (-r - u),
                               centre + h * (r - u)};
  rectangle(v, plane, kObserverLinePlane);
  line(v, plane[0], plane[2], kObserverLinePlane);
  line(v, plane[1], plane[3], kObserverLinePlane);

  // The eye's Right and Up axes, short.
  line(v, eye, eye + 0.08 * reach * r, kObserverLineRight);
  line(v, eye, eye + 0.08 * reach * u, kObserverLineUp);

  // The Out vector (Figure 8), drawn as an arrow past the frustum's far end.
  const double outLength = 1.3 * length;
  const glm::dvec3 tip = eye + outLength * o;
  const double head = 0.06 * outLength;
  line(v, eye, tip, kObserverLineOut);
  for (const glm::dvec3& side : {r, -r, u, -u})
    line(v, tip, tip - 2.0 * head * o + head * side, kObserverLineOut);
  return ov;
}

}  // namespace lookout::gpu

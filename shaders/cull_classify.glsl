// The points' keep/cull decision, classify(), on its own: included by cull_common.glsl (the cull
// pipelines) and by observer_points.vert (which colours every input point by the main camera's
// decision). The including shader declares `params`, a CullParams uniform. It returns the
// verdict codes of shared.h (kKept, kRemoved*). host/cpu/cull.cpp mirrors classify() term by
// term; both must decide the same for every point, even within an ulp of a plane.
#ifndef LOOKOUT_CULL_CLASSIFY_GLSL
#define LOOKOUT_CULL_CLASSIFY_GLSL

// The camera's values, read from the uniform once per invocation: read inside the loop, the
// compiler reloads them after every storage write it cannot prove does not alias them.
struct View {
  mat4 Tr;
  vec3 eye;
  vec4 Out;  // w: t
  uint cullMode;
  float farPlane;  // frustum mode
  vec4 sides[4];   // frustum mode: (n, c), inside iff (p - eye).n >= -c. Perspective: planes
                   // through the eye (c = 0), n not unit (tan Out -+ Right/Up); orthographic:
                   // parallel planes, n = -+Right/Up, c = W/2 or H/2
};
View loadView() {
  return View(params.Tr, params.eye.xyz, params.Out, params.cullMode, params.farPlane.x,
              params.sides);
}

// (p - eye).n, term by term, `precise`: no FMA contraction and a fixed order, so the CPU
// reference (built with -ffp-contract=off) computes the same float.
float planeDistance(vec4 p, vec3 eye, vec4 n) {
  precise float d = (p.x - eye.x) * n.x + (p.y - eye.y) * n.y + (p.z - eye.z) * n.z;
  return d;
}

// The decision in the mode `frustum` says. Called with a constant, the other mode's code is
// compiled out: a loop over points should call this once per mode (see cull_points.comp), since
// lavapipe pays for a branch inside the loop even when no lane takes it (docs/performance.md).
uint classifyIn(vec4 p, View v, const bool frustum) {
  // NaN fails d > t by itself, but an Inf can pass it (d = +Inf): reject non-finite first.
  // One test for both: NaN fails every comparison, and an Inf is above the largest float.
  if (!all(lessThanEqual(abs(p.xyz), vec3(3.40282347e38)))) return kRemovedNonFinite;
  const float d = planeDistance(p, v.eye, v.Out);
  // The article's test, exactly `d > t` (never `!(d <= t)`).
  if (d > v.Out.w) {
    if (frustum) {
      if (d >= v.farPlane) return kRemovedBeyondFar;
      for (uint s = 0u; s < 4u; ++s)
        if (planeDistance(p, v.eye, v.sides[s]) < -v.sides[s].w) return kRemovedOutsideSides;
    }
    return kKept;
  }
  return kRemovedBehind;
}

// The decision in the frame's mode: for a shader that classifies one point.
uint classify(vec4 p, View v) {
  return v.cullMode == kCullModeFrustum ? classifyIn(p, v, true) : classifyIn(p, v, false);
}

#endif  // LOOKOUT_CULL_CLASSIFY_GLSL

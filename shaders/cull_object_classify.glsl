// The objects' keep/cull decision on one bounding sphere, on its own: included by
// cull_objects.comp (the cull) and by observer_mesh.vert (which colours every object by the main
// camera's decision). The including shader declares `params`, an ObjectCullParams (push constant
// or uniform). It returns the points' verdict codes (shared.h): kKept, or kRemoved* with the
// radius as the tolerance on every plane. host/cpu/cull_objects.cpp (cpu::classifyObject)
// mirrors it term by term.
#ifndef LOOKOUT_CULL_OBJECT_CLASSIFY_GLSL
#define LOOKOUT_CULL_OBJECT_CLASSIFY_GLSL

// The verdict on the sphere s = (c, r): kKept (d > t - r and, in frustum mode, inside the other
// planes), kRemovedNonFinite (a NaN or Inf in the centre or the radius), kRemovedBehind (the
// whole sphere behind the plane), kRemovedBeyondFar or kRemovedOutsideSides (frustum mode: the
// whole sphere beyond the far plane, or outside a side plane).
uint classifySphere(vec4 s) {
  // NaN fails d > t - r by itself, but an infinite centre (d = +Inf) or radius (t - r = -Inf) can
  // pass it: non-finite objects are culled and counted explicitly.
  if (any(isnan(s)) || any(isinf(s))) return kRemovedNonFinite;
  const vec3 eye = params.eye.xyz;
  const vec3 o = params.Out.xyz;
  // Term by term and `precise` (no FMA contraction, no reordering): the CPU reference
  // (host/cpu/cull_objects.cpp, -ffp-contract=off) computes the same d and t - r to the bit.
  precise float d = (s.x - eye.x) * o.x + (s.y - eye.y) * o.y + (s.z - eye.z) * o.z;
  precise float limit = params.Out.w - s.w;
  // Exactly `d > t - r` (never `!(d <= t - r)`).
  if (d > limit) {
    if (params.cullMode == kCullModeFrustum) {
      // The same tolerance for the other planes: culled only when the whole sphere is beyond the
      // far plane (d >= far + r) or outside a side plane (distance < -r; the normals are unit).
      precise float farLimit = params.eye.w + s.w;
      if (d >= farLimit) return kRemovedBeyondFar;
      for (uint k = 0u; k < 4u; ++k) {
        const vec4 n = params.sides[k];  // w: the plane's offset c (orthographic views)
        precise float side = (s.x - eye.x) * n.x + (s.y - eye.y) * n.y + (s.z - eye.z) * n.z;
        precise float sideLimit = -s.w - n.w;
        if (side < sideLimit) return kRemovedOutsideSides;
      }
    }
    return kKept;
  }
  return kRemovedBehind;
}

#endif  // LOOKOUT_CULL_OBJECT_CLASSIFY_GLSL

#version 460
// The observer's view of every object (not only the kept ones): its mesh (unit-sphere vertices)
// scaled by the radius and moved to the centre of its bounding sphere, in world space, coloured
// by what the MAIN camera's objects cull decides for it: classifySphere() from
// cull_object_classify.glsl, the same code and float arithmetic as cull_objects.comp, on the
// main camera's ObjectCullParams. The colours are the observer's point colours
// (observer_points.vert): kept is warm, culled for any reason dim blue.
#include "shared.h"

layout(push_constant) uniform Draw { ObserverMeshParams draw; };
layout(std430, set = 0, binding = kBindingObjectSpheres) readonly buffer Spheres {
  vec4 spheres[];
};
layout(std140, set = 0, binding = kBindingObserverObjectCull) uniform Cull {
  ObjectCullParams params;
};

#include "cull_object_classify.glsl"

layout(location = 0) in vec4 meshVertex;  // xyz the position, w the colour (not used here)
layout(location = 0) out vec3 worldPos;
layout(location = 1) flat out vec3 baseColor;
layout(location = 2) flat out vec3 eye;

void main() {
  // The draw's firstInstance is the object's index (a direct draw: no feature needed).
  const vec4 s = spheres[uint(gl_InstanceIndex)];
  const uint why = classifySphere(s);
  if (why == kRemovedNonFinite) {
    gl_Position = vec4(0.0, 0.0, -2.0, 1.0);  // z < 0: outside the clip volume, never drawn
    worldPos = vec3(0.0);
    baseColor = vec3(0.0);
  } else {
    const vec3 world = s.xyz + s.w * meshVertex.xyz;
    gl_Position = draw.viewProjection * vec4(world, 1.0);
    worldPos = world;
    baseColor = why == kKept ? vec3(1.0, 0.42, 0.04)  // kept: warm
                             : vec3(0.01, 0.025, 0.12);  // culled: dim blue
  }
  eye = draw.observerEye.xyz;
}

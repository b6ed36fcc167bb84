#version 460
// Draws one object: its mesh (unit-sphere vertices) scaled by the radius and moved to the centre
// of its bounding sphere, then world -> view with the rows of Tr (x = Right, y = Up, z = distance
// along Out) -> clip with the projection.
#include "shared.h"

layout(push_constant) uniform Params { MeshDrawParams params; };

layout(std430, binding = kBindingObjectSpheres) readonly buffer Spheres { vec4 spheres[]; };
layout(std430, binding = kBindingObjectMeshIds) readonly buffer MeshIds { uint meshIds[]; };

// xyz the unit-ball position, w the colour: 0 for the palette, else 1 + the file's sRGB colour
// r | g << 8 | b << 16 (scene/meshes.h, meshVertexColor).
layout(location = 0) in vec4 meshVertex;
layout(location = 0) out vec3 viewPos;
layout(location = 1) out float depth01;
layout(location = 2) out vec3 baseColor;  // interpolated: a file's vertex colours blend
layout(location = 3) flat out vec3 fogColor;

// A small integer hash (lowbias32, C. Wellons) for a per-object brightness: objects next to each
// other in a crowd stay tellable apart.
uint hash(uint x) {
  x ^= x >> 16u;
  x *= 0x7feb352du;
  x ^= x >> 15u;
  x *= 0x846ca68bu;
  x ^= x >> 16u;
  return x;
}

vec3 meshColor(uint id) {
  if (id == 0u) return vec3(0.95, 0.50, 0.15);  // cube: amber
  if (id == 1u) return vec3(0.15, 0.75, 0.65);  // octahedron: teal
  return vec3(0.60, 0.40, 0.95);                // icosahedron: violet
}

// sRGB to linear (IEC 61966-2-1): the lighting and fog are in linear, as mesh.frag writes.
vec3 decodeSrgb(vec3 c) {
  return mix(c / 12.92, pow((c + 0.055) / 1.055, vec3(2.4)), greaterThan(c, vec3(0.04045)));
}

void main() {
  // gl_InstanceIndex includes firstInstance, which the cull set to the object's index (or 0 on
  // the per-draw fallback, which pushes the index as objectBase instead).
  const uint object = params.objectBase + uint(gl_InstanceIndex);
  const vec4 s = spheres[object];
  const vec4 world = vec4(s.xyz + s.w * meshVertex.xyz, 1.0);
  const vec3 view = vec3(dot(params.TrRight, world), dot(params.TrUp, world),
                         dot(params.TrOut, world));
  gl_Position = params.projection * vec4(view, 1.0);
  viewPos = view;
  depth01 = clamp((view.z - params.depthNear) / (params.depthFar - params.depthNear), 0.0, 1.0);
  if (meshVertex.w >= 1.0) {
    baseColor = decodeSrgb(unpackUnorm4x8(uint(meshVertex.w) - 1u).rgb);
  } else {
    const float brightness = 0.75 + 0.25 * float(hash(object) & 0xFFu) / 255.0;
    baseColor = meshColor(meshIds[object]) * brightness;
  }
  // 0 keeps the exact default clear colour (8 bits cannot hold 0.004 and 0.012 exactly).
  fogColor = params.fogColor == 0u ? vec3(0.004, 0.004, 0.012) : unpackUnorm4x8(params.fogColor).rgb;
}

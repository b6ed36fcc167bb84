#version 460
// The article's "An Optimization" on the nodes of an octree: each node's bounding sphere
// through the objects' test (classifySphere, the same code the objects cull runs), then, for a
// kept node, the level-of-detail test: its points are `spacing` apart, which at the sphere's
// nearest depth d - r spans spacing * focal / (d - r) pixels; more than lodPixels, or a sphere
// reaching the eye's plane, and its children are wanted. One invocation per node, no
// compaction: the output is indexed like the input, and the host walks the tree
// (index/node_select.h). host/index/node_select.cpp (testNode) mirrors it term by term.
#include "shared.h"

layout(local_size_x = kNodeCullWorkgroupSize) in;

layout(push_constant) uniform Params { NodeCullParams params; };

layout(std430, binding = kBindingNodeSpheres) readonly buffer Spheres { vec4 spheres[]; };
layout(std430, binding = kBindingNodeSpacings) readonly buffer Spacings { float spacings[]; };
layout(std430, binding = kBindingNodeTests) writeonly buffer Tests { NodeTest tests[]; };

#include "cull_object_classify.glsl"

NodeTest testNode(vec4 s, float spacing) {
  NodeTest r;
  r.verdict = classifySphere(s);
  r.refine = 0u;
  r.nearest = 0.0;
  r.span = 0.0;
  if (r.verdict != kKept) return r;
  const vec3 eye = params.eye.xyz;
  const vec3 o = params.Out.xyz;
  // `precise`, in node_select.cpp's order (built with -ffp-contract=off): the same bits. No
  // division here (Vulkan allows it 2.5 ulp): the host divides span by nearest.
  precise float d = (s.x - eye.x) * o.x + (s.y - eye.y) * o.y + (s.z - eye.z) * o.z;
  precise float nearest = d - s.w;
  precise float span = spacing * params.focalPixels;
  precise float limit = params.lodPixels * nearest;
  r.nearest = nearest;
  r.span = span;
  // spacing * focal / nearest > lodPixels, without the division; a sphere reaching the eye's
  // plane (nearest <= 0) is always refined.
  r.refine = nearest > 0.0 ? (span > limit ? 1u : 0u) : 1u;
  return r;
}

void main() {
  // Grid-stride: the host caps the groups at maxComputeWorkGroupCount[0].
  const uint stride = gl_NumWorkGroups.x * kNodeCullWorkgroupSize;
  for (uint i = gl_GlobalInvocationID.x; i < params.count; i += stride)
    tests[i] = testNode(spheres[i], spacings[i]);
}

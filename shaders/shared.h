// GPU data shared by C++ (host/) and GLSL (shaders/): one definition, so the two cannot drift.
// std430 rules; only vec4, mat4 and 4-byte scalars (no bare vec3). Sizes and offsets are
// static_assert-ed in host/gpu/layout_asserts.cpp.
#ifndef LOOKOUT_SHARED_H
#define LOOKOUT_SHARED_H

#ifdef __cplusplus
#include <glm/glm.hpp>

#include <cstdint>
namespace lookout::gpu {
using vec4 = glm::vec4;
using mat4 = glm::mat4;
using uint = std::uint32_t;
#define LOOKOUT_CONST inline constexpr
#else
#define LOOKOUT_CONST const
#endif

// The point cull. An invocation (on a CPU device) or a subgroup (on a GPU) owns whole segments of
// kPointsPerSegment consecutive input points and compacts a segment's survivors, in input order,
// to the start of the same segment of the survivors buffer. It writes the segment's own DrawCmd
// (firstVertex = segment start, vertexCount = its survivors), so one multi-draw over the segments
// draws every survivor in input order with no global atomic. The subgroup kernel takes any
// subgroup size that divides kCullWorkgroupSize. A segment's removals of one reason must fit a
// byte (the verdict codes below), so kPointsPerSegment <= 255.
LOOKOUT_CONST uint kCullWorkgroupSize = 64;
LOOKOUT_CONST uint kPointsPerSegment = 128;

// The cull mode (CullParams.mode, ObjectCullParams.cullMode): which planes the cull tests.
LOOKOUT_CONST uint kCullModeBehind = 0u;   // the article's test: keep iff (p - eye).Out > t
LOOKOUT_CONST uint kCullModeFrustum = 1u;  // and nearer than far, and inside the four side planes

// The cull's verdict on one point or one object: kKept, or a one in the byte of the
// SegmentStats member that counts the removal, so the point cull tallies every reason with one
// add per point (a segment's kPointsPerSegment <= 255 points fit a byte). Returned by classify()
// (cull_classify.glsl) and classifySphere() (cull_object_classify.glsl); cpu::Verdict has the
// same values.
LOOKOUT_CONST uint kKept = 0u;
LOOKOUT_CONST uint kRemovedNonFinite = 1u;           // a NaN or Inf coordinate (or radius)
LOOKOUT_CONST uint kRemovedBehind = 1u << 8;         // d <= t (objects: d <= t - r)
LOOKOUT_CONST uint kRemovedBeyondFar = 1u << 16;     // frustum mode: beyond the far plane
LOOKOUT_CONST uint kRemovedOutsideSides = 1u << 24;  // frustum mode: outside a side plane

// Descriptor bindings of the point-cull pipelines (set 0).
LOOKOUT_CONST uint kBindingCullParams = 0;     // uniform CullParams
LOOKOUT_CONST uint kBindingPointsIn = 1;       // vec4[]: world-space points, w = 1 (this chunk)
LOOKOUT_CONST uint kBindingSurvivors = 2;      // vec4[]: view-space survivors, w = 1 (this chunk)
LOOKOUT_CONST uint kBindingDrawCmds = 3;       // DrawCmd[]: one per segment (this chunk)
LOOKOUT_CONST uint kBindingSegmentStats = 4;   // SegmentStats[]: one per segment (this chunk)
LOOKOUT_CONST uint kBindingSurvivorIndex = 5;  // uint[]: input index of each survivor (this chunk)

// Uniform: everything a frame's camera decides.
struct CullParams {
  mat4 Tr;        // p_view = Tr * p (the article's transform matrix, R * T)
  vec4 eye;       // xyz: the camera position (T translates by -eye); w unused
  vec4 Out;       // xyz: Out, row 3 of R; w: the tolerance t (keep iff (p - eye).Out > t)
  vec4 sides[4];  // frustum mode: inward side planes (n, c): keep iff (p - eye).n >= -c
  vec4 farPlane;  // frustum mode: x = far distance (keep iff (p - eye).Out < far)
  uint cullMode;  // kCullModeBehind or kCullModeFrustum
  uint pad0;
  uint pad1;
  uint pad2;
};

// Push constants: which part of the input one dispatch covers (the host splits work larger than
// one binding or one dispatch into chunks; each chunk's buffers are bound at its offset).
struct CullChunk {
  uint count;         // points in this chunk
  uint firstPoint;    // global index of the chunk's first point (for survivor indices)
  uint firstSegment;  // global index of the chunk's first segment (for DrawCmd.firstVertex)
  uint flags;         // kChunkWriteIndex: also write each survivor's input index
};
LOOKOUT_CONST uint kChunkWriteIndex = 1;

// Per segment: why points were removed. The host adds these up (no atomics on the GPU).
struct SegmentStats {
  uint nonFinite;     // a NaN or Inf coordinate
  uint behind;        // d <= t: the article's "behind the camera" (or nearer than near)
  uint beyondFar;     // frustum mode: d >= far
  uint outsideSides;  // frustum mode: outside a side plane
};

// VkDrawIndirectCommand, written by the cull shader.
struct DrawCmd {
  uint vertexCount;
  uint instanceCount;
  uint firstVertex;
  uint firstInstance;
};

// VkDrawIndexedIndirectCommand, for the objects cull.
struct DrawIndexedCmd {
  uint indexCount;
  uint instanceCount;
  uint firstIndex;
  int vertexOffset;
  uint firstInstance;
};

// Push constants of the point draw.
struct DrawParams {
  mat4 projection;  // perspective, left-handed, depth 0..1 (view space -> clip space)
  vec4 depthRange;  // x: nearest view z of the scene, y: farthest; for the depth colour ramp
  float pointSize;
  uint pointColors;  // 1: each point's own colour (kBindingPointColors), 0: the depth ramp
  uint firstPoint;   // the bound chunk's first point (its bindings start there)
  float pad2;
};

// ---- Compute raster (raster_points*.comp, raster_resolve.*, host/gpu/compute_raster) -------
// A second way to draw the cull's output: a compute pass reads the segment DrawCmds as its work
// list and keeps, for every pixel, the nearest point that covers it in one 8-byte word (a
// uvec2, row 0 at the top): x = the point's payload, the bits of its view z (what its colour is
// computed from), y = the bits of its depth (the float the pipeline's depth test compares, >= 0,
// so its bits order as the floats do). Read as one little-endian uint64 that is
// depth << 32 | payload, so one 64-bit atomicMin keeps the nearest point and, of equal depths,
// the lower payload: a fixed rule, so the image is the same on every run whatever order the
// invocations ran in. kRasterEmpty in both words where no point landed. A compute resolve turns
// the words into colour and depth texels, copied into the target in place of its clear.
LOOKOUT_CONST uint kRasterEmpty = 0xFFFFFFFFu;
LOOKOUT_CONST uint kRasterWorkgroupSize = 64;
LOOKOUT_CONST uint kBindingRasterSurvivors = 0;  // vec4[]: the cull's survivors (this chunk)
LOOKOUT_CONST uint kBindingRasterDrawCmds = 1;   // DrawCmd[]: one per segment (this chunk)
LOOKOUT_CONST uint kBindingRasterPixels = 2;     // uvec2[]: one per pixel (the whole image)
LOOKOUT_CONST uint kBindingRasterColors = 3;     // uint[]: the resolve's RGBA8 texels
LOOKOUT_CONST uint kBindingRasterDepths = 4;     // uint[]: the resolve's depth texels
// Both rasterizers, when the points have their own colours (DrawParams.pointColors), per chunk:
LOOKOUT_CONST uint kBindingSurvivorInputIndex = 5;  // uint[]: the cull's survivor index stream
LOOKOUT_CONST uint kBindingPointColors = 6;         // uint[]: RGBA8 sRGB per input point
LOOKOUT_CONST uint kBindingRasterIndices = 7;       // uvec2[]: --index-out (raster_index.comp)
// The resolve's depth texels (its constant_id 0), by the target's depth format.
LOOKOUT_CONST uint kRasterDepthFloat = 1;    // VK_FORMAT_D32_SFLOAT: the float's bits
LOOKOUT_CONST uint kRasterDepthUnorm24 = 2;  // VK_FORMAT_X8_D24_UNORM_PACK32: round(z * (2^24-1))
// RasterParams.pass: the 64-bit kernel's one pass, or the 32-bit fallback's two.
LOOKOUT_CONST uint kRasterPassPacked = 0;   // atomicMin of depth << 32 | payload
LOOKOUT_CONST uint kRasterPassDepth = 1;    // fallback: atomicMin of the depth bits
LOOKOUT_CONST uint kRasterPassPayload = 2;  // fallback: atomicMin of the payload where depth matches

struct RasterParams {
  mat4 projection;   // as DrawParams.projection
  vec4 depthRange;   // as DrawParams.depthRange (the resolve's colour ramp)
  float pointSize;   // already clamped to the device's point size range
  uint width;
  uint height;
  uint segments;      // this chunk's
  uint firstSegment;  // this chunk's first, global
  uint firstPoint;    // this chunk's first survivor slot, global
  uint pass;          // kRasterPass*
  float subpixels;    // 2^subPixelPrecisionBits: framebuffer positions snap to 1/subpixels
  uint clipXY;        // 1: a point whose vertex is outside the view volume's sides is dropped
                      // (pointClippingBehavior ALL_CLIP_PLANES); 0: it is drawn where it covers
  uint background;    // the resolve's empty pixels: RGBA8, sRGB-encoded (vk/srgb.h)
  uint resolveDepth;  // 1: the resolve writes depth texels (a later draw tests depth)
  uint pointColors;   // as DrawParams.pointColors: the payload is the point's RGBA8 colour
};

// ---- Observer view (observer_points.vert, observer_lines.vert, host/gpu/observer_pass) -------
// A second camera draws every input point coloured by the main camera's classify() (the
// main camera's CullParams, uniform at kBindingCullParams), and the main camera's Out vector
// and frustum as world-space lines: the article's Figures 8 and 9 from real data.

// observer_lines.vert: a line vertex is vec4(world xyz, colour), colour one of these.
LOOKOUT_CONST uint kObserverLineOut = 0;      // the main camera's Out vector
LOOKOUT_CONST uint kObserverLineFrustum = 1;  // the view frustum's edges
LOOKOUT_CONST uint kObserverLineRight = 2;    // the eye's Right axis
LOOKOUT_CONST uint kObserverLineUp = 3;       // the eye's Up axis
LOOKOUT_CONST uint kObserverLinePlane = 4;    // the cull plane (p - eye).Out = t, a square
// The article's figures (host/scene/figures.cpp) draw these too.
LOOKOUT_CONST uint kObserverLineWorld = 5;   // the world's axes and grid: grey
LOOKOUT_CONST uint kObserverLineText = 6;    // labels: white
LOOKOUT_CONST uint kObserverLineKept = 7;    // kept by the cull: the kept points' orange
LOOKOUT_CONST uint kObserverLineCulled = 8;  // culled: a light violet, visible on the dark ground
LOOKOUT_CONST uint kObserverLineAccent = 9;  // a point, a distance, an angle: yellow
LOOKOUT_CONST uint kObserverLineDim = 16;    // added to a colour: a quarter of its brightness

// Push constants of both observer draws.
struct ObserverDrawParams {
  mat4 viewProjection;  // the observer's projection * Tr (world space -> clip space)
  float pointSize;
  float pixelX;  // the size of one pixel in clip space, 2 / width and 2 / height: the lines
  float pixelY;  // are drawn as kObserverLineInstances copies a pixel apart, to be 2 pixels wide
  float pad0;
};
LOOKOUT_CONST uint kObserverLineInstances = 4;

// ---- Objects mode (cull_objects.comp, mesh.vert/.frag, host/gpu/object_renderer) -------------
// The article's "An Optimization" applied to objects: "a point in the centre and a tolerance equal
// to the radius". An object is a bounding sphere vec4(c, r) plus a mesh id; it is kept iff
// (c - eye).Out > t - r, i.e. skipped only when its centre is more than r behind the plane.

// cull_objects.comp: each invocation owns kObjectsPerInvocation consecutive objects, a workgroup
// one tile of kObjectTileSize (workgroup barriers are costly on CPU devices such as lavapipe: one
// workgroup scan per 1024 objects instead of one per 64).
LOOKOUT_CONST uint kObjectCullWorkgroupSize = 64;
LOOKOUT_CONST uint kObjectsPerInvocation = 16;
LOOKOUT_CONST uint kObjectTileSize = 1024;  // kObjectCullWorkgroupSize * kObjectsPerInvocation

// ObjectCullParams.pass: the three dispatches of one stable compaction.
LOOKOUT_CONST uint kObjectPassCount = 0;  // per tile: how many kept, and each reason but behind
LOOKOUT_CONST uint kObjectPassScan = 1;   // one workgroup: exclusive scan of the tiles' counts
LOOKOUT_CONST uint kObjectPassWrite = 2;  // per tile: write the DrawIndexedCmds
// ObjectCullParams.compaction: how pass Write lays out the commands. Not the cull mode
// (ObjectCullParams.cullMode, kCullMode*).
LOOKOUT_CONST uint kObjectCompactionPacked = 0u;     // kept objects' commands packed in input order
LOOKOUT_CONST uint kObjectCompactionPerObject = 1u;  // one command per object, instanceCount 0 or 1

// Descriptor bindings (set 0), one set shared by the cull and the draw.
LOOKOUT_CONST uint kBindingObjectSpheres = 0;     // vec4[]: (c, r) per object (cull, mesh.vert)
LOOKOUT_CONST uint kBindingObjectMeshIds = 1;     // uint[]: mesh id per object (cull, mesh.vert)
LOOKOUT_CONST uint kBindingMeshRanges = 2;        // MeshRange[]: per mesh id
LOOKOUT_CONST uint kBindingObjectTiles = 3;       // ObjectTile[]: per tile
LOOKOUT_CONST uint kBindingObjectCmds = 4;        // DrawIndexedCmd[]
LOOKOUT_CONST uint kBindingObjectDrawCounts = 5;  // uint[]: draw count of each indirect-count call
LOOKOUT_CONST uint kBindingObjectStats = 6;       // ObjectStats

// Where one mesh sits in the shared index and vertex buffers.
struct MeshRange {
  uint indexCount;
  uint firstIndex;
  int vertexOffset;
  uint pad0;
};

// One tile's counts (pass Count) and where its kept objects start in the output (pass Scan).
struct ObjectTile {
  uint kept;
  uint nonFinite;
  uint offset;
  uint frustumRemoved;  // frustum mode: beyond far in the low 16 bits, outside the sides above
};

struct ObjectStats {
  uint objectsIn;
  uint kept;          // == the total of the draw counts in compact mode
  uint culled;        // objectsIn - kept: the sum of the four reasons below
  uint nonFinite;     // a NaN or Inf in the centre or the radius
  uint behind;        // d <= t - r: the whole sphere behind the plane
  uint beyondFar;     // frustum mode: d >= far + r
  uint outsideSides;  // frustum mode: a side distance < -r
  uint pad0;
};

// Push constants of cull_objects.comp.
struct ObjectCullParams {
  vec4 eye;                   // xyz: the camera position; w: frustum mode's far distance
  vec4 Out;                   // xyz: Out, row 3 of R; w: the tolerance t
  vec4 sides[4];              // frustum mode: (unit inward normal n, offset c), as CullParams'
  uint count;                 // objects
  uint pass;                  // kObjectPass*
  uint compaction;            // kObjectCompactionPacked or kObjectCompactionPerObject
  uint drawsPerCall;          // compact mode: draw counts are split into calls of at most this
  uint firstInstanceIsIndex;  // 1: firstInstance = object index; 0: firstInstance = 0
  uint meshCount;             // entries of MeshRange[]
  uint cullMode;              // kCullModeBehind or kCullModeFrustum
  uint pad1;
};

// Push constants of mesh.vert: world -> view (Tr's rows) -> clip.
struct MeshDrawParams {
  mat4 projection;  // perspective, left-handed, depth 0..1, y flipped
  vec4 TrRight;     // rows 1..3 of Tr: view x = dot(TrRight, vec4(p, 1)), etc.
  vec4 TrUp;
  vec4 TrOut;
  float depthNear;  // view z mapped to the ends of the fog ramp
  float depthFar;
  uint objectBase;  // added to gl_InstanceIndex (the per-draw fallback without firstInstance)
  uint fogColor;    // linear RGBA8 (unpackUnorm4x8) the far meshes fade to; 0: the default clear
};

// ---- Observer view of objects (observer_mesh.vert/.frag, gpu/object_observer_draw.h) ---------
// Every object's mesh as the observer sees it, coloured by the main camera's objects cull
// (cull_object_classify.glsl on the main camera's ObjectCullParams, a uniform beside the spheres).
LOOKOUT_CONST uint kBindingObserverObjectCull = 7;  // uniform ObjectCullParams

// Push constants of observer_mesh.vert.
struct ObserverMeshParams {
  mat4 viewProjection;  // the observer's projection * Tr (world space -> clip space)
  vec4 observerEye;     // xyz: the observer's position (the shading faces it); w unused
};

// ---- Node cull (node_cull.comp, gpu/node_cull_pass.h) ----------------------------------------
// An octree index's nodes through the objects' sphere test (cull_object_classify.glsl) and the
// level-of-detail test, one node per invocation; the tree walk stays on the host
// (index/node_select.h).
LOOKOUT_CONST uint kNodeCullWorkgroupSize = 64;
LOOKOUT_CONST uint kBindingNodeSpheres = 0;   // vec4[]: (c, r) per node
LOOKOUT_CONST uint kBindingNodeSpacings = 1;  // float[]: the node's point spacing
LOOKOUT_CONST uint kBindingNodeTests = 2;     // NodeTest[]: per node

// Push constants of node_cull.comp. eye, Out, sides and cullMode as ObjectCullParams' (the
// objects' classifySphere reads them by these names).
struct NodeCullParams {
  vec4 eye;           // xyz: the camera position; w: frustum mode's far distance
  vec4 Out;           // xyz: Out, row 3 of R; w: the tolerance t
  vec4 sides[4];      // frustum mode: (unit inward normal n, offset c)
  uint count;         // nodes
  uint cullMode;      // kCullModeBehind or kCullModeFrustum
  float focalPixels;  // image height / (2 tan(fov / 2))
  float lodPixels;    // refine while a node's spacing spans more than this
};

// One node's test as index::testNode computes it: verdict (kKept or kRemoved*), refine (0 or
// 1: its children are wanted), and for a kept node the two terms of its size on screen: nearest
// = d - r and span = spacing * focal. The host divides them (gpu/node_tests.h): Vulkan
// rounds + - * in a shader correctly but allows a division 2.5 ulp, so the GPU divides
// nothing and its tests equal those of the CPU bit for bit on any device.
struct NodeTest {
  uint verdict;
  uint refine;
  float nearest;
  float span;
};

#ifdef __cplusplus
}  // namespace lookout::gpu
#endif
#undef LOOKOUT_CONST
#endif  // LOOKOUT_SHARED_H

#version 460
// The article's "An Optimization" for objects: "eliminate ... groups of polygons (objects) based
// on a point in the center and a tolerance equal to the radius". An object (bounding sphere c, r)
// is kept iff d = (c - eye).Out > t - r: skipped only when its centre is more than r behind the
// plane at distance t in front of the eye.
//
// The kept objects' VkDrawIndexedIndirectCommands come out packed and in input order (a stable
// compaction, no atomic append), so the same input gives the same bytes on every run. Three
// dispatches of this one shader, selected by params.pass, with a barrier between each:
//   Count: each workgroup owns tiles of kObjectTileSize objects (kObjectsPerInvocation
//          consecutive ones per invocation) and writes per tile how many it keeps and how many
//          are non-finite (and, in frustum mode, beyond far and outside the sides);
//   Scan:  one workgroup turns the tiles' counts into an exclusive prefix sum (each tile's first
//          output slot), and writes the stats and the draw count of each indirect-count call;
//   Write: each tile recomputes its decisions (the same code, so the same bits), scans the
//          invocations' counts in shared memory and writes each kept object's command at
//          tile offset + the invocation's prefix + its rank within the invocation's run.
// Per-object mode (the fallback draw path) writes one command per object, at its own index, with
// instanceCount 1 if kept and 0 if not; Count and Scan still run, for the stats.
#extension GL_EXT_control_flow_attributes : require
#include "shared.h"

layout(local_size_x = kObjectCullWorkgroupSize) in;

layout(push_constant) uniform Params { ObjectCullParams params; };

layout(std430, binding = kBindingObjectSpheres) readonly buffer Spheres { vec4 spheres[]; };
layout(std430, binding = kBindingObjectMeshIds) readonly buffer MeshIds { uint meshIds[]; };
layout(std430, binding = kBindingMeshRanges) readonly buffer Meshes { MeshRange meshes[]; };
layout(std430, binding = kBindingObjectTiles) buffer Tiles { ObjectTile tiles[]; };
layout(std430, binding = kBindingObjectCmds) writeonly buffer Cmds { DrawIndexedCmd cmds[]; };
layout(std430, binding = kBindingObjectDrawCounts) writeonly buffer DrawCounts {
  uint drawCounts[];
};
layout(std430, binding = kBindingObjectStats) writeonly buffer Stats { ObjectStats stats; };

shared uint scratch[kObjectCullWorkgroupSize];

#include "cull_object_classify.glsl"

// classify(i) for an i past the end of the input (the last tile's tail): neither kept nor
// counted. Not a verdict code.
const uint kPastEnd = 0xFFFFFFFFu;

uint classify(uint i) {
  if (i >= params.count) return kPastEnd;
  return classifySphere(spheres[i]);
}

// This invocation's run of a tile: kObjectsPerInvocation consecutive objects from `first`.
uint runStart(uint tile) {
  return tile * kObjectTileSize + gl_LocalInvocationIndex * kObjectsPerInvocation;
}

// The run's decisions: bit j set when object first + j is kept; nonFinite: how many are;
// frustumRemoved: how many are beyond the far plane (low 16 bits) and outside a side plane (high
// 16 bits). The culled rest were behind.
uint classifyRun(uint first, out uint nonFinite, out uint frustumRemoved) {
  uint mask = 0u;
  nonFinite = 0u;
  frustumRemoved = 0u;
  [[dont_unroll]] for (uint j = 0u; j < kObjectsPerInvocation; ++j) {
    const uint c = classify(first + j);
    if (c == kKept) mask |= 1u << j;
    if (c == kRemovedNonFinite) ++nonFinite;
    if (c == kRemovedBeyondFar) frustumRemoved += 1u;
    if (c == kRemovedOutsideSides) frustumRemoved += 1u << 16u;
  }
  return mask;
}

// Inclusive prefix sum of v over the workgroup, and the workgroup's total. Every invocation
// reads all kObjectCullWorkgroupSize values and adds those up to its own: more reads than a
// log-step scan, but two barriers instead of two per step, and a CPU device's compiler turns
// each barrier into a split of the shader (its compile time grows with them, and the objects
// cull is compiled on every run with a cold shader cache). Every invocation must call it.
uint inclusiveScan(uint v, out uint total) {
  const uint lid = gl_LocalInvocationIndex;
  scratch[lid] = v;
  barrier();  // every write before any read
  uint result = 0u;
  total = 0u;
  [[dont_unroll]] for (uint k = 0u; k < kObjectCullWorkgroupSize; ++k) {
    const uint s = scratch[k];
    total += s;
    if (k <= lid) result += s;
  }
  barrier();  // every read before the next call overwrites the scratch
  return result;
}

DrawIndexedCmd command(uint i, uint instances) {
  // Mesh ids are checked on the host; the clamp only keeps a bad one inside the table.
  const MeshRange m = meshes[min(meshIds[i], params.meshCount - 1u)];
  DrawIndexedCmd c;
  c.indexCount = m.indexCount;
  c.instanceCount = instances;
  c.firstIndex = m.firstIndex;
  c.vertexOffset = m.vertexOffset;
  // gl_InstanceIndex in mesh.vert is firstInstance + 0: the object's index, to fetch its sphere.
  c.firstInstance = params.firstInstanceIsIndex != 0u ? i : 0u;
  return c;
}

uint tileCount() {
  return params.count / kObjectTileSize + (params.count % kObjectTileSize != 0u ? 1u : 0u);
}

void passCount() {
  // Grid-stride over tiles: the host caps the groups at maxComputeWorkGroupCount[0]. The loop
  // bound depends only on the workgroup id, so the barriers inside stay in uniform control flow.
  const uint n = tileCount();
  for (uint tile = gl_WorkGroupID.x; tile < n; tile += gl_NumWorkGroups.x) {
    uint nonFinite, frustumRemoved;
    const uint kept = uint(bitCount(classifyRun(runStart(tile), nonFinite, frustumRemoved)));
    // Kept in the low 16 bits, non-finite in the high 16 (at most kObjectTileSize each): one
    // scan adds up both. Frustum mode's two reasons are packed the same way.
    uint total, frustumTotal = 0u;
    inclusiveScan(kept | (nonFinite << 16u), total);
    if (params.cullMode == kCullModeFrustum) inclusiveScan(frustumRemoved, frustumTotal);
    if (gl_LocalInvocationIndex == 0u) {
      tiles[tile].kept = total & 0xFFFFu;
      tiles[tile].nonFinite = total >> 16u;
      tiles[tile].frustumRemoved = frustumTotal;
    }
  }
}

void passScan() {
  // One workgroup walks all tiles, kObjectCullWorkgroupSize at a time, carrying the running
  // total.
  const uint lid = gl_LocalInvocationIndex;
  const uint n = tileCount();
  uint carry = 0u;  // the same in every invocation (a sum of workgroup totals)
  // This invocation's share of the reasons; unpacked, since a sum over many tiles can pass 16
  // bits.
  uint nonFinite = 0u, beyondFar = 0u, outsideSides = 0u;
  for (uint base = 0u; base < n; base += kObjectCullWorkgroupSize) {
    const uint tile = base + lid;
    const uint kept = tile < n ? tiles[tile].kept : 0u;
    if (tile < n) {
      nonFinite += tiles[tile].nonFinite;
      beyondFar += tiles[tile].frustumRemoved & 0xFFFFu;
      outsideSides += tiles[tile].frustumRemoved >> 16u;
    }
    uint total;
    const uint inclusive = inclusiveScan(kept, total);
    if (tile < n) tiles[tile].offset = carry + inclusive - kept;
    carry += total;
  }
  uint nonFiniteTotal, beyondFarTotal, outsideSidesTotal;
  inclusiveScan(nonFinite, nonFiniteTotal);
  inclusiveScan(beyondFar, beyondFarTotal);
  inclusiveScan(outsideSides, outsideSidesTotal);
  if (lid == 0u) {
    const uint culled = params.count - carry;
    stats.objectsIn = params.count;
    stats.kept = carry;
    stats.culled = culled;
    stats.nonFinite = nonFiniteTotal;
    stats.behind = culled - nonFiniteTotal - beyondFarTotal - outsideSidesTotal;
    stats.beyondFar = beyondFarTotal;
    stats.outsideSides = outsideSidesTotal;
    stats.pad0 = 0u;
  }
  // Indirect-count call k draws commands [k L, k L + L): its count is what of the total falls
  // there, never above L (VUID-vkCmdDrawIndexedIndirectCount-countBuffer-02717: at most
  // maxDrawIndirectCount, which the host folded into L).
  const uint L = params.drawsPerCall;
  const uint calls = max(1u, params.count / L + (params.count % L != 0u ? 1u : 0u));
  for (uint k = lid; k < calls; k += kObjectCullWorkgroupSize) {
    const uint first = k * L;
    drawCounts[k] = carry > first ? min(L, carry - first) : 0u;
  }
}

void passWrite() {
  const uint n = tileCount();
  for (uint tile = gl_WorkGroupID.x; tile < n; tile += gl_NumWorkGroups.x) {
    const uint first = runStart(tile);
    uint nonFinite, frustumRemoved;
    const uint mask = classifyRun(first, nonFinite, frustumRemoved);
    if (params.compaction == kObjectCompactionPerObject) {
      // Input order by construction: command i draws object i, zero or one instance.
      [[dont_unroll]] for (uint j = 0u; j < kObjectsPerInvocation && first + j < params.count; ++j)
        cmds[first + j] = command(first + j, (mask >> j) & 1u);
    } else {
      // params.compaction is uniform, so this branch (and the scan's barriers) is too.
      const uint kept = uint(bitCount(mask));
      uint total;
      uint slot = tiles[tile].offset + inclusiveScan(kept, total) - kept;
      [[dont_unroll]] for (uint j = 0u; j < kObjectsPerInvocation; ++j)
        if ((mask & (1u << j)) != 0u) cmds[slot++] = command(first + j, 1u);
    }
  }
}

void main() {
  if (params.pass == kObjectPassCount)
    passCount();
  else if (params.pass == kObjectPassScan)
    passScan();
  else
    passWrite();
}

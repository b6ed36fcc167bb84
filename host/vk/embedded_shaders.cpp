#include "vk/embedded_shaders.h"

namespace lookout::gpu::spirv {

namespace {
// Each .inc is glslc -mfmt=num output: the module's words, comma-separated.
constexpr uint32_t kCullPointsComp[] = {
#include "cull_points.comp.inc"
};
constexpr uint32_t kCullPointsSubgroupComp[] = {
#include "cull_points_subgroup.comp.inc"
};
constexpr uint32_t kCullPointsAtomicComp[] = {
#include "cull_points_atomic.comp.inc"
};
constexpr uint32_t kCullPointsNocompactComp[] = {
#include "cull_points_nocompact.comp.inc"
};
constexpr uint32_t kPointsVert[] = {
#include "points.vert.inc"
};
constexpr uint32_t kPointsFrag[] = {
#include "points.frag.inc"
};
constexpr uint32_t kCullObjectsComp[] = {
#include "cull_objects.comp.inc"
};
constexpr uint32_t kMeshVert[] = {
#include "mesh.vert.inc"
};
constexpr uint32_t kMeshFrag[] = {
#include "mesh.frag.inc"
};
constexpr uint32_t kObserverPointsVert[] = {
#include "observer_points.vert.inc"
};
constexpr uint32_t kObserverLinesVert[] = {
#include "observer_lines.vert.inc"
};
constexpr uint32_t kObserverFrag[] = {
#include "observer.frag.inc"
};
constexpr uint32_t kObserverMeshVert[] = {
#include "observer_mesh.vert.inc"
};
constexpr uint32_t kObserverMeshFrag[] = {
#include "observer_mesh.frag.inc"
};
constexpr uint32_t kRasterPoints64Comp[] = {
#include "raster_points64.comp.inc"
};
constexpr uint32_t kRasterPoints32Comp[] = {
#include "raster_points32.comp.inc"
};
constexpr uint32_t kRasterResolveComp[] = {
#include "raster_resolve.comp.inc"
};
constexpr uint32_t kRasterIndexComp[] = {
#include "raster_index.comp.inc"
};
constexpr uint32_t kNodeCullComp[] = {
#include "node_cull.comp.inc"
};
}  // namespace

std::span<const uint32_t> cullPointsComp() {
  return kCullPointsComp;
}
std::span<const uint32_t> cullPointsSubgroupComp() {
  return kCullPointsSubgroupComp;
}
std::span<const uint32_t> cullPointsAtomicComp() {
  return kCullPointsAtomicComp;
}
std::span<const uint32_t> cullPointsNocompactComp() {
  return kCullPointsNocompactComp;
}
std::span<const uint32_t> pointsVert() {
  return kPointsVert;
}
std::span<const uint32_t> pointsFrag() {
  return kPointsFrag;
}
std::span<const uint32_t> cullObjectsComp() {
  return kCullObjectsComp;
}
std::span<const uint32_t> meshVert() {
  return kMeshVert;
}
std::span<const uint32_t> meshFrag() {
  return kMeshFrag;
}
std::span<const uint32_t> observerPointsVert() {
  return kObserverPointsVert;
}
std::span<const uint32_t> observerLinesVert() {
  return kObserverLinesVert;
}
std::span<const uint32_t> observerFrag() {
  return kObserverFrag;
}
std::span<const uint32_t> observerMeshVert() {
  return kObserverMeshVert;
}
std::span<const uint32_t> observerMeshFrag() {
  return kObserverMeshFrag;
}

std::span<const uint32_t> rasterPoints64Comp() {
  return kRasterPoints64Comp;
}
std::span<const uint32_t> rasterPoints32Comp() {
  return kRasterPoints32Comp;
}
std::span<const uint32_t> rasterResolveComp() {
  return kRasterResolveComp;
}
std::span<const uint32_t> rasterIndexComp() {
  return kRasterIndexComp;
}
std::span<const uint32_t> nodeCullComp() {
  return kNodeCullComp;
}

}  // namespace lookout::gpu::spirv

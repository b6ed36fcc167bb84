// SPIR-V compiled from shaders/ at build time (glslc) and embedded: no shader files are looked
// up at run time.
#pragma once

#include <cstdint>
#include <span>

namespace lookout::gpu::spirv {

std::span<const uint32_t> cullPointsComp();
std::span<const uint32_t> cullPointsSubgroupComp();
std::span<const uint32_t> cullPointsAtomicComp();
std::span<const uint32_t> cullPointsNocompactComp();
std::span<const uint32_t> pointsVert();
std::span<const uint32_t> pointsFrag();
std::span<const uint32_t> cullObjectsComp();
std::span<const uint32_t> meshVert();
std::span<const uint32_t> meshFrag();
std::span<const uint32_t> observerPointsVert();
std::span<const uint32_t> observerLinesVert();
std::span<const uint32_t> observerFrag();
std::span<const uint32_t> observerMeshVert();
std::span<const uint32_t> observerMeshFrag();
std::span<const uint32_t> rasterPoints64Comp();
std::span<const uint32_t> rasterPoints32Comp();
std::span<const uint32_t> rasterResolveComp();
std::span<const uint32_t> rasterIndexComp();
std::span<const uint32_t> nodeCullComp();

}  // namespace lookout::gpu::spirv

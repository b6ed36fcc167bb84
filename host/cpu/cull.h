// The CPU reference of shaders/cull_points.comp: the same inputs (the CullParams the GPU gets),
// the same decision computed the same way (this file is built with -ffp-contract=off, the
// shader's d is `precise`), so GPU and CPU keep exactly the same points.
#pragma once

#include "shared.h"

#include <cstdint>
#include <span>
#include <vector>

namespace lookout::cpu {

struct CullResult {
  std::vector<uint32_t> keptIndices;  // input indices of the survivors, in input order
  std::vector<glm::vec4> survivors;   // Tr * p for each kept point, in input order
  gpu::CullStats stats{};
};

// d = (p - eye).Out, term by term in float, in the shader's order.
float signedDistance(const glm::vec4& p, const gpu::CullParams& params);
// True when x, y and z are all finite.
bool finite(const glm::vec4& p);
// Keep iff finite and d > t; t = params.Out.w. (NaN fails d > t by itself; +Inf can pass it.)
bool keep(const glm::vec4& p, const gpu::CullParams& params);

CullResult cullPoints(std::span<const glm::vec4> points, const gpu::CullParams& params);

}  // namespace lookout::cpu

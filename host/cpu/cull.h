// The CPU reference of shaders/cull_points.comp: the same inputs (the CullParams the GPU gets),
// the same decision computed the same way (this file is built with -ffp-contract=off; the
// shader's plane distances are `precise`), so GPU and CPU keep exactly the same points, and the
// same output order (input order).
#pragma once

#include "cpu/verdict.h"
#include "cull/cull_stats.h"
#include "shared.h"

#include <cstdint>
#include <span>
#include <vector>

namespace lookout::cpu {

struct CullResult {
  std::vector<uint32_t> keptIndices;  // input indices of the survivors, in input order
  std::vector<glm::vec4> survivors;   // Tr * p for each kept point, in input order
  CullStats stats;
};

// (p - eye).n, term by term in float, in the shader's order.
float planeDistance(const glm::vec4& p, const gpu::CullParams& params, const glm::vec4& n);

// The shader's classify(): non-finite first, then the article's d > t, then (frustum mode) far
// and the four side planes.
Verdict classify(const glm::vec4& p, const gpu::CullParams& params);
inline bool keep(const glm::vec4& p, const gpu::CullParams& params) {
  return classify(p, params) == Verdict::Kept;
}

// `firstIndex` offsets the reported indices (for data culled in chunks).
CullResult cullPoints(std::span<const glm::vec4> points, const gpu::CullParams& params,
                      uint32_t firstIndex = 0);

}  // namespace lookout::cpu

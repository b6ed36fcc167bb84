// The graphics pipelines lookout draws with: one vec4 vertex attribute (location 0, binding 0),
// no blending, no face culling, dynamic viewport and scissor, dynamic rendering into one colour
// and one depth attachment.
#pragma once

#include "gpu/context.h"

#include <cstdint>
#include <span>

namespace lookout::gpu {

struct GraphicsPipelineDesc {
  std::span<const uint32_t> vert, frag;  // SPIR-V
  VkPrimitiveTopology topology = VK_PRIMITIVE_TOPOLOGY_POINT_LIST;
  bool depthTest = true;  // depth test LESS and depth writes; false: drawn over everything
  VkFormat colorFormat = VK_FORMAT_UNDEFINED, depthFormat = VK_FORMAT_UNDEFINED;
};

VkPipeline createGraphicsPipeline(const Context& ctx, VkPipelineLayout layout,
                                  const GraphicsPipelineDesc& desc);

}  // namespace lookout::gpu

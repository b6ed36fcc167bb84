// The graphics pipelines lookout draws with: one vertex attribute read from vec4s (location 0,
// binding 0), no blending, dynamic viewport and scissor, dynamic rendering into one colour and
// one depth attachment.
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
  // What the shader reads of each vec4 (xyzw; meshes read xyz).
  VkFormat attributeFormat = VK_FORMAT_R32G32B32A32_SFLOAT;
  VkCullModeFlags cullMode = VK_CULL_MODE_NONE;
  VkFrontFace frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
};

VkPipeline createGraphicsPipeline(const Context& ctx, VkPipelineLayout layout,
                                  const GraphicsPipelineDesc& desc);

}  // namespace lookout::gpu

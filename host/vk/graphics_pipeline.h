// The graphics pipelines lookout draws with: one vertex attribute read from vec4s (location 0,
// binding 0), no blending, dynamic viewport and scissor, dynamic rendering into one colour and
// one depth attachment.
#pragma once

#include "vk/context.h"
#include "vk/owned.h"

#include <cstdint>
#include <source_location>
#include <span>

namespace lookout::gpu {

struct GraphicsPipelineDesc {
  std::span<const uint32_t> vert, frag;  // SPIR-V
  VkPrimitiveTopology topology = VK_PRIMITIVE_TOPOLOGY_POINT_LIST;
  bool depthTest = true;  // depth test LESS and depth writes; false: drawn over everything
  VkFormat colorFormat = VK_FORMAT_UNDEFINED, depthFormat = VK_FORMAT_UNDEFINED;
  // What the shader reads of each vec4 (xyzw; meshes read xyz).
  VkFormat attributeFormat = VK_FORMAT_R32G32B32A32_SFLOAT;
  bool vertexInput = true;  // false: no vertex buffer (the shader makes its vertices)
  VkCullModeFlags cullMode = VK_CULL_MODE_NONE;
  VkFrontFace frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
};

vk::Pipeline createGraphicsPipeline(const Context& ctx, VkPipelineLayout layout,
                                    const GraphicsPipelineDesc& desc,
                                    std::source_location where = std::source_location::current());

// The meshes' pipeline (triangles, back faces culled, xyz of each vec4) for the render targets'
// formats; the camera's draw (mesh.vert/.frag) and the observer's (observer_mesh.vert/.frag)
// differ only in their shaders.
vk::Pipeline createMeshPipeline(const Context& ctx, VkPipelineLayout layout, VkFormat depthFormat,
                                std::span<const uint32_t> vert, std::span<const uint32_t> frag,
                                std::source_location where = std::source_location::current());

}  // namespace lookout::gpu

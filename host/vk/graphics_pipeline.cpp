#include "vk/graphics_pipeline.h"

#include "shared.h"
#include "vk/check.h"
#include "vk/target_format.h"
#include "vk/vk_objects.h"

namespace lookout::gpu {

namespace {

VkPipelineShaderStageCreateInfo stage(VkShaderStageFlagBits which, VkShaderModule module) {
  VkPipelineShaderStageCreateInfo info = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
  info.stage = which;
  info.module = module;
  info.pName = "main";
  return info;
}

// Test LESS and write, or neither (drawn over everything).
VkPipelineDepthStencilStateCreateInfo depthState(bool test) {
  VkPipelineDepthStencilStateCreateInfo depth = {
      VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
  depth.depthTestEnable = test ? VK_TRUE : VK_FALSE;
  depth.depthWriteEnable = test ? VK_TRUE : VK_FALSE;
  depth.depthCompareOp = VK_COMPARE_OP_LESS;
  return depth;
}

}  // namespace

vk::Pipeline createGraphicsPipeline(const Context& ctx, VkPipelineLayout layout,
                                    const GraphicsPipelineDesc& desc, std::source_location where) {
  const vk::ShaderModule vert = makeShaderModule(ctx, desc.vert, siteName("vertex shader", where));
  const vk::ShaderModule frag =
      makeShaderModule(ctx, desc.frag, siteName("fragment shader", where));
  const VkPipelineShaderStageCreateInfo stages[2] = {stage(VK_SHADER_STAGE_VERTEX_BIT, vert),
                                                     stage(VK_SHADER_STAGE_FRAGMENT_BIT, frag)};

  VkVertexInputBindingDescription binding = {0, sizeof(vec4), VK_VERTEX_INPUT_RATE_VERTEX};
  VkVertexInputAttributeDescription attribute = {0, 0, desc.attributeFormat, 0};
  VkPipelineVertexInputStateCreateInfo vertexInput = {
      VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
  vertexInput.vertexBindingDescriptionCount = desc.vertexInput ? 1 : 0;
  vertexInput.pVertexBindingDescriptions = &binding;
  vertexInput.vertexAttributeDescriptionCount = desc.vertexInput ? 1 : 0;
  vertexInput.pVertexAttributeDescriptions = &attribute;

  VkPipelineInputAssemblyStateCreateInfo assembly = {
      VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
  assembly.topology = desc.topology;

  VkPipelineViewportStateCreateInfo viewport = {
      VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
  viewport.viewportCount = 1;
  viewport.scissorCount = 1;

  VkPipelineRasterizationStateCreateInfo raster = {
      VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
  raster.polygonMode = VK_POLYGON_MODE_FILL;
  raster.cullMode = desc.cullMode;
  raster.frontFace = desc.frontFace;
  raster.lineWidth = 1.0f;

  VkPipelineMultisampleStateCreateInfo multisample = {
      VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
  multisample.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;

  const VkPipelineDepthStencilStateCreateInfo depth = depthState(desc.depthTest);

  VkPipelineColorBlendAttachmentState blendAttachment = {};
  blendAttachment.colorWriteMask = VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT |
                                   VK_COLOR_COMPONENT_B_BIT | VK_COLOR_COMPONENT_A_BIT;
  VkPipelineColorBlendStateCreateInfo blend = {
      VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
  blend.attachmentCount = 1;
  blend.pAttachments = &blendAttachment;

  VkDynamicState dynamicStates[] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
  VkPipelineDynamicStateCreateInfo dynamic = {VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
  dynamic.dynamicStateCount = 2;
  dynamic.pDynamicStates = dynamicStates;

  VkPipelineRenderingCreateInfo rendering = {VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO};
  rendering.colorAttachmentCount = 1;
  rendering.pColorAttachmentFormats = &desc.colorFormat;
  rendering.depthAttachmentFormat = desc.depthFormat;

  VkGraphicsPipelineCreateInfo info = {VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO};
  info.pNext = &rendering;
  info.stageCount = 2;
  info.pStages = stages;
  info.pVertexInputState = &vertexInput;
  info.pInputAssemblyState = &assembly;
  info.pViewportState = &viewport;
  info.pRasterizationState = &raster;
  info.pMultisampleState = &multisample;
  info.pDepthStencilState = &depth;
  info.pColorBlendState = &blend;
  info.pDynamicState = &dynamic;
  info.layout = layout;
  VkPipeline pipeline = VK_NULL_HANDLE;
  VK_CHECK(vkCreateGraphicsPipelines(ctx.device, ctx.pipelineCache, 1, &info, nullptr, &pipeline));
  nameObject(ctx, VK_OBJECT_TYPE_PIPELINE, pipeline, siteName("graphics pipeline", where));
  return adopt<vk::Pipeline>(ctx.device, pipeline);
}

// The meshes' pipeline state; the camera's draw (mesh.vert/.frag) and the observer's
// (observer_mesh.vert/.frag, the decision colour) differ only in their shaders.
vk::Pipeline createMeshPipeline(const Context& ctx, VkPipelineLayout layout, VkFormat depthFormat,
                                std::span<const uint32_t> vert, std::span<const uint32_t> frag,
                                std::source_location where) {
  GraphicsPipelineDesc desc;
  desc.vert = vert;
  desc.frag = frag;
  desc.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
  desc.colorFormat = kTargetColorFormat;
  desc.depthFormat = depthFormat;
  // Mesh vertices are vec4: the position and the colour (scene/meshes.h).
  desc.attributeFormat = VK_FORMAT_R32G32B32A32_SFLOAT;
  // Both sides are drawn: a file's mesh may be an open surface (a scan, a flat logo) seen from
  // behind, or wound either way; mesh.frag lights a back face as its front.
  desc.cullMode = VK_CULL_MODE_NONE;
  return createGraphicsPipeline(ctx, layout, desc, where);
}

}  // namespace lookout::gpu

// The colour format of every image lookout draws into, known before one is made: pipelines are
// built against it (vk/graphics_pipeline.h) and render targets made with it (gpu/render_target.h).
// UNORM, written sRGB-encoded by every shader (shaders/srgb.glsl), so that both rasterizers'
// colours come from one encoder and a file's sRGB colours are stored as they are.
#pragma once

#include <vulkan/vulkan.h>

namespace lookout::gpu {

inline constexpr VkFormat kTargetColorFormat = VK_FORMAT_R8G8B8A8_UNORM;

}  // namespace lookout::gpu

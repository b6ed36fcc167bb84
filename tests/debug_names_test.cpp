// Debug names (vk/debug_utils.h): set for each object lookout makes when VK_EXT_debug_utils is on
// (validated contexts), and not at all when it is off.
#include "gpu/frame.h"
#include "gpu/renderer.h"
#include "support/article_camera.h"
#include "support/gpu_fixture.h"
#include "vk/debug_utils.h"
#include "vk/descriptors.h"
#include "vk/embedded_shaders.h"
#include "vk/memory_blocks.h"
#include "vk/resources.h"
#include "vk/vk_objects.h"

#include <source_location>

namespace lookout::test {
namespace {

using DebugNames = GpuTest;

TEST(DebugNamesSite, NameTheFileAndLineWithoutTheDirectory) {
  const std::source_location here = std::source_location::current();
  EXPECT_EQ(gpu::siteName("buffer", here),
            "buffer debug_names_test.cpp:" + std::to_string(here.line()));
}

// A buffer or image in a block already made is one name; one that starts a block names the
// block's memory too, and a large one names the memory it has to itself.
TEST_F(DebugNames, EachObjectMadeIsNamedOnce) {
  ASSERT_TRUE(ctx().debug.on());
  const auto blocks = [&] { return uint64_t(ctx().memoryBlocks->blockCount()); };
  uint64_t before = gpu::objectsNamed(), blocksBefore = blocks();
  const gpu::Buffer buffer(ctx(), 64, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, gpu::MemoryUse::Upload);
  EXPECT_EQ(gpu::objectsNamed() - before, 1u + blocks() - blocksBefore);
  before = gpu::objectsNamed(), blocksBefore = blocks();
  const gpu::Image image(ctx(), 4, 4, VK_FORMAT_R8G8B8A8_UNORM, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT,
                         VK_IMAGE_ASPECT_COLOR_BIT);
  EXPECT_EQ(gpu::objectsNamed() - before, 2u + blocks() - blocksBefore);  // the image and its view
  before = gpu::objectsNamed(), blocksBefore = blocks();
  const gpu::Buffer large(ctx(), 2 * gpu::MemoryBlocks::kLargestSlice,
                          VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, gpu::MemoryUse::DeviceLocal);
  EXPECT_EQ(blocks(), blocksBefore);
  EXPECT_EQ(gpu::objectsNamed() - before, 2u);  // the buffer and its own memory
  before = gpu::objectsNamed();
  const gpu::PipelineBindings bindings(ctx(), VK_PIPELINE_BIND_POINT_COMPUTE,
                                       VK_SHADER_STAGE_COMPUTE_BIT,
                                       {{0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER}}, 16);
  EXPECT_EQ(gpu::objectsNamed() - before, 3u);  // set layout, pipeline layout, update template
  before = gpu::objectsNamed();
  gpu::Submitter submitter(ctx());
  EXPECT_EQ(gpu::objectsNamed() - before, 3u);  // command pool and buffer, fence
  before = gpu::objectsNamed();
  const gpu::vk::ShaderModule module =
      gpu::makeShaderModule(ctx(), gpu::spirv::rasterResolveComp(), "test shader");
  EXPECT_EQ(gpu::objectsNamed() - before, 1u);
  before = gpu::objectsNamed();
  const gpu::FrameClock clock(ctx());
  EXPECT_EQ(gpu::objectsNamed() - before, ctx().timestampValidBits > 0 ? 1u : 0u);  // its queries
  // A label around recorded commands: accepted by the layer (the fixture fails on any message).
  VkCommandBuffer cmd = submitter.begin();
  { const gpu::DebugLabel label(ctx(), cmd, "test label"); }
  submitter.submitAndWait();
}

// The instance is named once the device exists, with the device, its queue and the pipeline
// cache: four names, and the layer accepts each. (Not the messenger: vk/context.cpp says why.)
TEST(DebugNamesContext, AValidatedContextNamesWhatItMade) {
  gpu::ContextOptions options = gpu::contextOptionsFromEnvironment();
  options.validation = true;
  const uint64_t before = gpu::objectsNamed();
  const gpu::Context ctx(options);
  ASSERT_TRUE(ctx.debug.on());
  EXPECT_EQ(gpu::objectsNamed() - before, 4u);
  EXPECT_EQ(ctx.validationMessages(), 0u) << ctx.validationLog().front();
}

// Frame::run labels each pass of the frame by the pass's own label(); the rasterizer inside the
// camera's pass labels its commands too. A cull only: the point cull and the point readback. A
// drawn frame with the pipeline rasterizer: also the camera's pass and the raster inside it.
TEST_F(DebugNames, AFrameLabelsEachOfItsPasses) {
  ASSERT_TRUE(ctx().debug.on());
  gpu::Renderer renderer(ctx());
  gpu::Points points(ctx());
  const std::vector<glm::vec4> xyz = {{0, 0, 5, 1}, {1, 0, 6, 1}, {0, 0, -5, 1}};
  points.set(xyz);
  const gpu::CullParams params = gpu::makeCullParams(articleCamera(), 0.0f);
  uint64_t before = gpu::labelsBegun();
  renderer.run({.points = &points, .cull = params});
  EXPECT_EQ(gpu::labelsBegun() - before, 2u);
  gpu::ViewSettings view;
  view.width = 16;
  view.height = 8;
  before = gpu::labelsBegun();
  renderer.run(
      {.points = &points, .cull = params, .view = view, .raster = gpu::RasterKind::Pipeline});
  EXPECT_EQ(gpu::labelsBegun() - before, 4u);
}

TEST(DebugNamesOff, NothingIsNamedWithoutValidation) {
  gpu::ContextOptions options = gpu::contextOptionsFromEnvironment();
  options.validation = false;
  const gpu::Context ctx(options);
  EXPECT_FALSE(ctx.debug.on());
  const uint64_t before = gpu::objectsNamed();
  const gpu::Buffer buffer(ctx, 64, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, gpu::MemoryUse::Upload);
  EXPECT_EQ(gpu::objectsNamed(), before);
}

}  // namespace
}  // namespace lookout::test

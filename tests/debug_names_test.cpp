// Debug names (vk/debug_utils.h): set for each object lookout makes when VK_EXT_debug_utils is on
// (validated contexts), and not at all when it is off.
#include "support/gpu_fixture.h"
#include "vk/debug_utils.h"
#include "vk/descriptors.h"
#include "vk/resources.h"

#include <source_location>

namespace lookout::test {
namespace {

using DebugNames = GpuTest;

TEST(DebugNamesSite, NameTheFileAndLineWithoutTheDirectory) {
  const std::source_location here = std::source_location::current();
  EXPECT_EQ(gpu::siteName("buffer", here),
            "buffer debug_names_test.cpp:" + std::to_string(here.line()));
}

TEST_F(DebugNames, EachObjectMadeIsNamedOnce) {
  ASSERT_TRUE(ctx().debug.on());
  uint64_t before = gpu::objectsNamed();
  const gpu::Buffer buffer(ctx(), 64, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, gpu::MemoryUse::Upload);
  EXPECT_EQ(gpu::objectsNamed() - before, 1u);
  before = gpu::objectsNamed();
  const gpu::Image image(ctx(), 4, 4, VK_FORMAT_R8G8B8A8_UNORM, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT,
                         VK_IMAGE_ASPECT_COLOR_BIT);
  EXPECT_EQ(gpu::objectsNamed() - before, 2u);  // the image and its view
  before = gpu::objectsNamed();
  const gpu::PipelineBindings bindings(ctx(), VK_PIPELINE_BIND_POINT_COMPUTE,
                                       VK_SHADER_STAGE_COMPUTE_BIT,
                                       {{0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER}}, 16);
  EXPECT_EQ(gpu::objectsNamed() - before, 3u);  // set layout, pipeline layout, update template
  before = gpu::objectsNamed();
  gpu::Submitter submitter(ctx());
  EXPECT_EQ(gpu::objectsNamed() - before, 3u);  // command pool and buffer, fence
  // A label around recorded commands: accepted by the layer (the fixture fails on any message).
  VkCommandBuffer cmd = submitter.begin();
  { const gpu::DebugLabel label(ctx(), cmd, "test label"); }
  submitter.submitAndWait();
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
